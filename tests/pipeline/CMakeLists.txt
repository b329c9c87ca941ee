# pipeline/: the report run end to end, its golden check, the tree lookup, and the
# `dvp report` / `dvp video` / `dvp frames` commands run as programs.
dvp_add_test(NAME dvp_pipeline_tests
  SOURCES report_test.cpp report_golden_test.cpp cli_report_test.cpp cli_tree_test.cpp tree_test.cpp
    generate_test.cpp cli_generate_test.cpp sweep_test.cpp cli_sweep_test.cpp batch_test.cpp
  LIBS dvp::pipeline
  LABELS unit)
target_compile_definitions(dvp_pipeline_tests PRIVATE DVP_BINARY="$<TARGET_FILE:dvp>"
                           DVP_JUNIT_XSD="${PROJECT_SOURCE_DIR}/tests/reports/data/junit.xsd")
add_dependencies(dvp_pipeline_tests dvp)
if(DVP_HAVE_MPI)
  find_program(DVP_MPIEXEC NAMES mpirun mpiexec REQUIRED)
  target_compile_definitions(dvp_pipeline_tests PRIVATE DVP_MPIRUN="${DVP_MPIEXEC}")
endif()
# dvp tune: the spec parser, and the command (tuning and --evaluate) end to end on a
# tiny budget.
dvp_add_test(NAME dvp_pipeline_tune_tests
  SOURCES tune_spec_test.cpp cli_tune_test.cpp cli_tune_evaluate_test.cpp
  LIBS dvp::pipeline
  LABELS unit)
target_compile_definitions(dvp_pipeline_tune_tests PRIVATE DVP_BINARY="$<TARGET_FILE:dvp>")
add_dependencies(dvp_pipeline_tune_tests dvp)
if(DVP_HAVE_MPI)
  target_compile_definitions(dvp_pipeline_tune_tests PRIVATE DVP_MPIRUN="${DVP_MPIEXEC}")
endif()
