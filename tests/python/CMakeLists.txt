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

# `python3 -m pip install .` through the in-tree build backend (pyproject.toml), into a
# folder of the build tree and reusing this build's module target; then the module's
# tests run against the installed copy, from a folder that holds no other dvpsim.
set(DVP_PIP_TARGET ${CMAKE_CURRENT_BINARY_DIR}/pip-installed)
add_test(NAME dvp_python_pip_install
         COMMAND ${DVP_MODULE_PYTHON} -m pip install --no-index --no-cache-dir --disable-pip-version-check
                 --upgrade --target ${DVP_PIP_TARGET} --config-settings build-dir=${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(dvp_python_pip_install PROPERTIES FIXTURES_SETUP dvp_pip LABELS unit TIMEOUT 600)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/pip-elsewhere)
add_test(NAME dvp_python_module_installed COMMAND ${DVP_MODULE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/dvpsim_test.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/pip-elsewhere)
set_tests_properties(dvp_python_module_installed PROPERTIES FIXTURES_REQUIRED dvp_pip LABELS unit TIMEOUT 300
                     ENVIRONMENT "PYTHONPATH=${DVP_PIP_TARGET};DVP=$<TARGET_FILE:dvp>;DVP_SOURCE_DIR=${PROJECT_SOURCE_DIR};DVP_INSTALLED=${DVP_PIP_TARGET}")
