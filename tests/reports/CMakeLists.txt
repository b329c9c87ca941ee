# reports/: video writer, metrics, plots, HTML.
pkg_check_modules(DVP_TEST_LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
dvp_add_test(NAME dvp_reports_tests
  SOURCES video_writer_test.cpp draw_ahead_test.cpp metrics_test.cpp plot_svg_test.cpp html_report_test.cpp png_sequence_test.cpp
    ci_summary_test.cpp tidy_export_test.cpp commonroad_export_test.cpp criticality_test.cpp step_data_test.cpp
    tune_page_test.cpp
  LIBS dvp::reports PkgConfig::DVP_TEST_LIBAV nlohmann_json::nlohmann_json
  LABELS unit)
target_compile_definitions(dvp_reports_tests PRIVATE DVP_JUNIT_XSD="${CMAKE_CURRENT_SOURCE_DIR}/data/junit.xsd")

# A real browser (Debian's /usr/bin/chromium, headless, through playwright-core from
# tests/reports/browser; `make deps-test` installs both): the dvp binary writes a
# folder (a report of a short scenario; a sweep of it, with its worst run's page), then
# its index.html and a page it links to are opened from file:// and checked (console,
# images, video metadata and duration); screenshots land in the build folder.
find_program(DVP_NODE node)
function(dvp_browser_check name folder)  # ARGN: the dvp command writing `folder`
  add_test(NAME ${name}_write COMMAND $<TARGET_FILE:dvp> ${ARGN})
  set_tests_properties(${name}_write PROPERTIES FIXTURES_SETUP ${name} LABELS browser TIMEOUT 300)
  if(DVP_NODE)
    add_test(NAME ${name}
             COMMAND ${DVP_NODE} check_report.js ${folder} ${CMAKE_CURRENT_BINARY_DIR}/${name}-shots
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/browser)
  else()
    # No node: fail loudly rather than skip (make deps-test installs it).
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E false)
  endif()
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED ${name} LABELS browser TIMEOUT 180)
endfunction()
set(DVP_BROWSER_REPORT ${CMAKE_CURRENT_BINARY_DIR}/browser-report)
dvp_browser_check(dvp_reports_browser ${DVP_BROWSER_REPORT}
                  report ${CMAKE_CURRENT_SOURCE_DIR}/data/browser_xss.toml -o ${DVP_BROWSER_REPORT}
                  --size 640x240 --preset veryfast)
set(DVP_BROWSER_SWEEP ${CMAKE_CURRENT_BINARY_DIR}/browser-sweep)
dvp_browser_check(dvp_reports_browser_sweep ${DVP_BROWSER_SWEEP}
                  sweep ${CMAKE_CURRENT_SOURCE_DIR}/data/browser_sweep.toml -o ${DVP_BROWSER_SWEEP}
                  --worst 1 --jobs 1)

# golden.html of a failing case (golden_fixture.py: a blank baseline), opened at
# 1440x900: baseline | actual | diff in one row and the swipe / onion-skin comparison.
set(DVP_BROWSER_GOLDEN ${CMAKE_CURRENT_BINARY_DIR}/browser-golden)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME dvp_golden_browser_write
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/golden_fixture.py $<TARGET_FILE:dvp>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/browser_xss.toml ${DVP_BROWSER_GOLDEN})
set_tests_properties(dvp_golden_browser_write PROPERTIES FIXTURES_SETUP dvp_golden_browser LABELS browser TIMEOUT 120)
if(DVP_NODE)
  add_test(NAME dvp_golden_browser
           COMMAND ${DVP_NODE} check_golden.js ${DVP_BROWSER_GOLDEN}/out ${CMAKE_CURRENT_BINARY_DIR}/dvp_golden_browser-shots
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/browser)
else()
  add_test(NAME dvp_golden_browser COMMAND ${CMAKE_COMMAND} -E false)
endif()
set_tests_properties(dvp_golden_browser PROPERTIES FIXTURES_REQUIRED dvp_golden_browser LABELS browser TIMEOUT 180)
