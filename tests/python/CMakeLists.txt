# The Python module (python/) and the tables pandas reads, checked with Debian's python3
# and its numpy, pandas and matplotlib (scripts/install-deps.sh test).
set(env "PYTHONPATH=${DVP_PYTHON_MODULE_DIR}" "DVP=$<TARGET_FILE:dvp>" "DVP_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
        "MPLBACKEND=Agg")
add_test(NAME dvp_export_pandas
         COMMAND ${DVP_MODULE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/export_pandas_test.py $<TARGET_FILE:dvp>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(dvp_export_pandas PROPERTIES ENVIRONMENT "${env}" LABELS unit TIMEOUT 300)
if(NOT TARGET dvpsim)
  return()  # sanitizer and fuzz builds have no module (python/CMakeLists.txt)
endif()
add_test(NAME dvp_python_module COMMAND ${DVP_MODULE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/dvpsim_test.py)
add_test(NAME dvp_python_docs_example
         COMMAND ${DVP_MODULE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs_example_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(dvp_python_module dvp_python_docs_example
                     PROPERTIES ENVIRONMENT "${env}" LABELS unit TIMEOUT 300)
