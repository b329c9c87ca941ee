# Filled in by the bench work (see DESIGN.md).

# Golden comparator throughput (issue 5); bench/peers/compare_peers.sh runs it side by
# side with pixelmatch (npm) and ImageMagick on the same files.
add_executable(dvp_bench_golden golden_compare.cpp)
target_link_libraries(dvp_bench_golden PRIVATE dvp::golden dvp::image dvp_options fmt::fmt)

# Frame drawing time (issue 4); bench/peers/render_side_by_side.sh runs it side by side
# with matplotlib (Agg) drawing the same frame from the same run.json.
add_executable(dvp_bench_render render_frame.cpp)
target_link_libraries(dvp_bench_render PRIVATE dvp::render dvp::sim dvp_options fmt::fmt)
