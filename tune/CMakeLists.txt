# dvp_tune: the meta-optimisers of IV.B (Twiddle, a genetic algorithm with dynamic niche
# sharing, CMA-ES, random search) as pure functions over the unit cube: points in,
# objective values back through a callback, a result out. No I/O, no simulator: the
# pipeline (pipeline/src/tune*.cpp) supplies the objective. Twiddle is base's, the one the
# planner uses too.
add_library(dvp_tune STATIC
  src/random.cpp
  src/history.cpp
  src/twiddle.cpp
  src/genetic.cpp
  src/cmaes.cpp
  src/random_search.cpp)
add_library(dvp::tune ALIAS dvp_tune)
target_include_directories(dvp_tune PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dvp_tune PUBLIC Eigen3::Eigen PRIVATE dvp_base dvp_options)
