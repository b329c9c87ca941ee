// PNG I/O (image/src/png.cpp): every colour type and depth normalised to RGBA8, and
// damaged files refused with one error naming the file.
#include "dvp/image/png.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <cstdint>
#include <string_view>

#include "dvp/base/error.hpp"
#include "png_fixtures.hpp"

namespace dvp::image {
namespace {

using dvp::test::RawPng;
using dvp::test::TempDir;

Image gradient(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      auto* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7 + y);
      p[1] = static_cast<std::uint8_t>(y * 13);
      p[2] = static_cast<std::uint8_t>((x * y) & 0xff);
      p[3] = static_cast<std::uint8_t>(255 - x);
    }
  }
  return img;
}

std::string expect_input_error(const std::string& bytes, const std::string& name) {
  try {
    (void)decode_png(bytes, name);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << name;
  return {};
}

// 16-bit value v scaled to 8 bits with rounding, as png_set_scale_16 documents.
std::uint8_t scaled(unsigned v) { return static_cast<std::uint8_t>((v * 255 + 32767) / 65535); }

TEST(Png, RoundTripsRgba8) {
  const Image img = gradient(37, 11);
  for (int level : {0, 1, 9}) {
    const std::string bytes = encode_png(img, level);
    EXPECT_EQ(decode_png(bytes, "mem"), img) << "zlib level " << level;
  }
}

TEST(Png, EncodingIsDeterministic) {
  const Image img = gradient(64, 20);
  EXPECT_EQ(encode_png(img, 1), encode_png(img, 1));
}

TEST(Png, WritePngIsAtomicAndReadable) {
  TempDir dir;
  const Image img = gradient(16, 9);
  const auto file = dir.path() / "frame.png";
  write_png(img, file);
  EXPECT_EQ(read_png(file), img);
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1) << "a temporary file was left behind";
}

TEST(Png, WriteIntoMissingFolderIsInputError) {
  TempDir dir;
  EXPECT_THROW(write_png(gradient(2, 2), dir.path() / "nope" / "a.png"), InputError);
}

TEST(Png, EncodeRejectsInconsistentImage) {
  Image img(4, 4);
  img.rgba.resize(10);
  EXPECT_THROW((void)encode_png(img), std::invalid_argument);
  EXPECT_THROW((void)encode_png(Image{}), std::invalid_argument);
  EXPECT_THROW((void)encode_png(gradient(2, 2), 10), std::invalid_argument);
}

TEST(Png, Reads16BitRgbaWithRounding) {
  RawPng raw{3, 1, PNG_COLOR_TYPE_RGB_ALPHA, 16, false, {}, {}, {}, {}};
  const unsigned samples[] = {0,      65535,  0x1234, 0x8080, 0x7f7f, 0x00ff,
                              0xff00, 0x807f, 300,    65000,  128,    0xabcd};
  for (unsigned s : samples) {
    raw.rows.push_back(static_cast<std::uint8_t>(s >> 8));
    raw.rows.push_back(static_cast<std::uint8_t>(s & 0xff));
  }
  const Image img = decode_png(dvp::test::encode_raw_png(raw), "rgba16.png");
  ASSERT_EQ(img.width, 3);
  ASSERT_EQ(img.height, 1);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(img.rgba[i], scaled(samples[i])) << "sample " << i;
  EXPECT_EQ(img.rgba[0], 0);
  EXPECT_EQ(img.rgba[1], 255);
  EXPECT_EQ(img.rgba[2], 18);  // 0x1234 * 255 / 65535 = 18.14
}

TEST(Png, Reads16BitGreyAsOpaqueRgb) {
  RawPng raw{2, 1, PNG_COLOR_TYPE_GRAY, 16, false, {0x40, 0x00, 0xff, 0xff}, {}, {}, {}};
  const Image img = decode_png(dvp::test::encode_raw_png(raw), "grey16.png");
  const std::uint8_t expected[] = {
      scaled(0x4000), scaled(0x4000), scaled(0x4000), 255, 255, 255, 255, 255};
  ASSERT_EQ(img.rgba.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(img.rgba[i], expected[i]) << i;
}

TEST(Png, ReadsPaletteWithTransparency) {
  RawPng raw{4, 1, PNG_COLOR_TYPE_PALETTE, 8, false, {0, 1, 2, 1}, {}, {}, {}};
  raw.palette_rgb = {255, 0, 0, 0, 255, 0, 10, 20, 30};
  raw.trns_alpha = {0, 128};  // the third entry has no alpha: opaque
  const Image img = decode_png(dvp::test::encode_raw_png(raw), "pal.png");
  const std::uint8_t expected[] = {255, 0, 0, 0, 0, 255, 0, 128, 10, 20, 30, 255, 0, 255, 0, 128};
  ASSERT_EQ(img.rgba.size(), 16u);
  for (std::size_t i = 0; i < 16; ++i) EXPECT_EQ(img.rgba[i], expected[i]) << i;
}

TEST(Png, ReadsFourBitPaletteWithoutTransparency) {
  // 3 pixels at 4 bits: indices 1, 0, 2 -> bytes 0x10 0x20.
  RawPng raw{3, 1, PNG_COLOR_TYPE_PALETTE, 4, false, {0x10, 0x20}, {}, {}, {}};
  raw.palette_rgb = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  const Image img = decode_png(dvp::test::encode_raw_png(raw), "pal4.png");
  const std::uint8_t expected[] = {4, 5, 6, 255, 1, 2, 3, 255, 7, 8, 9, 255};
  ASSERT_EQ(img.rgba.size(), 12u);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(img.rgba[i], expected[i]) << i;
}

TEST(Png, ReadsGreyAlphaAndGreyTrnsAndOneBitGrey) {
  {
    RawPng raw{2, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 8, false, {100, 50, 200, 255}, {}, {}, {}};
    const Image img = decode_png(dvp::test::encode_raw_png(raw), "ga.png");
    const std::uint8_t expected[] = {100, 100, 100, 50, 200, 200, 200, 255};
    for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(img.rgba[i], expected[i]) << "grey+alpha " << i;
  }
  {
    RawPng raw{2, 1, PNG_COLOR_TYPE_GRAY, 8, false, {7, 9}, {}, {}, std::uint16_t{7}};
    const Image img = decode_png(dvp::test::encode_raw_png(raw), "gt.png");
    const std::uint8_t expected[] = {7, 7, 7, 0, 9, 9, 9, 255};
    for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(img.rgba[i], expected[i]) << "grey tRNS " << i;
  }
  {
    RawPng raw{3, 1, PNG_COLOR_TYPE_GRAY, 1, false, {0b10100000}, {}, {}, {}};
    const Image img = decode_png(dvp::test::encode_raw_png(raw), "g1.png");
    const std::uint8_t expected[] = {255, 255, 255, 255, 0, 0, 0, 255, 255, 255, 255, 255};
    for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(img.rgba[i], expected[i]) << "1-bit grey " << i;
  }
}

TEST(Png, ReadsInterlacedRgb) {
  const int w = 13, h = 9;
  RawPng raw{w, h, PNG_COLOR_TYPE_RGB, 8, true, {}, {}, {}, {}};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      raw.rows.push_back(static_cast<std::uint8_t>(x * 10));
      raw.rows.push_back(static_cast<std::uint8_t>(y * 20));
      raw.rows.push_back(static_cast<std::uint8_t>(x + y));
    }
  }
  const Image img = decode_png(dvp::test::encode_raw_png(raw), "adam7.png");
  ASSERT_EQ(img.width, w);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const auto* p = img.pixel(x, y);
      ASSERT_EQ(p[0], x * 10);
      ASSERT_EQ(p[1], y * 20);
      ASSERT_EQ(p[2], x + y);
      ASSERT_EQ(p[3], 255);
    }
  }
}

TEST(Png, MissingFileNamesTheFile) {
  TempDir dir;
  const auto file = dir.path() / "absent.png";
  try {
    (void)read_png(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
}

TEST(Png, EmptyAndNonPngFilesAreRefused) {
  EXPECT_NE(expect_input_error("", "empty.png").find("empty"), std::string::npos);
  EXPECT_NE(expect_input_error("GIF89a not a png at all", "x.gif").find("bad signature"),
            std::string::npos);
  EXPECT_NE(expect_input_error("\x89PNG", "short.png").find("not a PNG"), std::string::npos);
}

TEST(Png, TruncatedFilesAreRefusedAtEveryCut) {
  const std::string good = encode_png(gradient(40, 30), 6);
  ASSERT_NO_THROW((void)decode_png(good, "good.png"));
  // Every cut from just after the signature to just before the end (IEND is the last
  // 12 bytes, so the final cuts lose only the end chunk).
  int refused = 0;
  for (std::size_t cut = 8; cut < good.size();
       cut += (cut < 64 || cut + 64 > good.size()) ? 1 : 17) {
    const std::string message = expect_input_error(good.substr(0, cut), "cut.png");
    EXPECT_NE(message.find("cut.png"), std::string::npos) << message;
    EXPECT_NE(message.find("truncated"), std::string::npos) << "cut at " << cut << ": " << message;
    ++refused;
  }
  EXPECT_GT(refused, 100);
}

TEST(Png, TruncatedFileOnDiskNamesTheFile) {
  TempDir dir;
  const std::string good = encode_png(gradient(40, 30), 1);
  const auto file = dir.path() / "half.png";
  dvp::test::write_bytes(file, good.substr(0, good.size() / 2));
  try {
    (void)read_png(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

TEST(Png, CorruptImageDataIsRefused) {
  const std::string good = encode_png(gradient(40, 30), 6);
  const auto idat = good.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  std::string bad = good;
  bad[idat + 20] = static_cast<char>(bad[idat + 20] ^ 0x5a);  // inside the compressed data
  const std::string message = expect_input_error(bad, "bitflip.png");
  EXPECT_NE(message.find("corrupt"), std::string::npos) << message;
  EXPECT_NE(message.find("bitflip.png"), std::string::npos) << message;
}

TEST(Png, CorruptHeaderIsRefused) {
  std::string bad = encode_png(gradient(4, 4), 1);
  // IHDR data starts at byte 16: width 0 is invalid (and the CRC no longer matches).
  bad[16] = bad[17] = bad[18] = bad[19] = 0;
  const std::string message = expect_input_error(bad, "ihdr.png");
  EXPECT_NE(message.find("corrupt"), std::string::npos) << message;
}

// CRC-32 of PNG chunks (ISO 3309), bit by bit: enough for a test's one header.
std::uint32_t chunk_crc(std::string_view bytes) {
  std::uint32_t c = 0xffffffffu;
  for (const char ch : bytes) {
    c ^= static_cast<unsigned char>(ch);
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xedb88320u ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xffffffffu;
}

TEST(Png, HeaderClaimingMoreThanTheFileHoldsIsRefusedBeforeAllocating) {
  // A 1 kB file whose (valid, CRC-correct) header says 8192x8192 once allocated 256 MiB
  // (1.1 GB at 16384x16384) before failing.
  std::string bad = encode_png(gradient(40, 30), 6);
  for (const int at : {16, 20}) {  // IHDR width and height, big-endian
    bad[at] = 0;
    bad[at + 1] = 0;
    bad[at + 2] = 0x20;
    bad[at + 3] = 0;
  }
  const std::uint32_t crc =
      chunk_crc(std::string_view(bad).substr(12, 17));  // "IHDR" + 13 data bytes
  for (int k = 0; k < 4; ++k) bad[29 + k] = static_cast<char>(crc >> (24 - 8 * k));
  const std::string message = expect_input_error(bad, "huge.png");
  EXPECT_NE(message.find("huge.png: truncated PNG file: its header says 8192x8192"),
            std::string::npos)
      << message;
}

TEST(Png, GarbageAfterSignatureIsRefused) {
  std::string bad = "\x89PNG\r\n\x1a\n";
  for (int i = 0; i < 200; ++i) bad.push_back(static_cast<char>(i * 31 + 7));
  const std::string message = expect_input_error(bad, "noise.png");
  EXPECT_FALSE(message.empty());
}

}  // namespace
}  // namespace dvp::image
