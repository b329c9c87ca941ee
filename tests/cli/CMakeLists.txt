dvp_add_test(NAME dvp_cli_tests
  SOURCES run_errors_test.cpp cli_errors_test.cpp outputs_test.cpp determinism_test.cpp interop_test.cpp
    check_test.cpp memory_test.cpp help_examples_test.cpp
  LIBS dvp::sim dvp::image
  LABELS unit)
target_compile_definitions(dvp_cli_tests PRIVATE DVP_BINARY="$<TARGET_FILE:dvp>")
add_dependencies(dvp_cli_tests dvp)
