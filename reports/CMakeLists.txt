# dvp_reports: MP4/WebM videos, PNG sequences, outcome metrics, SVG plots and the HTML
# pages, from the run records, frames and verdicts it is handed (it never simulates and
# never opens a scenario file).
add_library(dvp_reports STATIC
  src/video_options.cpp
  src/video_writer.cpp
  src/draw_ahead.cpp
  src/png_sequence.cpp
  src/metrics.cpp
  src/plot_svg.cpp
  src/html_report.cpp
  src/step_data.cpp
  src/golden_page.cpp
  src/sweep.cpp
  src/ci_summary.cpp
  src/tune_page.cpp
  src/tidy_export.cpp
  src/commonroad_export.cpp
  src/criticality.cpp)
add_library(dvp::reports ALIAS dvp_reports)
target_include_directories(dvp_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dvp_reports PUBLIC dvp::record dvp::render dvp::image dvp::golden fmt::fmt
                      PRIVATE dvp_options dvp::plugin Threads::Threads)

# libdvp_video.so (src/video_plugin.hpp): the encoder on libavcodec (x264, libvpx) and
# libavformat, beside dvp, so only a command that writes a video loads the codec stack.
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil)
add_library(dvp_video MODULE src/video_encoder.cpp src/rgba_to_yuv.cpp src/video_options.cpp)
target_include_directories(dvp_video PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src
                           ${PROJECT_SOURCE_DIR}/image/include)
target_link_libraries(dvp_video PRIVATE dvp::base dvp_options fmt::fmt PkgConfig::LIBAV)
target_link_options(dvp_video PRIVATE -Wl,--as-needed ${dvp_plugin_link_checks})
set_target_properties(dvp_video PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${DVP_PLUGIN_DIR})
add_dependencies(dvp_reports dvp_video)  # whatever encodes can find it
