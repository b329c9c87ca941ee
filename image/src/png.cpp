// PNG I/O through libpng's classic API.
//
// libpng reports errors by longjmp-ing back to a setjmp point. A longjmp that skips a
// C++ destructor is undefined behaviour, so every function that calls setjmp below
// holds only trivially destructible locals, and every object with a destructor (the
// pixel buffer, the row pointers, the libpng handles' guard) lives in its caller. The
// error callback copies libpng's message into a fixed buffer and longjmps; the caller
// then throws an ordinary C++ exception. No exception ever crosses a libpng frame.
#include "dvp/image/png.hpp"

#include <fmt/format.h>
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/whole_file.hpp"

namespace dvp::image {
namespace {

// 2^26 pixels (256 MiB of RGBA, 8192x8192): the largest frame dvp draws, low enough to
// refuse a hostile header before allocating.
constexpr std::uint64_t kMaxPixels = std::uint64_t{1} << 26;
// Deflate cannot expand data by more than about 1032:1 (RFC 1951's longest match per
// fewest bits), so a file that claims more pixel data than that is truncated or corrupt:
// refused from its header, before a large image is allocated for it.
constexpr std::uint64_t kMaxInflateRatio = 1032;

// State shared with the libpng callbacks; trivially destructible (see the file comment).
struct IoContext {
  const unsigned char* data = nullptr;  // reading: the whole file
  std::size_t size = 0;
  std::size_t offset = 0;
  std::string* out = nullptr;  // writing: where the bytes go
  char message[256] = {};
};

static_assert(std::is_trivially_destructible_v<IoContext>);

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* ctx = static_cast<IoContext*>(png_get_error_ptr(png));
  std::snprintf(ctx->message, sizeof ctx->message, "%s",
                message != nullptr ? message : "unknown error");
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {
  // Ancillary-chunk oddities (e.g. a questionable iCCP profile) do not change the pixels
  // we compare; stay silent rather than printing from inside a library.
}

void read_bytes(png_structp png, png_bytep out, std::size_t count) {
  auto* ctx = static_cast<IoContext*>(png_get_io_ptr(png));
  if (count > ctx->size - ctx->offset) png_error(png, "file is truncated");
  std::memcpy(out, ctx->data + ctx->offset, count);
  ctx->offset += count;
}

void write_bytes(png_structp png, png_bytep data, std::size_t count) {
  auto* ctx = static_cast<IoContext*>(png_get_io_ptr(png));
  bool failed = false;
  try {
    ctx->out->append(reinterpret_cast<const char*>(data), count);
  } catch (...) {
    failed = true;  // png_error must not be called from inside the handler
  }
  if (failed) png_error(png, "out of memory");
}

void flush_bytes(png_structp) {}

// libpng's read or write struct with its info struct, destroyed together.
template <bool kWrite>
struct PngHandles {
  png_structp png = nullptr;
  png_infop info = nullptr;
  PngHandles(const PngHandles&) = delete;
  PngHandles& operator=(const PngHandles&) = delete;
  explicit PngHandles(IoContext* ctx) {
    png = kWrite ? png_create_write_struct(PNG_LIBPNG_VER_STRING, ctx, on_error, on_warning)
                 : png_create_read_struct(PNG_LIBPNG_VER_STRING, ctx, on_error, on_warning);
    if (png != nullptr) info = png_create_info_struct(png);
  }
  ~PngHandles() {
    png_infopp i = info != nullptr ? &info : nullptr;
    if constexpr (kWrite) {
      png_destroy_write_struct(&png, i);
    } else {
      png_destroy_read_struct(&png, i, nullptr);
    }
  }
};
using ReadHandles = PngHandles<false>;
using WriteHandles = PngHandles<true>;

struct Header {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  std::size_t row_bytes = 0;
  int channels = 0;
  int bit_depth = 0;
  std::uint64_t stored_bytes = 0;  // the filtered image data before compression (no interlace)
};

// Reads the header and sets up the transforms that turn any PNG into RGBA8.
// Returns false (ctx->message set) on a libpng error.
bool read_header(png_structp png, png_infop info, Header* header) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  const int color_type = png_get_color_type(png, info);
  const int bit_depth = png_get_bit_depth(png, info);
  const std::uint64_t bits_per_row = std::uint64_t{png_get_image_width(png, info)} *
                                     png_get_channels(png, info) *
                                     static_cast<std::uint64_t>(bit_depth);
  header->stored_bytes =
      std::uint64_t{png_get_image_height(png, info)} * (1 + (bits_per_row + 7) / 8);
  png_set_expand(png);  // palette -> RGB, grey below 8 bits -> 8 bits, tRNS -> alpha
  if (bit_depth == 16) png_set_scale_16(png);  // round(v * 255 / 65535)
  if ((color_type & PNG_COLOR_MASK_COLOR) == 0) png_set_gray_to_rgb(png);
  if ((color_type & PNG_COLOR_MASK_ALPHA) == 0 && png_get_valid(png, info, PNG_INFO_tRNS) == 0) {
    png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  header->width = png_get_image_width(png, info);
  header->height = png_get_image_height(png, info);
  header->row_bytes = png_get_rowbytes(png, info);
  header->channels = png_get_channels(png, info);
  header->bit_depth = png_get_bit_depth(png, info);
  return true;
}

// Decodes every row, then reads to IEND so a file cut after its image data, or with a
// bad checksum anywhere, is refused too.
bool read_rows(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_benign_errors(png, 0);  // from here on, damaged image data is an error
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

bool write_rows(png_structp png, png_infop info, png_uint_32 width, png_uint_32 height,
                int zlib_level, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, zlib_level);
  // At the fast levels skip libpng's adaptive row filters: on rendered frames (flat
  // colours, few gradients) that halves encoding time and the file is no larger
  // (docs/benchmarks.md#figures-the-code-relies-on).
  if (zlib_level <= 3) png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

std::string read_png_bytes(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw MissingFile(file.string(), "cannot read PNG: file does not exist");
  if (std::filesystem::is_directory(file, ec))
    throw InputError(file.string(), "cannot read PNG: is a folder");
  // A FIFO or a device is refused, not waited on or read without end; the size is
  // bounded before anything is read.
  return read_whole_file(file, "PNG file");
}

Image decode_png(std::string_view bytes, const std::string& name) {
  constexpr std::size_t kSignatureBytes = 8;
  if (bytes.empty()) throw InputError(name, "not a PNG file: the file is empty");
  if (bytes.size() < kSignatureBytes ||
      png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, kSignatureBytes) != 0) {
    throw InputError(name, bytes.size() < kSignatureBytes
                               ? "not a PNG file: truncated before the end of the signature"
                               : "not a PNG file: bad signature");
  }
  IoContext ctx;
  ctx.data = reinterpret_cast<const unsigned char*>(bytes.data());
  ctx.size = bytes.size();
  ReadHandles handles(&ctx);
  if (handles.png == nullptr || handles.info == nullptr) throw std::bad_alloc();
  png_set_read_fn(handles.png, &ctx, read_bytes);

  const auto fail = [&](const char* stage) {
    const bool truncated = std::strcmp(ctx.message, "file is truncated") == 0;
    return InputError(
        name, truncated
                  ? fmt::format("truncated PNG file ({} bytes; ended while reading the {})",
                                bytes.size(), stage)
                  : fmt::format("corrupt PNG file: {} (while reading the {})", ctx.message, stage));
  };

  Header header;
  if (!read_header(handles.png, handles.info, &header)) throw fail("header");
  if (header.channels != 4 || header.bit_depth != 8) {
    throw InputError(name,
                     fmt::format("unsupported PNG layout ({} channels of {} bits after conversion)",
                                 header.channels, header.bit_depth));
  }
  const std::uint64_t pixels = std::uint64_t{header.width} * header.height;
  if (header.width == 0 || header.height == 0 || pixels > kMaxPixels ||
      header.width > static_cast<png_uint_32>(std::numeric_limits<int>::max()) ||
      header.height > static_cast<png_uint_32>(std::numeric_limits<int>::max())) {
    throw InputError(name,
                     fmt::format("PNG size {}x{} is out of range", header.width, header.height));
  }
  const std::uint64_t compressed_left = bytes.size() - ctx.offset;
  if (header.stored_bytes > compressed_left * kMaxInflateRatio + 1024) {
    throw InputError(
        name,
        fmt::format("truncated PNG file: its header says {}x{}, more than its {} bytes can hold",
                    header.width, header.height, bytes.size()));
  }
  if (header.row_bytes != std::size_t{header.width} * 4) {
    throw InputError(name, fmt::format("unexpected PNG row size {} for width {}", header.row_bytes,
                                       header.width));
  }

  Image image;
  image.width = static_cast<int>(header.width);
  image.height = static_cast<int>(header.height);
  // On huge pages (pixel_allocator.hpp): filling fresh memory costs more than inflating it.
  image.rgba.resize(std::size_t{header.height} * header.row_bytes);
  std::vector<png_bytep> rows(header.height);
  for (png_uint_32 y = 0; y < header.height; ++y)
    rows[y] = image.rgba.data() + std::size_t{y} * header.row_bytes;
  if (!read_rows(handles.png, rows.data())) throw fail("image data");
  return image;
}

Image read_png(const std::filesystem::path& file) {
  return decode_png(read_png_bytes(file), file.string());
}

std::string encode_png(const Image& image, int zlib_level) {
  if (image.width <= 0 || image.height <= 0) {
    throw std::invalid_argument(
        fmt::format("encode_png: image size {}x{} is empty", image.width, image.height));
  }
  const std::size_t row_bytes = static_cast<std::size_t>(image.width) * 4;
  if (image.rgba.size() != row_bytes * static_cast<std::size_t>(image.height)) {
    throw std::invalid_argument(
        fmt::format("encode_png: buffer holds {} bytes, {}x{} RGBA needs {}", image.rgba.size(),
                    image.width, image.height, row_bytes * static_cast<std::size_t>(image.height)));
  }
  if (zlib_level < 0 || zlib_level > 9) {
    throw std::invalid_argument(
        fmt::format("encode_png: zlib level {} is not in 0..9", zlib_level));
  }
  std::string out;
  out.reserve(image.rgba.size() / 4 + 1024);
  IoContext ctx;
  ctx.out = &out;
  WriteHandles handles(&ctx);
  if (handles.png == nullptr || handles.info == nullptr) throw std::bad_alloc();
  png_set_write_fn(handles.png, &ctx, write_bytes, flush_bytes);
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  // libpng's row type is non-const, but writing without transforms does not modify rows.
  auto* base = const_cast<png_bytep>(image.rgba.data());
  for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = base + y * row_bytes;
  if (!write_rows(handles.png, handles.info, static_cast<png_uint_32>(image.width),
                  static_cast<png_uint_32>(image.height), zlib_level, rows.data())) {
    throw std::runtime_error(fmt::format("encode_png: libpng failed: {}", ctx.message));
  }
  return out;
}

void write_png(const Image& image, const std::filesystem::path& file, int zlib_level) {
  write_file_atomically(file, encode_png(image, zlib_level));
}

}  // namespace dvp::image
