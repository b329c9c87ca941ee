#pragma once
// Writes PNG files of any colour type and bit depth straight through libpng, so the
// reader can be tested on layouts the project's own writer never produces.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace dvp::test {

struct RawPng {
  int width = 0;
  int height = 0;
  int color_type = 0;  // PNG_COLOR_TYPE_*
  int bit_depth = 8;
  bool interlaced = false;
  // Packed rows as the PNG stores them (16-bit samples big-endian), height * row bytes.
  std::vector<std::uint8_t> rows;
  std::vector<std::uint8_t> palette_rgb;   // 3 bytes per entry
  std::vector<std::uint8_t> trns_alpha;    // palette images: alpha per entry
  std::optional<std::uint16_t> trns_grey;  // grey images: the transparent grey value
};

// Encodes with libpng; throws std::runtime_error on failure.
std::string encode_raw_png(const RawPng& png);

void write_bytes(const std::filesystem::path& file, const std::string& bytes);
std::string read_bytes(const std::filesystem::path& file);

// A fresh empty folder under the system temporary folder, removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace dvp::test
