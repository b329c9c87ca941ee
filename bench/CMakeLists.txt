# The benchmark programs (docs/benchmarks.md): each prints its own figures, medians and
# side-by-side ratios; `make bench` runs them all.

# Golden comparator throughput; bench/peers/compare_peers.sh runs it side by
# side with pixelmatch (npm) and ImageMagick on the same files.
add_executable(dvp_bench_golden golden_compare.cpp)
target_link_libraries(dvp_bench_golden PRIVATE dvp::golden dvp::image dvp_options fmt::fmt)

# Frame drawing time; bench/peers/render_side_by_side.sh runs it side by side
# with matplotlib (Agg) drawing the same frame from the same run.json.
add_executable(dvp_bench_render render_frame.cpp)
target_link_libraries(dvp_bench_render PRIVATE dvp::render dvp::sim dvp_options fmt::fmt)

# Review-video throughput and `dvp report` wall time: render+encode in memory
# against PNG files + the ffmpeg CLI, side by side; `dvp report` with --jobs 1 and 2.
add_executable(dvp_bench_reports report_video.cpp)
target_link_libraries(dvp_bench_reports PRIVATE dvp::pipeline dvp_options fmt::fmt)
target_compile_definitions(dvp_bench_reports PRIVATE DVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           DVP_BINARY="$<TARGET_FILE:dvp>")
add_dependencies(dvp_bench_reports dvp)

# One MEV's planning update on the 5-MEV use-case.
add_executable(dvp_bench_planner planner_update.cpp)
target_link_libraries(dvp_bench_planner PRIVATE dvp::sim dvp_options benchmark::benchmark)
target_include_directories(dvp_bench_planner PRIVATE ${PROJECT_SOURCE_DIR}/sim/src ${PROJECT_SOURCE_DIR}/sim/src/cost)
target_compile_definitions(dvp_bench_planner PRIVATE DVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Planner scaling with the number of MEVs on a dense six-lane road.
add_executable(dvp_bench_dense dense_road.cpp)
target_link_libraries(dvp_bench_dense PRIVATE dvp::sim dvp_options fmt::fmt)

# The planner's optimality gap: its cost against a much larger search's on the same
# closed-loop planning states (use-cases and generated runs). pipeline/include only for
# the trivial-score constant of `dvp generate` (a header constant: nothing is linked).
add_executable(dvp_bench_optimality optimality_gap.cpp optimality_search.cpp)
target_link_libraries(dvp_bench_optimality PRIVATE dvp::sim dvp_options fmt::fmt nlohmann_json::nlohmann_json
                      Threads::Threads)
target_include_directories(dvp_bench_optimality PRIVATE ${PROJECT_SOURCE_DIR}/sim/src ${PROJECT_SOURCE_DIR}/sim/src/cost
                           ${PROJECT_SOURCE_DIR}/pipeline/include)
target_compile_definitions(dvp_bench_optimality PRIVATE DVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
