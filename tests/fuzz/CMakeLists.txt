# Inputs the fuzz targets (fuzz/) found, replayed in the normal build by `make test`.
dvp_add_test(NAME dvp_fuzz_regression_tests
  SOURCES regressions_test.cpp
  LIBS dvp::sim dvp::image dvp::golden dvp::pipeline
  LABELS unit)
target_include_directories(dvp_fuzz_regression_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
