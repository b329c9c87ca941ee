# The layers of docs/design.md#layers as link rules. Each library's PUBLIC include
# directory is its own root, <folder>/include, holding dvp/<folder>/ and nothing else, so
# a library sees the headers of exactly the libraries it links (directly or through
# their PUBLIC links): an #include of any other layer's header fails to compile.
#   golden/  images in, verdicts out: Image and PNG I/O (image/) only;
#   reports/ pages from the records, frames and verdicts it is handed: never the
#            simulator, never the pipeline;
#   render/  draws what the record holds: never the simulator, golden, reports or pipeline;
#   sim/     the record and base only;
#   record/  the contract every layer shares: base only;
#   tune/    the optimisers of IV.B: base only (the one Twiddle); the pipeline supplies the
#            objective.
#   python/  the dvpsim module binds sim, render and golden as `dvp` uses them: never the
#            pipeline or reports (a notebook chains the stages itself).
# Only pipeline/ (and cli/, bench/, tests/) chain the stages.
#
# Included by the top-level CMakeLists.txt after every library exists: it checks the
# link graph and each include root at configure time, and defines the probes that
# ctest's dvp_layering builds (cmake/layering_probes.cmake): a source of a lower layer
# that includes a higher layer's header, each of which must fail to compile.

# library: the dvp libraries whose headers it may see (its link closure).
set(dvp_layers
    "dvp_base:"
    "dvp_plugin:dvp_base"
    "dvp_record:dvp_base"
    "dvp_sim:dvp_record dvp_base"
    "dvp_tune:dvp_base"
    "dvp_image:dvp_base"
    "dvp_render:dvp_record dvp_image dvp_base dvp_plugin"
    "dvp_golden:dvp_image dvp_base"
    "dvp_reports:dvp_record dvp_render dvp_image dvp_golden dvp_base dvp_plugin"
    "dvp_pipeline:dvp_sim dvp_tune dvp_record dvp_render dvp_image dvp_golden dvp_reports dvp_base dvp_plugin"
    "dvpsim:dvp_sim dvp_record dvp_render dvp_image dvp_golden dvp_base dvp_plugin")

# The dvp libraries `target` links, directly or through PUBLIC (interface) links.
function(dvp_link_closure target out)
  set(seen "")
  set(todo ${target})
  while(todo)
    list(POP_FRONT todo t)
    if(t STREQUAL target)
      get_target_property(links ${t} LINK_LIBRARIES)
      get_target_property(type ${t} TYPE)
      if(type STREQUAL "INTERFACE_LIBRARY")
        get_target_property(links ${t} INTERFACE_LINK_LIBRARIES)
      endif()
    else()
      get_target_property(links ${t} INTERFACE_LINK_LIBRARIES)
    endif()
    foreach(l ${links})
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" l "${l}")
      string(REGEX REPLACE "^dvp::" "dvp_" l "${l}")
      if(l MATCHES "^dvp_" AND NOT l STREQUAL "dvp_options" AND TARGET ${l} AND NOT l IN_LIST seen)
        list(APPEND seen ${l})
        list(APPEND todo ${l})
      endif()
    endforeach()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

foreach(entry ${dvp_layers})
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 target)
  list(LENGTH parts n)
  set(allowed "")
  if(n GREATER 1)
    list(GET parts 1 allowed)
    separate_arguments(allowed)
  endif()
  if(NOT TARGET ${target})
    continue()  # dvpsim is not built in the sanitizer and fuzz builds
  endif()
  dvp_link_closure(${target} closure)
  foreach(l ${closure})
    if(NOT l IN_LIST allowed)
      message(FATAL_ERROR "layering: ${target} links ${l}, which its layer may not use (docs/design.md#layers)")
    endif()
  endforeach()
  # One include root per library: <folder>/include holding dvp/<folder>/ only.
  get_target_property(roots ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(roots)
    list(LENGTH roots count)
    set(inside "")
    set(name "")
    if(count EQUAL 1)
      get_filename_component(folder "${roots}" DIRECTORY)
      get_filename_component(name "${folder}" NAME)
      file(GLOB inside RELATIVE ${roots}/dvp ${roots}/dvp/*)
    endif()
    if(NOT count EQUAL 1 OR NOT inside STREQUAL name)
      message(FATAL_ERROR "layering: ${target}'s public include directories (${roots}) are not one root <folder>/include holding dvp/<folder>/ only")
    endif()
  endif()
endforeach()

# The probes: a source compiled as part of `library` that includes `header` of a layer
# above it. Built only by the dvp_layering test, which expects "No such file" from each,
# and one control that includes the library's own header and must compile.
set(dvp_layering_probes
    "dvp_record:dvp/sim/simulator.hpp"
    "dvp_sim:dvp/render/scene.hpp"
    "dvp_sim:dvp/tune/search.hpp"
    "dvp_image:dvp/render/scene.hpp"
    "dvp_image:dvp/record/record.hpp"
    "dvp_render:dvp/sim/simulator.hpp"
    "dvp_render:dvp/golden/compare.hpp"
    "dvp_render:dvp/reports/html.hpp"
    "dvp_golden:dvp/render/scene.hpp"
    "dvp_golden:dvp/record/record.hpp"
    "dvp_golden:dvp/reports/html.hpp"
    "dvp_reports:dvp/sim/simulator.hpp"
    "dvp_reports:dvp/pipeline/report.hpp"
    "dvp_tune:dvp/sim/simulator.hpp"
    "dvp_tune:dvp/record/record.hpp")
set(dvp_layering_control "dvp_golden:dvp/image/image.hpp")
set(probe_names "")
set(index 0)
foreach(entry ${dvp_layering_probes} ${dvp_layering_control})
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 library)
  list(GET parts 1 header)
  set(name dvp_layering_probe_${index})
  set(source ${PROJECT_BINARY_DIR}/layering/${name}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${header}\"\n")
  add_library(${name} OBJECT EXCLUDE_FROM_ALL ${source})
  target_link_libraries(${name} PRIVATE ${library})
  list(APPEND probe_names "${name}:${library}:${header}")
  math(EXPR index "${index} + 1")
endforeach()
list(POP_BACK probe_names control)
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/layering/probes.cmake
     CONTENT "set(probes \"${probe_names}\")\nset(control \"${control}\")\n")
add_test(NAME dvp_layering
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/layering_probes.cmake)
set_tests_properties(dvp_layering PROPERTIES LABELS unit RUN_SERIAL TRUE)
