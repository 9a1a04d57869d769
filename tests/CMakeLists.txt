find_package(GTest REQUIRED)
include(GoogleTest)

# Helpers shared by the test executables: temporary directories, raw SQLite access, problems.
add_library(ompl_portfolio_test_support STATIC
  support/TempDirectory.cpp
  support/Sqlite.cpp
)
target_include_directories(ompl_portfolio_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(ompl_portfolio_test_support PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(ompl_portfolio_test_support PUBLIC ompl_portfolio_tools SQLite::SQLite3)

# ompl_portfolio_add_test(NAME SOURCES ... [LIBRARIES ...] [ENVIRONMENT ...]): one executable, one
# ctest entry per test; ENVIRONMENT entries (VAR=value) are set for its tests.
function(ompl_portfolio_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
  target_link_libraries(${name} PRIVATE ompl_portfolio_tools ompl_portfolio_test_support GTest::gtest_main ${ARG_LIBRARIES})
  # Generous limits: they only matter if something hangs, never for a pass.
  if(ARG_ENVIRONMENT)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 ENVIRONMENT "${ARG_ENVIRONMENT}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
  endif()
endfunction()

# The tests that run every OMPL planner meet leaks inside OMPL (tests/sanitizers/lsan.supp): its
# suppressions match only with full stacks, which Debian's libompl (no frame pointers) gives only
# to the slow unwinder. Elsewhere the fast one keeps the sanitizer run short.
set(OMPL_PORTFOLIO_EVERY_PLANNER_ENVIRONMENT "")
if(OMPL_PORTFOLIO_SANITIZE)
  set(OMPL_PORTFOLIO_EVERY_PLANNER_ENVIRONMENT
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0")
endif()

ompl_portfolio_add_test(test_geometry
  SOURCES geometry/OrientedBox2DTest.cpp geometry/OctreeCollisionModelTest.cpp
  LIBRARIES fcl octomap)

ompl_portfolio_add_test(test_problems
  SOURCES problems/Nav2dGeneratorTest.cpp problems/Nav2dProblemTest.cpp problems/Nav2dMirrorTest.cpp
          problems/ProblemFileTest.cpp
  LIBRARIES nlohmann_json::nlohmann_json)

ompl_portfolio_add_test(test_label
  SOURCES dataset/LabelDatabaseTest.cpp dataset/DatasetSummaryTest.cpp dataset/AslibScenarioTest.cpp
          label/RuntimeLabellerTest.cpp label/ShardCompletenessTest.cpp
  LIBRARIES nlohmann_json::nlohmann_json SQLite::SQLite3 yaml-cpp)

ompl_portfolio_add_test(test_cli
  SOURCES cli/Subprocess.cpp cli/CliTest.cpp cli/KillResumeTest.cpp cli/BenchmarkCommandTest.cpp
          cli/EvaluateCommandTest.cpp cli/CheckCommandTest.cpp cli/ArmCommandsTest.cpp
  LIBRARIES nlohmann_json::nlohmann_json SQLite::SQLite3)
target_compile_definitions(test_cli PRIVATE OMPL_PORTFOLIO_CLI="$<TARGET_FILE:ompl_portfolio_cli>"
  OMPL_PORTFOLIO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(test_cli ompl_portfolio_cli)

ompl_portfolio_add_test(test_scene
  SOURCES scene/OccupancyGridTest.cpp)

ompl_portfolio_add_test(test_graph
  SOURCES graph/WorkspaceGraphTest.cpp)

ompl_portfolio_add_test(test_nn
  SOURCES nn/GnnNetworkTest.cpp nn/GnnModelTest.cpp nn/EnsembleModelTest.cpp nn/GnnTrainerTest.cpp nn/AugmentationTest.cpp nn/FcNetworkTest.cpp
          nn/FcModelTest.cpp dataset/RuntimeDatasetTest.cpp nn/ApplicabilityTest.cpp
  LIBRARIES nlohmann_json::nlohmann_json)
# Loads the shipped models/ files (old-format compatibility).
target_compile_definitions(test_nn PRIVATE OMPL_PORTFOLIO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The installed CMake package works for a downstream project (find_package + link + run).
# Not in sanitizer builds: a consumer without the sanitizer runtime cannot load that library.
if(NOT OMPL_PORTFOLIO_SANITIZE AND NOT OMPL_PORTFOLIO_SANITIZE_THREAD)
  add_test(NAME PackageConsumer
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_BINARY_DIR}/package_test -P ${CMAKE_CURRENT_SOURCE_DIR}/package/package_test.cmake)
  set_tests_properties(PackageConsumer PROPERTIES TIMEOUT 300)
endif()

# OMPL_PORTFOLIO_COMPILED_MODELS refuses a model the registry could not choose, embeds one it can.
add_test(NAME CompiledModelsConfigure
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DWORK_DIR=${CMAKE_BINARY_DIR}/compiled_models_test
          -P ${CMAKE_CURRENT_SOURCE_DIR}/package/compiled_models_test.cmake)
set_tests_properties(CompiledModelsConfigure PROPERTIES TIMEOUT 300)

ompl_portfolio_add_test(test_baselines
  SOURCES nn/TreeModelTest.cpp baselines/SimpleBaselinesTest.cpp
  LIBRARIES nlohmann_json::nlohmann_json)

ompl_portfolio_add_test(test_benchmark
  SOURCES benchmark/BenchmarkConfigTest.cpp)

# Counts heap allocations with a replaced operator new, so it is its own executable; sanitizers
# replace the allocator themselves.
if(NOT OMPL_PORTFOLIO_SANITIZE AND NOT OMPL_PORTFOLIO_SANITIZE_THREAD)
  ompl_portfolio_add_test(test_inference_allocation
    SOURCES nn/InferenceAllocationTest.cpp support/AllocationCounter.cpp)
endif()

ompl_portfolio_add_test(test_planning
  SOURCES planning/PortfolioPlannerTest.cpp planning/RacePlannerTest.cpp problems/Nav2dSetupTest.cpp
  LIBRARIES Threads::Threads)

# The planner contract over every planner in plannerFactories() (as the portfolio's child), Portfolio and Race.
ompl_portfolio_add_test(test_planner_contract
  SOURCES planning/PlannerContractTest.cpp
  ${OMPL_PORTFOLIO_EVERY_PLANNER_ENVIRONMENT})

# Runs OMPL's Benchmark and Debian's ompl_benchmark_statistics (package ompl-demos).
ompl_portfolio_add_test(test_benchmark_runner
  SOURCES benchmark/BenchmarkRunnerTest.cpp
  ${OMPL_PORTFOLIO_EVERY_PLANNER_ENVIRONMENT})

# Every shipped .cfg loads; the out-of-distribution ones make the portfolio fall back.
ompl_portfolio_add_test(test_shipped_configs
  SOURCES benchmark/ShippedConfigsTest.cpp
  ${OMPL_PORTFOLIO_EVERY_PLANNER_ENVIRONMENT})
target_compile_definitions(test_shipped_configs PRIVATE OMPL_PORTFOLIO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

ompl_portfolio_add_test(test_core
  SOURCES core/PluginTest.cpp)
target_compile_definitions(test_core PRIVATE
  OMPL_PORTFOLIO_EXAMPLE_PLUGIN="$<TARGET_FILE:ompl_portfolio_extra_planners>"
  OMPL_PORTFOLIO_LIBRARY="$<TARGET_FILE:ompl_portfolio>")
add_dependencies(test_core ompl_portfolio_extra_planners)

ompl_portfolio_add_test(test_mesh
  SOURCES scene/MeshLoaderTest.cpp scene/MeshWriterTest.cpp problems/MeshExportTest.cpp
          problems/RigidBodySetupTest.cpp problems/RigidBodyFamilyTest.cpp
  LIBRARIES fcl Threads::Threads)
# Compares the committed benchmark_configs/meshes with a fresh export.
target_compile_definitions(test_mesh PRIVATE OMPL_PORTFOLIO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

ompl_portfolio_add_test(test_eval
  SOURCES dataset/SelectionMetricsTest.cpp dataset/BootstrapTest.cpp eval/PortfolioEvaluationTest.cpp
          eval/SequenceSelectionTest.cpp eval/MirrorSymmetryTest.cpp
          eval/ExecutionResultsTest.cpp
  LIBRARIES nlohmann_json::nlohmann_json)

# Sensed scenes: the depth camera, octree files, segmentation, the octomap provider, and
# rigid bodies (also from a .cfg with `octomap =`) and arms planned against an octree.
ompl_portfolio_add_test(test_sensing
  SOURCES scene/DepthCameraTest.cpp scene/OctreeTest.cpp scene/OctreeSegmentationTest.cpp
          scene/OctomapSceneProviderTest.cpp problems/RigidBodyOctreeTest.cpp problems/ArmOctreeTest.cpp
          problems/SensedProblemTest.cpp scene/SensedSceneSvgTest.cpp
  LIBRARIES fcl octomap)

# SVG drawing, evaluation plots and the obstacle ablation (`explain`).
target_sources(test_core PRIVATE core/SvgTest.cpp)
target_sources(test_scene PRIVATE scene/SceneSvgTest.cpp)
target_sources(test_eval PRIVATE eval/SvgPlotTest.cpp eval/ObstacleAblationTest.cpp eval/EvaluationPlotsTest.cpp)
target_sources(test_cli PRIVATE cli/ExplainCommandTest.cpp cli/SenseCommandTest.cpp)

# No include runs from a lower layer to a higher one (order: CONTRIBUTING.md, "Layout").
add_executable(include_layers layers/include_layers.cpp)
target_compile_options(include_layers PRIVATE -Wall -Wextra -Wpedantic)
add_test(NAME IncludeLayers COMMAND include_layers ${CMAKE_SOURCE_DIR})

# scripts/slurm-label without a cluster: options, configs, the sbatch scripts, and its array
# tasks and merge run by hand (tests/slurm/label_array_test.sh is the opt-in real-cluster test).
add_test(NAME SlurmLabelScript
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_label_script_test.sh $<TARGET_FILE:ompl_portfolio_cli>)
set_tests_properties(SlurmLabelScript PROPERTIES TIMEOUT 300)

# Repository checks (tests/repo/): every linked or loaded library comes from a package that
# scripts/deps installs; no scratch output or oversized file is committed.
find_program(OMPL_PORTFOLIO_BASH bash REQUIRED)
add_test(NAME PackageOwnership
  COMMAND ${OMPL_PORTFOLIO_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/repo/package_ownership.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(PackageOwnership PROPERTIES TIMEOUT 300)
add_test(NAME RepositoryHygiene
  COMMAND ${OMPL_PORTFOLIO_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/repo/repository_hygiene.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(RepositoryHygiene PROPERTIES SKIP_RETURN_CODE 77)

# Robot descriptions (URDF, SRDF), forward kinematics, the FCL collision checker and the group
# state space; reads the shipped data/robots/ files.
# Arm problems (issue 13): inverse kinematics, the arm family and its generator.
ompl_portfolio_add_test(test_arm
  SOURCES robot/InverseKinematicsTest.cpp problems/ArmFamilyTest.cpp problems/ArmMoveItTest.cpp
          problems/ArmPredictionInputsTest.cpp
  LIBRARIES nlohmann_json::nlohmann_json fcl Threads::Threads)
target_compile_definitions(test_arm PRIVATE OMPL_PORTFOLIO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

ompl_portfolio_add_test(test_robot
  SOURCES robot/RobotModelTest.cpp robot/SemanticDescriptionTest.cpp robot/RobotCollisionCheckerTest.cpp
          robot/GroupStateSpaceTest.cpp robot/MeshLinkTest.cpp robot/MoveItYamlTest.cpp
          robot/DisabledCollisionSamplingTest.cpp robot/RobotCollisionCheckerOctreeTest.cpp
          robot/RobotSelfFilterTest.cpp
  LIBRARIES fcl octomap Threads::Threads)
target_compile_definitions(test_robot PRIVATE OMPL_PORTFOLIO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Counts heap allocations of a state check with a replaced operator new: its own executable, and
# not under sanitizers (they replace the allocator themselves).
if(NOT OMPL_PORTFOLIO_SANITIZE AND NOT OMPL_PORTFOLIO_SANITIZE_THREAD)
  ompl_portfolio_add_test(test_robot_allocation
    SOURCES robot/CheckAllocationTest.cpp support/AllocationCounter.cpp)
  target_compile_definitions(test_robot_allocation PRIVATE OMPL_PORTFOLIO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
