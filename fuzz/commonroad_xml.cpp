// libFuzzer target: CommonRoad XML -> dvp::record::import_commonroad (`dvp import commonroad`).
#include <cstddef>
#include <cstdint>

#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dvp::fuzz::commonroad_xml({reinterpret_cast<const char*>(data), size});
  return 0;
}
