// libFuzzer target: run.json text -> dvp::record::parse_run.
#include <cstddef>
#include <cstdint>

#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dvp::fuzz::run_json({reinterpret_cast<const char*>(data), size});
  return 0;
}
