#include "png_fixtures.hpp"

#include <png.h>
#include <unistd.h>

#include <csetjmp>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>

namespace dvp::test {
namespace {

void append(png_structp png, png_bytep data, std::size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}
void no_flush(png_structp) {}

// Only trivially destructible locals between setjmp and any longjmp.
bool encode(png_structp png, png_infop info, const RawPng* raw, png_bytepp rows, png_colorp palette,
            png_color_16p trns_colour) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, static_cast<png_uint_32>(raw->width),
               static_cast<png_uint_32>(raw->height), raw->bit_depth, raw->color_type,
               raw->interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (palette != nullptr)
    png_set_PLTE(png, info, palette, static_cast<int>(raw->palette_rgb.size() / 3));
  if (!raw->trns_alpha.empty()) {
    png_set_tRNS(png, info, raw->trns_alpha.data(), static_cast<int>(raw->trns_alpha.size()),
                 nullptr);
  } else if (trns_colour != nullptr) {
    png_set_tRNS(png, info, nullptr, 0, trns_colour);
  }
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

std::string encode_raw_png(const RawPng& raw) {
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_set_write_fn(png, &out, append, no_flush);
  const std::size_t row_bytes = raw.rows.size() / static_cast<std::size_t>(raw.height);
  std::vector<png_bytep> rows(static_cast<std::size_t>(raw.height));
  auto* base = const_cast<png_bytep>(raw.rows.data());
  for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = base + y * row_bytes;
  std::vector<png_color> palette;
  for (std::size_t i = 0; i + 2 < raw.palette_rgb.size(); i += 3) {
    palette.push_back(
        png_color{raw.palette_rgb[i], raw.palette_rgb[i + 1], raw.palette_rgb[i + 2]});
  }
  png_color_16 trns{};
  trns.gray = raw.trns_grey.value_or(0);
  const bool ok = encode(png, info, &raw, rows.data(), palette.empty() ? nullptr : palette.data(),
                         raw.trns_grey ? &trns : nullptr);
  png_destroy_write_struct(&png, &info);
  if (!ok) throw std::runtime_error("encode_raw_png: libpng failed");
  return out;
}

void write_bytes(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("write_bytes: cannot write " + file.string());
}

std::string read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("read_bytes: cannot open " + file.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TempDir::TempDir() {
  std::random_device rd;
  for (int attempt = 0; attempt < 100; ++attempt) {
    auto candidate = std::filesystem::temp_directory_path() /
                     ("dvp-golden-test-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
    if (std::filesystem::create_directory(candidate)) {
      path_ = candidate;
      return;
    }
  }
  throw std::runtime_error("TempDir: cannot create a temporary folder");
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace dvp::test
