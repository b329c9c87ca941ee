// libFuzzer target: weight file text -> dvp::record::parse_parameters over the default weights and
// [planner].
#include <cstddef>
#include <cstdint>

#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dvp::fuzz::weights_toml({reinterpret_cast<const char*>(data), size});
  return 0;
}
