# The dvpsim Python module (pybind11, Debian's pybind11-dev), built into this folder of
# the build tree: PYTHONPATH=build/python python3 -c "import dvpsim".
#
# Built for Debian's python3, whose python3-numpy the module's arrays and tests use
# (a pyenv or virtual-environment python3 earlier on PATH may have no numpy);
# -DPython3_EXECUTABLE=... picks another interpreter.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(DVP_MODULE_PYTHON ${Python3_EXECUTABLE} PARENT_SCOPE)  # runs tests/python/
if(DVP_SANITIZE OR DVP_FUZZ)
  # An instrumented module would need the sanitizer runtime preloaded into python3; the
  # module is built and tested in the plain build only.
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimisation (its warnings would surface only at link time,
# outside -Werror) and no stripping; the libraries are built as for dvp.
pybind11_add_module(dvpsim NO_EXTRAS module.cpp record_arrays.cpp scenario_text.cpp numpy_check.cpp)
target_link_libraries(dvpsim PRIVATE dvp::sim dvp::render dvp::golden dvp_options fmt::fmt)
target_compile_definitions(dvpsim PRIVATE DVP_VERSION="${PROJECT_VERSION}")  # dvpsim.__version__
set_target_properties(dvpsim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set(DVP_PYTHON_MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
