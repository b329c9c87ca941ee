// libFuzzer target: a sweep's run file -> dvp::pipeline::parse_sweep_run_file.
#include <cstddef>
#include <cstdint>

#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dvp::fuzz::sweep_run({reinterpret_cast<const char*>(data), size});
  return 0;
}
