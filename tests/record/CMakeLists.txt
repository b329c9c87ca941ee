# The record layer's tests: scenario and weights loading, limits, run records, geometry,
# the generator, collision classes, acceptance criteria and the importers. Some simulate
# a scenario to have a record to check, so they link the simulator too.
dvp_add_test(NAME dvp_record_tests
  SOURCES
    geometry_test.cpp
    generate_test.cpp
    generate_dense_test.cpp
    profile_test.cpp
    collision_class_test.cpp
    scenario_load_test.cpp
    limits_test.cpp
    overrides_test.cpp
    record_json_test.cpp
    step_text_test.cpp
    states_csv_test.cpp
    criteria_test.cpp
    criteria_load_test.cpp
    commonroad_test.cpp
    commonroad_data_test.cpp
    parameter_registry_test.cpp
  LIBS dvp::record dvp::sim nlohmann_json::nlohmann_json PkgConfig::TOMLPP
  LABELS unit)
target_include_directories(dvp_record_tests PRIVATE ${PROJECT_SOURCE_DIR}/record/src)
