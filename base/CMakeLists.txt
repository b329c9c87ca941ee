# dvp_base: the header-only helpers every layer shares (docs/design.md#layers): one-line input
# errors, control-character escaping, whole-file reads, atomic writes, TOML parsing,
# the PRNG, the worker pool and parallel_for.
add_library(dvp_base INTERFACE)
add_library(dvp::base ALIAS dvp_base)
target_include_directories(dvp_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dvp_base INTERFACE fmt::fmt Threads::Threads)

# dvp_plugin: finds and opens the plugins (plugin.hpp). They are all written to
# DVP_PLUGIN_DIR, the dvp executable's folder in the build tree.
set(DVP_PLUGIN_DIR ${PROJECT_BINARY_DIR}/cli CACHE INTERNAL "Where the plugins are built (beside dvp)")
add_library(dvp_plugin STATIC src/plugin.cpp)
add_library(dvp::plugin ALIAS dvp_plugin)
target_link_libraries(dvp_plugin PUBLIC dvp::base PRIVATE dvp_options fmt::fmt ${CMAKE_DL_LIBS})
target_compile_definitions(dvp_plugin PRIVATE DVP_PLUGIN_DIR="${DVP_PLUGIN_DIR}")

# Plugins link every library they use (--no-undefined catches one left out), except in
# the sanitizer and fuzz builds, where clang leaves the sanitizer runtime to the
# executable.
if(DVP_SANITIZE OR DVP_FUZZ)
  set(dvp_plugin_link_checks "" PARENT_SCOPE)
else()
  set(dvp_plugin_link_checks -Wl,--no-undefined PARENT_SCOPE)
endif()
