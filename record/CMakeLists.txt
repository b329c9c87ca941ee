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

# dvp_record: the contract every layer shares (docs/run-record.md): scenarios,
# weights and planner settings, run records, their limits, TOML and JSON I/O, and the
# rectangle geometry the loader checks overlaps with, the IV.B.1 random scenario
# generator (it only writes and parses scenario text), and the acceptance criteria
# scenarios declare, measured on records. No simulation code.
add_library(dvp_record STATIC
  src/scenario_load.cpp
  src/overrides.cpp
  src/parameter_registry.cpp
  src/weights_load.cpp
  src/profile.cpp
  src/record_json.cpp
  src/step_text.cpp
  src/geometry.cpp
  src/generate.cpp
  src/generate_dense.cpp
  src/states_csv.cpp
  src/recorded_track.cpp
  src/commonroad_xml.cpp
  src/commonroad_road.cpp
  src/commonroad_import.cpp
  src/collision_class.cpp
  src/criterion_kinds.cpp
  src/criteria.cpp
  src/criteria_plans.cpp
  src/criteria_motion.cpp
  src/criteria_traffic.cpp
  ${DVP_WEIGHTS_CPP})
add_library(dvp::record ALIAS dvp_record)
target_include_directories(dvp_record PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dvp_record PUBLIC dvp_base Eigen3::Eigen fmt::fmt
                      PRIVATE dvp_options nlohmann_json::nlohmann_json PkgConfig::TOMLPP pugixml::pugixml)
