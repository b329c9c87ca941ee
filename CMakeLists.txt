cmake_minimum_required(VERSION 3.25)
project(dvpsim VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(DVP_WERROR "Treat warnings as errors" ON)

# Determinism (DESIGN.md): no host-specific ISA flags and no unsafe FP maths; -ffp-contract=off so the
# compiler never fuses a*b+c differently between builds or machines.
add_library(dvp_options INTERFACE)
target_compile_options(dvp_options INTERFACE -Wall -Wextra -Wpedantic -ffp-contract=off
                       $<$<BOOL:${DVP_WERROR}>:-Werror>)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

enable_testing()
include(GoogleTest)

add_subdirectory(base)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(golden)
add_subdirectory(reports)
add_subdirectory(pipeline)
add_subdirectory(cli)
add_subdirectory(tests)
add_subdirectory(bench)

include(cmake/layering.cmake)
add_test(NAME dvp_layering COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/layering.cmake)
set_tests_properties(dvp_layering PROPERTIES LABELS unit)
