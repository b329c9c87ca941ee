# ctest dvp_layering: builds each probe of cmake/layering.cmake, a source of a lower
# layer including a higher layer's header, and fails unless every one of them fails to
# compile for want of that header, while the control (a library's own header) compiles.
# cmake -DBUILD=<build dir> -P layering_probes.cmake
include(${BUILD}/layering/probes.cmake)

function(build_probe name out_rc out_text)
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD} --target ${name}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE text)
  set(${out_rc} ${rc} PARENT_SCOPE)
  set(${out_text} "${text}" PARENT_SCOPE)
endfunction()

string(REPLACE ":" ";" parts "${control}")
list(GET parts 0 name)
list(GET parts 1 library)
list(GET parts 2 header)
build_probe(${name} rc text)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "layering: the control, ${header} from ${library}, does not compile:\n${text}")
endif()

set(seen "")
foreach(probe ${probes})
  string(REPLACE ":" ";" parts "${probe}")
  list(GET parts 0 name)
  list(GET parts 1 library)
  list(GET parts 2 header)
  build_probe(${name} rc text)
  string(FIND "${text}" "${header}: No such file" at)
  if(rc EQUAL 0)
    list(APPEND seen "${library} compiles #include \"${header}\"")
  elseif(at EQUAL -1)
    list(APPEND seen "${library} including ${header} fails for another reason:\n${text}")
  endif()
endforeach()
if(seen)
  list(JOIN seen "\n  " lines)
  message(FATAL_ERROR "layering: a lower layer sees a higher one:\n  ${lines}")
endif()
list(LENGTH probes count)
message(STATUS "layering: ${count} includes of a higher layer fail to compile, as they must")
