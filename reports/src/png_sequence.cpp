// PNG sequences through the project's PNG writer (render/png.hpp) at a fast zlib level.
#include "dvp/reports/png_sequence.hpp"

#include <fmt/format.h>

#include <system_error>

#include "dvp/base/error.hpp"
#include "dvp/render/png.hpp"

namespace dvp::reports {
namespace fs = std::filesystem;

std::string sequence_file_name(int index) { return fmt::format("frame-{:05d}.png", index); }

PngSequenceWriter::PngSequenceWriter(fs::path folder, int zlib_level)
    : folder_(std::move(folder)), zlib_level_(zlib_level) {
  if (zlib_level < 0 || zlib_level > 9) {
    throw InputError(folder_.string(), fmt::format("zlib level must be 0..9, got {}", zlib_level));
  }
  std::error_code ec;
  if (fs::exists(folder_, ec) && !fs::is_directory(folder_, ec)) {
    throw InputError(folder_.string(), "cannot write frames: exists and is not a folder");
  }
  fs::create_directories(folder_, ec);
  if (ec || !fs::is_directory(folder_)) {
    throw InputError(folder_.string(), fmt::format("cannot create the folder: {}", ec.message()));
  }
}

fs::path PngSequenceWriter::push(const render::Image& frame) {
  const fs::path file = folder_ / sequence_file_name(next_);
  render::write_png(frame, file, zlib_level_);
  ++next_;
  return file;
}

}  // namespace dvp::reports
