# ctest -P script: OMPL_PORTFOLIO_COMPILED_MODELS at configure time. A model without an
# applicability record is refused with a message naming it; a model with one is embedded and
# listed in the generated CompiledModels.cpp. Arguments: SOURCE_DIR, WORK_DIR.
file(REMOVE_RECURSE "${WORK_DIR}")
function(configure_with models result output)
  execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/build"
                          -DOMPL_PORTFOLIO_BUILD_TESTS=OFF -DOMPL_PORTFOLIO_BUILD_BENCHMARKS=OFF
                          "-DOMPL_PORTFOLIO_COMPILED_MODELS=${models}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  # CMake wraps a message at 80 columns: match on the text with its line breaks undone.
  string(REGEX REPLACE "[ \n]+" " " text "${out}${err}")
  set(${result} ${rc} PARENT_SCOPE)
  set(${output} "${text}" PARENT_SCOPE)
endfunction()

configure_with("tests/data/gnn_model_without_aggregation_fields.json" rc out)
if(rc EQUAL 0 OR NOT out MATCHES "gnn_model_without_aggregation_fields.json has no applicability section")
  message(FATAL_ERROR "a model without a record was not refused (exit ${rc}):\n${out}")
endif()
configure_with("models/missing.json" rc out)
if(rc EQUAL 0 OR NOT out MATCHES "models/missing.json does not exist")
  message(FATAL_ERROR "a missing model was not refused (exit ${rc}):\n${out}")
endif()

file(REMOVE_RECURSE "${WORK_DIR}")
configure_with("models/nav2d_trees.json" rc out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring with a calibrated model failed:\n${out}")
endif()
file(READ "${WORK_DIR}/build/generated/CompiledModels.cpp" generated)
if(NOT generated MATCHES "\\{\"nav2d_trees.json\", &compiledModelText0\\}")
  message(FATAL_ERROR "the generated list does not name the model:\n${generated}")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
