# The documentation checked (Python, run by ctest): links and the code's citations of
# docs/ resolve, no history in code or docs, and every run record validates against
# docs/run-record.schema.json (Debian's python3-jsonschema, scripts/install-deps.sh test);
# and no product function is longer than the conventions allow (docs/design.md#conventions).
find_program(DVP_PYTHON3 python3)
if(NOT DVP_PYTHON3)
  # No python3: fail loudly rather than skip (make deps-test installs it).
  foreach(name dvp_docs_links dvp_docs_links_selftest dvp_docs_history dvp_run_record_schema
               dvp_function_lengths)
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E false)
  endforeach()
  return()
endif()
add_test(NAME dvp_docs_links COMMAND ${DVP_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py ${PROJECT_SOURCE_DIR})
add_test(NAME dvp_docs_links_selftest
         COMMAND ${DVP_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_links_selftest.py ${PROJECT_SOURCE_DIR})
add_test(NAME dvp_docs_history COMMAND ${DVP_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_history.py ${PROJECT_SOURCE_DIR})
add_test(NAME dvp_run_record_schema
         COMMAND ${DVP_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/run_record_schema_test.py $<TARGET_FILE:dvp>
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
add_test(NAME dvp_function_lengths
         COMMAND ${DVP_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/function_lengths.py --max 80 base record sim
                 tune image render golden reports pipeline cli python
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(dvp_docs_links dvp_docs_links_selftest dvp_docs_history dvp_function_lengths
                     PROPERTIES LABELS unit TIMEOUT 60)
set_tests_properties(dvp_run_record_schema PROPERTIES LABELS unit TIMEOUT 900)
