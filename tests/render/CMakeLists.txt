dvp_add_test(NAME dvp_render_tests
  SOURCES scene_test.cpp compose_test.cpp cairo_backend_test.cpp gl_backend_test.cpp
          backends_agree_test.cpp frame_test.cpp paper_figures_test.cpp
          frame_layout_test.cpp trail_test.cpp
  LIBS dvp::render dvp::golden
  LABELS unit)

# The camera of review videos (camera.hpp), with Fig. 4 simulated for the measurement
# of its vehicles at step 33.
dvp_add_test(NAME dvp_render_camera_tests
  SOURCES camera_test.cpp
  LIBS dvp::render dvp::sim
  LABELS unit)

# The `dvp render` command run as a program (exit codes, no file on bad input).
dvp_add_test(NAME dvp_render_cli_tests
  SOURCES cli_render_test.cpp
  LIBS dvp::sim
  LABELS unit)
target_compile_definitions(dvp_render_cli_tests PRIVATE DVP_CLI="$<TARGET_FILE:dvp>")
add_dependencies(dvp_render_cli_tests dvp)

# Every GL provider the build has passes the same GL tests: the default one above, each
# other one here (DVP_GL_PROVIDER picks it; render/src/gl_loader.cpp).
foreach(provider ${DVP_GL_PROVIDERS})
  if(NOT provider STREQUAL DVP_GL_DEFAULT_PROVIDER)
    add_test(NAME dvp_render_gl_${provider} COMMAND dvp_render_tests --gtest_filter=GlBackend.*:BackendsAgree.*)
    set_tests_properties(dvp_render_gl_${provider} PROPERTIES ENVIRONMENT DVP_GL_PROVIDER=${provider} LABELS unit)
  endif()
endforeach()
