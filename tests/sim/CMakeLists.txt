dvp_add_test(NAME dvp_sim_tests
  SOURCES
    prediction_test.cpp
    cost_overlap_test.cpp
    cost_collision_test.cpp
    cost_importance_test.cpp
    cost_opponents_test.cpp
    cost_total_test.cpp
    simulation_test.cpp
    cost_jerk_test.cpp
    cost_forward_accel_test.cpp
    cost_progress_test.cpp
    cost_speed_deficit_test.cpp
    starts_test.cpp
    planner_starts_test.cpp
    cost_lane_keeping_test.cpp
    cost_road_keeping_test.cpp
    cost_stickiness_test.cpp
    planner_remedies_test.cpp
    v2v_test.cpp
    cost_constraints_test.cpp
    twiddle_test.cpp
    planner_test.cpp
    cost_memo_test.cpp
    safe_default_test.cpp
    simulator_test.cpp
    paper_behaviour_test.cpp
    recorded_track_test.cpp
  LIBS dvp::sim nlohmann_json::nlohmann_json
  LABELS unit)
target_include_directories(dvp_sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/sim/src ${PROJECT_SOURCE_DIR}/sim/src/cost)
