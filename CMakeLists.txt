cmake_minimum_required(VERSION 3.16)
project(ompl_portfolio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OMPL_PORTFOLIO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OMPL_PORTFOLIO_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(OMPL_PORTFOLIO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OMPL_PORTFOLIO_SANITIZE_THREAD "Build with ThreadSanitizer (exclusive with OMPL_PORTFOLIO_SANITIZE)" OFF)
option(OMPL_PORTFOLIO_FUZZ "Build the libFuzzer targets in fuzz/ (clang; ASan + UBSan; scripts/fuzz)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

if(OMPL_PORTFOLIO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(OMPL_PORTFOLIO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "OMPL_PORTFOLIO_FUZZ needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Every object is coverage-instrumented for libFuzzer; only fuzz/ targets link its main.
  # FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION (libFuzzer's convention) lets model files with a
  # wrong checksum through, so mutations reach the field checks behind it.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined -DFUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
  add_link_options(-fsanitize=address,undefined)
endif()
if(OMPL_PORTFOLIO_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED) # headers only; OMPL's headers use Boost
find_package(fcl 0.7 REQUIRED)
find_package(octomap REQUIRED)
find_package(assimp 5 REQUIRED) # imported target assimp::assimp
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# Robot descriptions (src/ompl_portfolio/robot/): URDF through urdfdom (a variables-only config;
# its imported targets link TinyXML 1 and console_bridge), SRDF through TinyXML2; the arm collision
# checker calls libccd (FCL's GJK backend, target `ccd` from FCL's dependency libccd-dev) directly.
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
# MoveIt planning scenes and motion plan requests as YAML (robot/MoveItYaml): yaml-cpp, target `yaml-cpp`.
find_package(yaml-cpp REQUIRED)
# Gradient-boosted trees for the classical baseline. Debian 12's XGBoost CMake config points at
# /usr/bin/xgboost from another package, so use the C API's header and library directly.
find_path(XGBOOST_INCLUDE_DIR xgboost/c_api.h REQUIRED)
find_library(XGBOOST_LIBRARY NAMES xgboost REQUIRED)
add_library(xgboost_c_api INTERFACE IMPORTED)
set_target_properties(xgboost_c_api PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${XGBOOST_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "${XGBOOST_LIBRARY}")
include(FindOMPLTarget) # wraps OMPL's variable-only config into an imported target

set(OMPL_PORTFOLIO_WARNINGS -Wall -Wextra -Wpedantic)

# ---- libraries -------------------------------------------------------------
# The default runtime model is compiled into the library, so a PortfolioPlanner works without a
# model path or installed data files.
set(OMPL_PORTFOLIO_DEFAULT_MODEL ${CMAKE_CURRENT_SOURCE_DIR}/models/nav2d_gnn_regress.json
  CACHE FILEPATH "Model file compiled into the library as the PortfolioPlanner's default")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/DefaultModelText.cpp
  COMMAND ${CMAKE_COMMAND} -DINPUT=${OMPL_PORTFOLIO_DEFAULT_MODEL}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/DefaultModelText.cpp -DFUNCTION=defaultModelText
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${OMPL_PORTFOLIO_DEFAULT_MODEL} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding the default model ${OMPL_PORTFOLIO_DEFAULT_MODEL}")
# Further models compiled in beside the default (an arm model, say): the PortfolioPlanner picks
# among them by the scene kinds and state space of their applicability records
# (nn/ModelRegistry.h), so each must have one.
# The default compiles in the arm model (Fetch arm and Panda, data/arm/labels.db). A build
# directory configured before keeps its cached value: pass -DOMPL_PORTFOLIO_COMPILED_MODELS=...
set(OMPL_PORTFOLIO_COMPILED_MODELS "models/arm_gnn_regress.json" CACHE STRING
  "Further model files (;-separated, relative to the source tree) compiled in beside the default")
set(compiled_model_sources "")
set(compiled_model_declarations "")
set(compiled_model_entries "")
set(compiled_model_files "")
set(compiled_model_index 0)
foreach(model IN LISTS OMPL_PORTFOLIO_COMPILED_MODELS)
  get_filename_component(model ${model} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  if(NOT EXISTS ${model})
    message(FATAL_ERROR "OMPL_PORTFOLIO_COMPILED_MODELS: ${model} does not exist")
  endif()
  file(READ ${model} model_text)
  string(JSON model_record ERROR_VARIABLE model_error GET "${model_text}" applicability)
  if(model_error)
    message(FATAL_ERROR "OMPL_PORTFOLIO_COMPILED_MODELS: ${model} has no applicability section "
      "(add one with `ompl_portfolio calibrate`), so it could not be chosen by scene kind")
  endif()
  get_filename_component(model_name ${model} NAME)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/generated/CompiledModelText${compiled_model_index}.cpp)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${model} -DOUTPUT=${output}
            -DFUNCTION=compiledModelText${compiled_model_index} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedText.cmake
    DEPENDS ${model} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedText.cmake
    COMMENT "Embedding the model ${model}")
  list(APPEND compiled_model_sources ${output})
  list(APPEND compiled_model_files ${model})
  string(APPEND compiled_model_declarations "    const std::string &compiledModelText${compiled_model_index}();\n")
  string(APPEND compiled_model_entries "            {\"${model_name}\", &compiledModelText${compiled_model_index}},\n")
  math(EXPR compiled_model_index "${compiled_model_index} + 1")
endforeach()
configure_file(cmake/CompiledModels.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/CompiledModels.cpp @ONLY)

# The runtime library is what a drop-in user links: scenes, graphs, model inference, the
# PortfolioPlanner, RacePlanner, planner registry and scene providers; no SQLite, no trainers, no
# evaluator. The tools library holds problems, data, labelling, training, evaluation and the
# benchmark runner; the CLI links it. The include order of the layers is in CONTRIBUTING.md and
# checked by the IncludeLayers test.
add_library(ompl_portfolio SHARED
  src/ompl_portfolio/core/Error.cpp
  src/ompl_portfolio/core/Hash.cpp
  src/ompl_portfolio/core/FileIO.cpp
  src/ompl_portfolio/core/Plugin.cpp
  src/ompl_portfolio/core/Svg.cpp
  src/ompl_portfolio/core/Strings.cpp
  src/ompl_portfolio/geometry/OrientedBox2D.cpp
  src/ompl_portfolio/geometry/OctreeCollisionModel.cpp
  src/ompl_portfolio/scene/Scene.cpp
  src/ompl_portfolio/scene/SceneProvider.cpp
  src/ompl_portfolio/scene/OccupancyGrid.cpp
  src/ompl_portfolio/scene/TriangleMesh.cpp
  src/ompl_portfolio/scene/MeshLoader.cpp
  src/ompl_portfolio/scene/MeshWriter.cpp
  src/ompl_portfolio/scene/RigidBodySceneProvider.cpp
  src/ompl_portfolio/scene/SceneSvg.cpp
  src/ompl_portfolio/scene/DepthCamera.cpp
  src/ompl_portfolio/scene/Octree.cpp
  src/ompl_portfolio/scene/OctreeSegmentation.cpp
  src/ompl_portfolio/scene/OctomapSceneProvider.cpp
  src/ompl_portfolio/scene/SensedScene.cpp
  src/ompl_portfolio/scene/SensedSceneSvg.cpp
  src/ompl_portfolio/robot/RobotModel.cpp
  src/ompl_portfolio/robot/PlanningGroup.cpp
  src/ompl_portfolio/robot/SemanticDescription.cpp
  src/ompl_portfolio/robot/RobotCollisionChecker.cpp
  src/ompl_portfolio/robot/RobotSelfFilter.cpp
  src/ompl_portfolio/robot/GroupStateSpace.cpp
  src/ompl_portfolio/robot/MoveItYaml.cpp
  src/ompl_portfolio/robot/DisabledCollisionSampling.cpp
  src/ompl_portfolio/robot/InverseKinematics.cpp
  src/ompl_portfolio/robot/ArmSceneProvider.cpp
  src/ompl_portfolio/graph/WorkspaceGraph.cpp
  src/ompl_portfolio/graph/ProblemFeatures.cpp
  src/ompl_portfolio/nn/GnnNetwork.cpp
  src/ompl_portfolio/nn/GnnModel.cpp
  src/ompl_portfolio/nn/FcNetwork.cpp
  src/ompl_portfolio/nn/FcModel.cpp
  src/ompl_portfolio/nn/TreeModel.cpp
  src/ompl_portfolio/nn/EnsembleModel.cpp
  src/ompl_portfolio/nn/ModelDocument.cpp
  src/ompl_portfolio/nn/RuntimePredictor.cpp
  src/ompl_portfolio/nn/Applicability.cpp
  src/ompl_portfolio/nn/DefaultModel.cpp
  src/ompl_portfolio/nn/ModelRegistry.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/DefaultModelText.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/CompiledModels.cpp
  ${compiled_model_sources}
  src/ompl_portfolio/planning/PlannerRegistry.cpp
  src/ompl_portfolio/planning/PortfolioPlanner.cpp
  src/ompl_portfolio/planning/RacePlanner.cpp
)
add_library(ompl_portfolio::ompl_portfolio ALIAS ompl_portfolio)
target_include_directories(ompl_portfolio PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(ompl_portfolio PRIVATE ${OMPL_PORTFOLIO_WARNINGS})
target_link_libraries(ompl_portfolio
  PUBLIC ompl::ompl Eigen3::Eigen fcl octomap
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads xgboost_c_api assimp::assimp ${CMAKE_DL_LIBS}
          urdfdom::urdfdom_model tinyxml2::tinyxml2 ccd yaml-cpp)
set_target_properties(ompl_portfolio PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

add_library(ompl_portfolio_tools SHARED
  src/ompl_portfolio/problems/Nav2dProblem.cpp
  src/ompl_portfolio/problems/Nav2dMirror.cpp
  src/ompl_portfolio/problems/Nav2dGenerator.cpp
  src/ompl_portfolio/problems/Nav2dSetup.cpp
  src/ompl_portfolio/problems/RigidBodyProblem.cpp
  src/ompl_portfolio/problems/RigidBodySetup.cpp
  src/ompl_portfolio/problems/ProblemFamily.cpp
  src/ompl_portfolio/problems/Nav2dFamily.cpp
  src/ompl_portfolio/problems/RigidBodyFamily.cpp
  src/ompl_portfolio/problems/ProblemFile.cpp
  src/ompl_portfolio/problems/MeshExport.cpp
  src/ompl_portfolio/problems/ArmFamily.cpp
  src/ompl_portfolio/problems/ArmGenerator.cpp
  src/ompl_portfolio/problems/ArmPicture.cpp
  src/ompl_portfolio/problems/ArmMoveIt.cpp
  src/ompl_portfolio/problems/SensedProblem.cpp
  src/ompl_portfolio/dataset/LabelDatabase.cpp
  src/ompl_portfolio/dataset/AslibScenario.cpp
  src/ompl_portfolio/dataset/DatasetSummary.cpp
  src/ompl_portfolio/dataset/RuntimeDataset.cpp
  src/ompl_portfolio/dataset/SelectionMetrics.cpp
  src/ompl_portfolio/dataset/Bootstrap.cpp
  src/ompl_portfolio/label/RuntimeLabeller.cpp
  src/ompl_portfolio/label/WorkerPool.cpp
  src/ompl_portfolio/label/ShardCompleteness.cpp
  src/ompl_portfolio/label/ProblemProbe.cpp
  src/ompl_portfolio/nn/train/TrainingLoop.cpp
  src/ompl_portfolio/nn/train/Augmentation.cpp
  src/ompl_portfolio/nn/train/GnnTrainer.cpp
  src/ompl_portfolio/nn/train/FcTrainer.cpp
  src/ompl_portfolio/nn/train/TreeTrainer.cpp
  src/ompl_portfolio/nn/train/HeldOutMetrics.cpp
  src/ompl_portfolio/nn/train/Calibration.cpp
  src/ompl_portfolio/baselines/SimpleBaselines.cpp
  src/ompl_portfolio/benchmark/BenchmarkConfig.cpp
  src/ompl_portfolio/benchmark/BenchmarkExperiments.cpp
  src/ompl_portfolio/benchmark/BenchmarkRunner.cpp
  src/ompl_portfolio/eval/PortfolioEvaluation.cpp
  src/ompl_portfolio/eval/MirrorSymmetry.cpp
  src/ompl_portfolio/eval/SequenceSelection.cpp
  src/ompl_portfolio/eval/ExecutionResults.cpp
  src/ompl_portfolio/eval/SvgPlot.cpp
  src/ompl_portfolio/eval/ObstacleAblation.cpp
  src/ompl_portfolio/eval/EvaluationPlots.cpp
)
add_library(ompl_portfolio::ompl_portfolio_tools ALIAS ompl_portfolio_tools)
target_compile_options(ompl_portfolio_tools PRIVATE ${OMPL_PORTFOLIO_WARNINGS})
# Relative robot files of arm problem lines are found in the shipped robot folder, after the
# current directory and $OMPL_PORTFOLIO_ROBOT_PATH (problems/ArmFamily.h: resolveRobotFile).
target_compile_definitions(ompl_portfolio_tools PRIVATE
  OMPL_PORTFOLIO_ROBOTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/robots")
target_link_libraries(ompl_portfolio_tools
  PUBLIC ompl_portfolio
  PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json Threads::Threads xgboost_c_api)
set_target_properties(ompl_portfolio_tools PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

# ---- command-line program -------------------------------------------------
add_executable(ompl_portfolio_cli
  src/cli/main.cpp
  src/cli/GenerateCommand.cpp
  src/cli/LabelCommand.cpp
  src/cli/MergeCommand.cpp
  src/cli/InfoCommand.cpp
  src/cli/TrainCommand.cpp
  src/cli/PredictCommand.cpp
  src/cli/BenchmarkCommand.cpp
  src/cli/ExportMeshesCommand.cpp
  src/cli/PictureCommand.cpp
  src/cli/EvaluateCommand.cpp
  src/cli/ExplainCommand.cpp
  src/cli/EnsembleCommand.cpp
  src/cli/CheckCommand.cpp
  src/cli/CalibrateCommand.cpp
  src/cli/SrdfPairsCommand.cpp
  src/cli/ExportAslibCommand.cpp
  src/cli/SenseCommand.cpp
)
set_target_properties(ompl_portfolio_cli PROPERTIES OUTPUT_NAME ompl_portfolio)
target_compile_options(ompl_portfolio_cli PRIVATE ${OMPL_PORTFOLIO_WARNINGS})
target_link_libraries(ompl_portfolio_cli PRIVATE ompl_portfolio_tools CLI11::CLI11 nlohmann_json::nlohmann_json)

# ---- install + CMake package ----------------------------------------------
install(TARGETS ompl_portfolio ompl_portfolio_tools EXPORT ompl_portfolioTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ompl_portfolio_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ompl_portfolio DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The compiled-in models' files are installed for reference and retraining.
install(FILES ${OMPL_PORTFOLIO_DEFAULT_MODEL} ${compiled_model_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_portfolio/models)
install(FILES cmake/FindOMPLTarget.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_portfolio)
install(EXPORT ompl_portfolioTargets NAMESPACE ompl_portfolio::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_portfolio)
configure_package_config_file(cmake/ompl_portfolioConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ompl_portfolioConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_portfolio)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ompl_portfolioConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ompl_portfolioConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/ompl_portfolioConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_portfolio)

add_subdirectory(plugins)

if(OMPL_PORTFOLIO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)
if(OMPL_PORTFOLIO_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
