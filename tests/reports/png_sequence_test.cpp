// PNG sequences: names, fast level, round trip.
#include "dvp/reports/png_sequence.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <iterator>

#include "dvp/base/error.hpp"
#include "dvp/image/png.hpp"

namespace fs = std::filesystem;

TEST(PngSequence, WritesNumberedFramesThatReadBack) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("dvp-png-seq-{}", ::getpid());
  fs::remove_all(dir);
  dvp::reports::PngSequenceWriter writer(dir / "frames");
  std::vector<dvp::image::Image> frames;
  for (int k = 0; k < 3; ++k) {
    dvp::image::Image img(17, 9);
    for (std::size_t i = 0; i < img.rgba.size(); ++i)
      img.rgba[i] = static_cast<std::uint8_t>((i * 7 + k * 31) % 256);
    frames.push_back(img);
    EXPECT_EQ(writer.push(img), dir / "frames" / dvp::reports::sequence_file_name(k));
  }
  EXPECT_EQ(writer.frames_written(), 3);
  // Staged until finish(): no folder before.
  EXPECT_FALSE(fs::exists(dir / "frames"));
  EXPECT_EQ(writer.finish(), 0);
  EXPECT_EQ(dvp::reports::sequence_file_name(42), "frame-00042.png");
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(dvp::image::read_png(dir / "frames" / fmt::format("frame-{:05d}.png", k)), frames[k]);
  }
  // The fast level is what is written: same bytes as encode_png at level 1.
  std::ifstream in(dir / "frames" / "frame-00000.png", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(bytes, dvp::image::encode_png(frames[0], dvp::reports::kFastPngLevel));
  // A sequence that stops part-way (an error, a full disk) leaves the folder as it was,
  // nothing of its own, and no staging folder.
  {
    dvp::reports::PngSequenceWriter failed(dir / "frames");
    failed.push(frames[2]);
    failed.push(frames[1]);
  }
  EXPECT_EQ(dvp::image::read_png(dir / "frames" / "frame-00000.png"), frames[0]);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "frames"), fs::directory_iterator()), 3);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  // A shorter one replaces the frames it has and removes the rest.
  dvp::reports::PngSequenceWriter shorter(dir / "frames");
  shorter.push(frames[2]);
  EXPECT_EQ(shorter.finish(), 2);
  EXPECT_EQ(dvp::image::read_png(dir / "frames" / "frame-00000.png"), frames[2]);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "frames"), fs::directory_iterator()), 1);
  std::ofstream(dir / "file") << "x";
  EXPECT_THROW(dvp::reports::PngSequenceWriter(dir / "file"), dvp::InputError);
  EXPECT_THROW(dvp::reports::PngSequenceWriter(dir / "frames", 10), dvp::InputError);
  fs::remove_all(dir);
}
