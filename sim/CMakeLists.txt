# Header-only base shared by every target: errors and atomic file writes.
add_library(dvp_base INTERFACE)
add_library(dvp::base ALIAS dvp_base)
target_include_directories(dvp_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dvp_base INTERFACE fmt::fmt)

# scenarios/weights.toml is the default weight set; it is embedded at build time so a
# scenario anywhere on disk resolves the same defaults (and a rebuild picks up edits).
set(DVP_WEIGHTS_TOML ${PROJECT_SOURCE_DIR}/scenarios/weights.toml)
set(DVP_WEIGHTS_CPP ${CMAKE_CURRENT_BINARY_DIR}/default_weights_text.cpp)
add_custom_command(
  OUTPUT ${DVP_WEIGHTS_CPP}
  COMMAND ${CMAKE_COMMAND} -DIN=${DVP_WEIGHTS_TOML} -DOUT=${DVP_WEIGHTS_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${DVP_WEIGHTS_TOML} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding scenarios/weights.toml")

add_library(dvp_sim STATIC
  src/scenario_load.cpp
  src/weights_load.cpp
  src/record_json.cpp
  src/geometry.cpp
  src/prediction.cpp
  src/cost/overlap.cpp
  src/cost/collision.cpp
  src/cost/importance.cpp
  src/cost/opponents.cpp
  src/cost/jerk.cpp
  src/cost/forward_accel.cpp
  src/cost/progress.cpp
  src/cost/lane_keeping.cpp
  src/cost/road_keeping.cpp
  src/cost/constraints.cpp
  src/cost/total.cpp
  src/twiddle.cpp
  src/planner.cpp
  src/simulation.cpp
  src/simulator.cpp
  src/outcome.cpp
  src/behaviour.cpp
  ${DVP_WEIGHTS_CPP})
add_library(dvp::sim ALIAS dvp_sim)
target_include_directories(dvp_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/src/cost)
target_link_libraries(dvp_sim PUBLIC dvp_base Eigen3::Eigen fmt::fmt
                      PRIVATE dvp_options nlohmann_json::nlohmann_json PkgConfig::TOMLPP Threads::Threads)
