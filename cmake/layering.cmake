# The layers of docs/design.md#layers, checked (ctest dvp_layering runs this with -P; the top-level
# CMakeLists.txt includes it to check the link graph at configure time):
#   golden/  images in, verdicts out: nothing of the simulator, the drawing code, reports
#            or the pipeline (Image and PNG I/O only from render/);
#   reports/ pages from the records, frames and verdicts it is handed: never the
#            simulator, never the pipeline, never a scenario file;
#   render/  draws what the record holds: never the simulator, golden, reports or pipeline;
#   sim/     nothing above it;
#   tune/    the optimisers of IV.B: nothing of the project (the pipeline supplies the objective).
#   python/  the dvpsim module binds sim, render and golden as `dvp` uses them: never the
#            pipeline or reports (a notebook chains the stages itself).
# Only pipeline/ (and cli/, bench/, tests/) chain the stages.

if(CMAKE_SCRIPT_MODE_FILE)
  set(violations "")
  function(forbid folder regex why)
    file(GLOB_RECURSE files ${SRC}/${folder}/*.cpp ${SRC}/${folder}/*.hpp ${SRC}/${folder}/*.inl)
    foreach(f ${files})
      file(STRINGS ${f} lines REGEX "${regex}")
      foreach(line ${lines})
        file(RELATIVE_PATH rel ${SRC} ${f})
        list(APPEND violations "${rel}: ${line} (${why})")
      endforeach()
    endforeach()
    set(violations "${violations}" PARENT_SCOPE)
  endfunction()
  forbid(golden "#include \"dvp/(sim|reports|pipeline)/" "golden never knows the simulator, reports or the pipeline")
  forbid(golden "#include \"dvp/render/([^ip]|i[^m]|p[^n])" "golden uses render's Image and PNG I/O only")
  forbid(reports "#include \"dvp/(pipeline)/|#include \"dvp/sim/(simulator|behaviour)\\.hpp" "reports never simulates")
  forbid(reports "load_scenario|parse_scenario_text" "reports never opens a scenario file")
  forbid(render "#include \"dvp/(golden|reports|pipeline)/|#include \"dvp/sim/(simulator|behaviour)\\.hpp"
         "render draws what the record holds")
  forbid(sim "#include \"dvp/(render|golden|reports|pipeline)/" "sim is the bottom layer")
  forbid(python "#include \"dvp/(pipeline|reports)/" "the Python module binds sim, render and golden only")
  forbid(tune "#include \"dvp/(base|sim|render|golden|reports|pipeline)/" "tune is optimisation alone: points in, values out")
  if(violations)
    list(JOIN violations "\n  " text)
    message(FATAL_ERROR "layering: ${text}")
  endif()
  message(STATUS "layering: golden, reports, render, sim, tune and python include only what their layer may")
else()
  # Configure time: the link graph says the same.
  foreach(pair "dvp_golden;dvp::sim|dvp::record|dvp::render|dvp::reports|dvp::pipeline"
               "dvp_reports;dvp::sim|dvp::pipeline" "dvp_render;dvp::sim|dvp::golden|dvp::reports|dvp::pipeline")
    list(GET pair 0 target)
    list(GET pair 1 banned)
    get_target_property(links ${target} LINK_LIBRARIES)
    foreach(l ${links})
      if(l MATCHES "^(${banned})$")
        message(FATAL_ERROR "layering: ${target} links ${l}")
      endif()
    endforeach()
  endforeach()
endif()
