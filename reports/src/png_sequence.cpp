// PNG sequences through the project's PNG writer (render/png.hpp) at a fast zlib level.
#include "dvp/reports/png_sequence.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string_view>
#include <system_error>
#include <vector>

#include "dvp/base/error.hpp"
#include "dvp/image/png.hpp"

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
  staged_ = std::make_unique<StagedFolder>(folder_, StagedFolder::Mode::kMerge);
}

namespace {

// The index of a sequence_file_name ("frame-" + at least 5 digits + ".png"), or -1.
long long sequence_index(const std::string& name) {
  constexpr std::string_view kPrefix = "frame-", kSuffix = ".png";
  if (name.size() < kPrefix.size() + 5 + kSuffix.size() ||
      name.compare(0, kPrefix.size(), kPrefix) != 0 ||
      name.compare(name.size() - kSuffix.size(), kSuffix.size(), kSuffix) != 0) {
    return -1;
  }
  const std::string digits =
      name.substr(kPrefix.size(), name.size() - kPrefix.size() - kSuffix.size());
  if (digits.size() > 12) return -1;
  long long index = 0;
  for (const char c : digits) {
    if (c < '0' || c > '9') return -1;
    index = index * 10 + (c - '0');
  }
  return sequence_file_name(static_cast<int>(std::min<long long>(index, 1LL << 30))) == name ? index
                                                                                             : -1;
}

}  // namespace

int PngSequenceWriter::finish() {
  staged_->commit();
  std::vector<fs::path> stale;
  std::error_code ec;
  for (fs::directory_iterator it(folder_, ec), end; !ec && it != end; it.increment(ec)) {
    const long long index = sequence_index(it->path().filename().string());
    std::error_code type_ec;
    if (index >= next_ && !it->is_directory(type_ec)) stale.push_back(it->path());
  }
  int removed = 0;
  for (const auto& file : stale) removed += fs::remove(file, ec) ? 1 : 0;
  return removed;
}

fs::path PngSequenceWriter::push(const image::Image& frame) {
  const std::string name = sequence_file_name(next_);
  try {
    image::write_png(frame, staged_->path() / name, zlib_level_);
  } catch (const InputError&) {
    staged_->rethrow_naming_target();
  }
  ++next_;
  return folder_ / name;
}

}  // namespace dvp::reports
