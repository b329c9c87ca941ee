# dvp_sim: the simulator (II-III): prediction, cost terms, Twiddle, the DVP planner, the
# two-phase loop and scoring (IV.B.2).
add_library(dvp_sim STATIC
  src/prediction.cpp
  src/cost_memo.cpp
  src/cost/pair_terms.cpp
  src/cost/overlap.cpp
  src/cost/collision.cpp
  src/cost/importance.cpp
  src/cost/opponents.cpp
  src/cost/cells.cpp
  src/cost/jerk.cpp
  src/cost/forward_accel.cpp
  src/cost/progress.cpp
  src/cost/speed_deficit.cpp
  src/starts.cpp
  src/cost/lane_keeping.cpp
  src/cost/road_keeping.cpp
  src/cost/stickiness.cpp
  src/cost/constraints.cpp
  src/cost/total.cpp
  src/planner.cpp
  src/safe_default.cpp
  src/simulation.cpp
  src/simulator.cpp
  src/outcome.cpp)
add_library(dvp::sim ALIAS dvp_sim)
target_include_directories(dvp_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/src/cost)
target_link_libraries(dvp_sim PUBLIC dvp::record PRIVATE dvp_options)
