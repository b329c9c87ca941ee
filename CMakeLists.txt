cmake_minimum_required(VERSION 3.25)
project(dvpsim VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The static libraries also link into the Python module (python/), a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(DVP_WERROR "Treat warnings as errors" ON)
# Reliability builds; `make test-sanitize` and `make fuzz` set them up.
option(DVP_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DVP_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; instruments every target)" OFF)

if(DVP_SANITIZE OR DVP_FUZZ)
  # Any UB report stops the program, so a test or a fuzzer run fails instead of printing.
  set(dvp_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options(${dvp_sanitizers})
  add_link_options(${dvp_sanitizers})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC's manual: sanitizers raise the rate of false -Wmaybe-uninitialized warnings
    # (GCC 12 flags std::regex internals in the tests), so that one is off here.
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(DVP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DVP_FUZZ needs clang and libFuzzer: configure with CC=clang CXX=clang++")
  endif()
  # Coverage feedback in every library; only the fuzz targets link libFuzzer's main().
  # toml++ stays Debian's shared library, as in every other build, so it is neither
  # instrumented nor checked: compiled header-only with these flags, toml++ 3.3.0 itself
  # asserts on "[=" and reaches TOML_UNREACHABLE on some non-ASCII characters (fixed
  # upstream by toml++ pull requests 301 and 305), inputs that the shipped library
  # reports as parse errors (tests/fuzz_regressions/scenario_toml/ keeps both).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Determinism (docs/design.md#determinism): no host-specific ISA flags and no unsafe FP maths; -ffp-contract=off so the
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
find_package(pugixml REQUIRED)  # `dvp import commonroad`
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

enable_testing()
include(GoogleTest)

add_subdirectory(base)
add_subdirectory(record)
add_subdirectory(sim)
add_subdirectory(tune)
add_subdirectory(image)
add_subdirectory(render)
add_subdirectory(golden)
add_subdirectory(reports)
add_subdirectory(pipeline)
add_subdirectory(cli)
add_subdirectory(python)
add_subdirectory(tests)
add_subdirectory(bench)
if(DVP_FUZZ)
  add_subdirectory(fuzz)
endif()

# The layers as link rules, checked here and by ctest's dvp_layering (docs/design.md#layers).
include(cmake/layering.cmake)
