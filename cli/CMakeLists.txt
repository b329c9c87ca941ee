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
  generate.cpp
  sweep.cpp tune.cpp progress_bar.cpp
  export.cpp import.cpp
)
target_link_libraries(dvp PRIVATE dvp::pipeline dvp_options CLI11::CLI11 fmt::fmt)
target_compile_definitions(dvp PRIVATE DVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DVP_VERSION="${PROJECT_VERSION}")
if(TARGET dvp_mpi)
  add_dependencies(dvp dvp_mpi)  # loaded beside dvp under mpirun (pipeline/src/ranks.cpp)
endif()
