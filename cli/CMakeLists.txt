add_executable(dvp
  main.cpp
  scenario_args.cpp
  run.cpp
  check.cpp
  golden.cpp
  render.cpp
  figures.cpp
  frame_args.cpp video.cpp frames.cpp report.cpp
  option_checks.cpp
)
target_link_libraries(dvp PRIVATE dvp::sim dvp_options CLI11::CLI11 fmt::fmt)
target_link_libraries(dvp PRIVATE PkgConfig::TOMLPP)  # scenario_args.cpp reads --weights files
target_link_libraries(dvp PRIVATE dvp::golden_frames)
target_link_libraries(dvp PRIVATE dvp::render)
target_link_libraries(dvp PRIVATE dvp::reports)
target_compile_definitions(dvp PRIVATE DVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
