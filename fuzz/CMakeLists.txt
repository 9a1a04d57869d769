# Fuzz targets for every reader (docs in CONTRIBUTING.md, "Fuzzing"). Each target is one source
# defining LLVMFuzzerTestOneInput:
#  - with OMPL_PORTFOLIO_FUZZ=ON (clang, scripts/fuzz): linked with libFuzzer, ASan and UBSan as
#    fuzz_<name>, run on fuzz/corpus/<name>;
#  - in every build with tests: linked with ReplayMain.cpp as fuzz_<name>_replay, and ctest
#    replays fuzz/corpus/<name> and the minimised crashers in fuzz/regressions/<name>.
set(OMPL_PORTFOLIO_FUZZ_TARGETS problem_line model_file benchmark_config label_rows urdf srdf moveit_yaml octree_file)
set(fuzz_source_problem_line FuzzProblemLine.cpp)
set(fuzz_source_model_file FuzzModelFile.cpp)
set(fuzz_source_benchmark_config FuzzBenchmarkConfig.cpp)
set(fuzz_source_label_rows FuzzLabelRows.cpp)
set(fuzz_source_urdf FuzzUrdf.cpp)
set(fuzz_source_srdf FuzzSrdf.cpp)
set(fuzz_source_moveit_yaml FuzzMoveItYaml.cpp)
set(fuzz_source_octree_file FuzzOctreeFile.cpp)
# The robot and octree readers live in the runtime library: their targets need not build the tools.
foreach(name IN ITEMS problem_line model_file benchmark_config label_rows)
  set(fuzz_libraries_${name} ompl_portfolio_tools SQLite::SQLite3)
endforeach()
foreach(name IN ITEMS urdf srdf moveit_yaml octree_file)
  set(fuzz_libraries_${name} ompl_portfolio)
endforeach()

foreach(name IN LISTS OMPL_PORTFOLIO_FUZZ_TARGETS)
  if(OMPL_PORTFOLIO_FUZZ)
    add_executable(fuzz_${name} ${fuzz_source_${name}})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${name} PRIVATE ${fuzz_libraries_${name}})
    target_compile_definitions(fuzz_${name} PRIVATE OMPL_PORTFOLIO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endif()
  if(OMPL_PORTFOLIO_BUILD_TESTS)
    add_executable(fuzz_${name}_replay ${fuzz_source_${name}} ReplayMain.cpp)
    target_compile_options(fuzz_${name}_replay PRIVATE ${OMPL_PORTFOLIO_WARNINGS})
    target_link_libraries(fuzz_${name}_replay PRIVATE ${fuzz_libraries_${name}})
    target_compile_definitions(fuzz_${name}_replay PRIVATE OMPL_PORTFOLIO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    add_test(NAME FuzzRegression.${name}
      COMMAND fuzz_${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
              ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
endforeach()
