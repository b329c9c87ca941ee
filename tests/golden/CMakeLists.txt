# Comparator, PNG I/O, manifest and check/update unit tests (label `unit`), then the
# manifest-driven golden suite (label `golden`).
find_package(PNG REQUIRED)
dvp_add_test(NAME dvp_golden_tests
  SOURCES compare_test.cpp png_test.cpp png_fixtures.cpp manifest_test.cpp versions_test.cpp check_test.cpp
  LIBS dvp::golden dvp::image dvp::reports PNG::PNG
  LABELS unit)

# One test per golden/manifest.toml case; actual and diff images of failures go to
# <build>/tests/golden/golden-out/. Bless baselines with `dvp golden update`.
dvp_add_test(NAME dvp_golden_suite
  SOURCES golden_suite_test.cpp png_fixtures.cpp
  LIBS dvp::pipeline PNG::PNG
  LABELS golden)
target_compile_definitions(dvp_golden_suite PRIVATE DVP_GOLDEN_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/golden-out")
# The test list comes from the manifest: rebuild (and so re-discover) when it changes.
set_property(SOURCE golden_suite_test.cpp APPEND PROPERTY OBJECT_DEPENDS ${PROJECT_SOURCE_DIR}/golden/manifest.toml)

# The GL golden cases again with each GL provider other than the build's default, so
# EGL and OSMesa both match the baselines.
foreach(provider ${DVP_GL_PROVIDERS})
  if(NOT provider STREQUAL DVP_GL_DEFAULT_PROVIDER)
    add_test(NAME dvp_golden_gl_${provider} COMMAND dvp_golden_suite --gtest_filter=Manifest/GoldenCaseTest.*/gl_*)
    set_tests_properties(dvp_golden_gl_${provider} PROPERTIES ENVIRONMENT DVP_GL_PROVIDER=${provider} LABELS golden)
  endif()
endforeach()
