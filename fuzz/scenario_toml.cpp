// libFuzzer target: scenario file text -> dvp::record::parse_scenario_text.
#include <cstddef>
#include <cstdint>

#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dvp::fuzz::scenario_toml({reinterpret_cast<const char*>(data), size});
  return 0;
}
