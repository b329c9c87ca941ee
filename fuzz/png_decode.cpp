// libFuzzer target: PNG bytes -> dvp::image::decode_png.
#include <cstddef>
#include <cstdint>

#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dvp::fuzz::png_decode({reinterpret_cast<const char*>(data), size});
  return 0;
}
