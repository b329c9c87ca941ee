# dvp_pipeline (docs/design.md#layers): the only code that chains scenario ->
# simulate -> record -> draw -> compare -> encode -> write, for `dvp report`,
# `dvp golden check|update`, `dvp figures`, `dvp generate` (it simulates candidates to
# skip trivial ones) and the golden ctests. Every library below it
# takes values and returns values.
pkg_check_modules(PIPELINE_LIBS REQUIRED IMPORTED_TARGET freetype2)
execute_process(COMMAND dpkg-query -W -f=\${Version} libosmesa6
                OUTPUT_VARIABLE DVP_MESA_VERSION ERROR_QUIET RESULT_VARIABLE mesa_rc)
if(NOT mesa_rc EQUAL 0 OR DVP_MESA_VERSION STREQUAL "")
  pkg_get_variable(DVP_MESA_VERSION osmesa version)
  set(DVP_MESA_VERSION "osmesa ${DVP_MESA_VERSION}")
endif()

add_library(dvp_pipeline STATIC
  src/tree.cpp
  src/figures.cpp
  src/golden_frames.cpp
  src/report.cpp
  src/run_video.cpp
  src/run_file.cpp
  src/report_golden.cpp
  src/report_cache.cpp
  src/generate.cpp
  src/sweep_spec.cpp
  src/sweep_rows.cpp
  src/sweep_plan.cpp
  src/sweep_folder.cpp
  src/sweep_outputs.cpp
  src/sweep_run.cpp
  src/sweep_merge.cpp
  src/batch.cpp
  src/make_dir.cpp
  src/ranks.cpp
  src/tune_spec.cpp
  src/tune_objective.cpp
  src/tune_cache.cpp
  src/tune_outputs.cpp
  src/tune.cpp
  src/tune_evaluate.cpp
  src/tune_points.cpp)
add_library(dvp::pipeline ALIAS dvp_pipeline)
# The chains behind `dvp frames`, `render`, `export`, `check`, `golden` and `video`: each
# command parses its options and calls one of these.
target_sources(dvp_pipeline PRIVATE src/frames.cpp src/render_step.cpp src/export_run.cpp
               src/check.cpp src/golden_run.cpp)
target_include_directories(dvp_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dvp_pipeline PUBLIC dvp::sim dvp::tune dvp::render dvp::golden dvp::reports
                      PRIVATE dvp_options PkgConfig::PIPELINE_LIBS PkgConfig::TOMLPP nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
# OpenMPI (Debian's libopenmpi-dev, in scripts/install-deps.sh): `mpirun -np K dvp sweep`
# spreads runs over ranks (ranks.hpp). Only libdvp_mpi.so links it, written beside the
# dvp executable and loaded by ranks.cpp when mpirun started the process, so plain
# `dvp` never loads libmpi. Without OpenMPI, dvp builds and runs as one rank.
find_package(MPI COMPONENTS C)
target_link_libraries(dvp_pipeline PRIVATE ${CMAKE_DL_LIBS})
if(MPI_C_FOUND)
  add_library(dvp_mpi MODULE src/mpi_plugin.cpp)
  target_link_libraries(dvp_mpi PRIVATE MPI::MPI_C dvp_options)
  # The C API only: mpi.h in C++ would pull in the long-deprecated C++ bindings.
  target_compile_definitions(dvp_mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
  set_target_properties(dvp_mpi PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/cli)
endif()
set(DVP_HAVE_MPI ${MPI_C_FOUND} PARENT_SCOPE)
target_compile_definitions(dvp_pipeline PRIVATE
  DVP_MESA_VERSION="${DVP_MESA_VERSION}"
  DVP_FONT_FILE="${DVP_FONT_FILE}"
  DVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DVP_VERSION="${PROJECT_VERSION}")
