dvp_add_test(NAME dvp_render_tests
  SOURCES scene_test.cpp compose_test.cpp cairo_backend_test.cpp gl_backend_test.cpp
          backends_agree_test.cpp frame_test.cpp paper_figures_test.cpp
  LIBS dvp::render
  LABELS unit)
