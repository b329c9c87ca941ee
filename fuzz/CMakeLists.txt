# libFuzzer targets (DVP_FUZZ=ON, clang): one per loader of user input, each a few lines
# around fuzz_inputs.hpp. The top-level CMakeLists.txt already compiles every library
# with ASan, UBSan and fuzzer coverage; `make fuzz` (fuzz/run.sh) seeds and runs them.
foreach(target scenario_toml weights_toml run_json png_decode golden_manifest states_csv commonroad_xml
               sweep_run)
  add_executable(dvp_fuzz_${target} ${target}.cpp)
  # fuzz_inputs.hpp holds every target's call, a sweep's run file (pipeline) among them.
  target_link_libraries(dvp_fuzz_${target} PRIVATE dvp::sim dvp::image dvp::golden dvp::pipeline dvp_options)
  target_compile_definitions(dvp_fuzz_${target} PRIVATE DVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(dvp_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  list(APPEND dvp_fuzzers dvp_fuzz_${target})
endforeach()
add_custom_target(dvp_fuzzers DEPENDS ${dvp_fuzzers})
