# Tests mirror the tree (docs/design.md#conventions): tests/<folder>/..._test.cpp for
# <folder>/src/....
# One GoogleTest executable per library so each can be built and run on its own;
# `dvp_tests` builds them all.
add_custom_target(dvp_tests)

# dvp_add_test(NAME target SOURCES ... LIBS ... [LABELS ...])
function(dvp_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} dvp_options GTest::gtest GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE DVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${T_NAME} PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
  add_dependencies(dvp_tests ${T_NAME})
endfunction()

foreach(dir base record sim tune render golden reports pipeline cli python fuzz bench docs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The tuning scripts (Python, run by ctest): the weight search and the layout sweep.
find_program(DVP_PYTHON3 python3)
foreach(script tune_weights layout_sweep)
  if(DVP_PYTHON3)
    add_test(NAME dvp_${script}
             COMMAND ${DVP_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/${script}_test.py $<TARGET_FILE:dvp>
                     ${PROJECT_SOURCE_DIR})
  else()
    # No python3: fail loudly rather than skip (make deps-test installs it).
    add_test(NAME dvp_${script} COMMAND ${CMAKE_COMMAND} -E false)
  endif()
  set_tests_properties(dvp_${script} PROPERTIES LABELS unit)
endforeach()
