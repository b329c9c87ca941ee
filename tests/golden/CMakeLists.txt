# Comparator and PNG I/O unit tests (label `unit`). The manifest-driven golden suite
# (label `golden`) is defined below it.
find_package(PNG REQUIRED)
dvp_add_test(NAME dvp_golden_tests
  SOURCES compare_test.cpp png_test.cpp png_fixtures.cpp
  LIBS dvp::golden dvp::image PNG::PNG
  LABELS unit)
