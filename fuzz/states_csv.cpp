// libFuzzer target: initial states CSV text -> dvp::record::convert_states_csv (`dvp import csv`).
#include <cstddef>
#include <cstdint>

#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dvp::fuzz::states_csv({reinterpret_cast<const char*>(data), size});
  return 0;
}
