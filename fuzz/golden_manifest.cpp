// libFuzzer target: golden manifest text -> dvp::golden::parse_manifest.
#include <cstddef>
#include <cstdint>

#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dvp::fuzz::golden_manifest({reinterpret_cast<const char*>(data), size});
  return 0;
}
