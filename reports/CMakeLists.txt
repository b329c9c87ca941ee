# dvp_reports: MP4/WebM videos, PNG sequences, outcome metrics, SVG plots and the HTML
# pages, from the run records, frames and verdicts it is handed (it never simulates and
# never opens a scenario file).
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)

add_library(dvp_reports STATIC
  src/video_writer.cpp
  src/png_sequence.cpp
  src/metrics.cpp
  src/plot_svg.cpp
  src/html_report.cpp
  src/step_data.cpp
  src/golden_page.cpp
  src/sweep.cpp
  src/ci_summary.cpp
  src/tune_page.cpp
  src/tidy_export.cpp)
add_library(dvp::reports ALIAS dvp_reports)
target_include_directories(dvp_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dvp_reports PUBLIC dvp::record dvp::render dvp::image dvp::golden fmt::fmt
                      PRIVATE dvp_options PkgConfig::LIBAV Threads::Threads)
