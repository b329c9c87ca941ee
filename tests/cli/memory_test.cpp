// The memory bounds of docs/scenarios.md#memory, each on the densest input of its kind,
// under an address-space limit (RLIMIT_AS, as `ulimit -v`) at the bound plus an
// allowance: address space is larger than resident memory by each thread's stack and
// malloc arena and the libraries (about 10 MB for one thread, 460 MB for x264's encoder
// threads). A command that outgrows its bound fails with bad_alloc (exit 1) here.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <utility>

#include "dvp/image/image.hpp"
#include "dvp/image/png.hpp"
#include "dvp_process.hpp"

namespace {

using dvp_test::run_dvp;
namespace fs = std::filesystem;

constexpr double kMB = 1e6;
constexpr double kBaseBytes = 16 * kMB;       // the bounds' constant
constexpr double kOneThreadBytes = 32 * kMB;  // allowance for one thread
constexpr double kEncoderBytes = 512 * kMB;   // allowance for x264's threads
// Allowance for a pool of one worker per core: a stack and a malloc arena each.
const double kPoolBytes = kOneThreadBytes + 80 * kMB * std::thread::hardware_concurrency();
constexpr double kEncoderBytesPerPixel = 210.0;  // preset medium's look-ahead frames

rlim_t limit(double bytes) { return static_cast<rlim_t>(bytes); }

double size_of(const fs::path& file) { return static_cast<double>(fs::file_size(file)); }

// One MEV standing still for 10 s at dt 1 ms: its numbers are short ("0.0"), so it holds
// the most values per byte of any record the simulator writes (about 24 MB).
fs::path still_scenario(const fs::path& d) {
  const fs::path file = d / "still.toml";
  std::ofstream(file) << "name = \"still\"\nduration_s = 10.0\ndt_s = 0.001\nseed = 1\n"
                         "[road]\nlanes = 1\nlane_width_m = 4.0\n"
                         "[[vehicles]]\nid = \"M1\"\nkind = \"mev\"\nlane = 0\nx = 0.0\n"
                         "speed = 0.0\n";
  return file;
}

#if defined(__SANITIZE_ADDRESS__)
#define SKIP_UNDER_ASAN() \
  GTEST_SKIP() << "AddressSanitizer reserves far more address space than these limits"
#else
#define SKIP_UNDER_ASAN() (void)0
#endif

// run: 16 MB + R / 2 (the record is written a step at a time); export and render: 16 MB +
// 2.5 R (a step at a time, plus the record read).
TEST(CliMemory, ARecordIsWrittenAndReadWithinItsBound) {
  SKIP_UNDER_ASAN();
  const fs::path d = dvp_test::scratch_folder("memory-record");
  const fs::path record = d / "run.json";
  // Its own size bounds the run: measured first without a limit.
  ASSERT_EQ(
      run_dvp({"run", still_scenario(d).string(), "--threads", "1", "-o", record.string()}).code,
      0);
  const double r = size_of(record);
  ASSERT_GT(r, 20 * kMB);
  fs::remove(record);
  const auto written =
      run_dvp({"run", still_scenario(d).string(), "--threads", "1", "-o", record.string()},
              limit(kBaseBytes + r / 2 + kOneThreadBytes));
  EXPECT_EQ(written.code, 0) << written.err;
  EXPECT_EQ(size_of(record), r);
  const auto exported = run_dvp({"export", record.string(), "-o", (d / "s.csv").string()},
                                limit(kBaseBytes + 2.5 * r + kOneThreadBytes));
  EXPECT_EQ(exported.code, 0) << exported.err;
  const auto rendered =
      run_dvp({"render", record.string(), "--step", "5000", "-o", (d / "a.png").string()},
              limit(kBaseBytes + 2.5 * r + 8.0 * 1280 * 480 + kOneThreadBytes));
  EXPECT_EQ(rendered.code, 0) << rendered.err;
  // Below its bound, the command stops with one line that says so and where the bounds
  // are, not an internal error.
  const auto starved = run_dvp({"export", record.string(), "-o", (d / "t.csv").string()}, limit(r));
  EXPECT_EQ(starved.code, 1) << starved.err;
  EXPECT_EQ(starved.err,
            "dvp: out of memory: the limits and what each command holds within them are in "
            "docs/scenarios.md#memory\n");
  EXPECT_FALSE(fs::exists(d / "t.csv"));
  fs::remove_all(d);
}

// video: the reader's bound plus 210 bytes per pixel at preset medium, on 51 frames of
// 4096x2048 (x264 holds up to its look-ahead's frames).
TEST(CliMemory, AVideoOfLargeFramesStaysWithinItsBound) {
  SKIP_UNDER_ASAN();
  const fs::path d = dvp_test::scratch_folder("memory-video");
  const fs::path record = d / "run.json";
  ASSERT_EQ(run_dvp({"run", DVP_SOURCE_DIR "/scenarios/fig1_two_mevs.toml", "--set", "duration_s=2",
                     "-o", record.string()})
                .code,
            0);
  const double pixels = 4096.0 * 2048.0;
  const auto r = run_dvp(
      {"video", record.string(), "--camera", "fit", "--size", "4096x2048", "--threads", "1", "-o",
       (d / "v.mp4").string()},
      limit(kBaseBytes + 2.5 * size_of(record) + kEncoderBytesPerPixel * pixels + kEncoderBytes));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_GT(fs::file_size(d / "v.mp4"), 0u);
  fs::remove_all(d);
}

// A TOML input at its 16 MiB limit parses in 40 bytes per byte, then is refused in one
// line: an array of zeros under a key no scenario has.
TEST(CliMemory, ATomlFileAtItsLimitIsRefusedWithinItsBound) {
  SKIP_UNDER_ASAN();
  const fs::path d = dvp_test::scratch_folder("memory-toml");
  const fs::path file = d / "big.toml";
  {
    std::ofstream out(file, std::ios::binary);
    out << "name = \"big\"\njunk = [";
    const std::string zeros = [] {
      std::string z;
      for (int i = 0; i < 4096; ++i) z += "0,";
      return z;
    }();
    while (out.tellp() < (16 << 20) - static_cast<std::streamoff>(zeros.size()) - 8) out << zeros;
    out << "0]\n";
  }
  const double t = size_of(file);
  ASSERT_LE(t, 16 << 20);
  const auto r = run_dvp({"run", file.string(), "-o", (d / "run.json").string()},
                         limit(kBaseBytes + 40 * t + kOneThreadBytes));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(dvp_test::count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("junk"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "run.json"));
  fs::remove_all(d);
}

// sweep.json beside a sweep, of empty objects (the most values per byte JSON has): the
// values are counted before the tree is built (at most 2^22, about 100 bytes each in the
// tree), so both the file at its 64 MiB limit and one just under the values' bound are
// refused in one line on --resume, within 16 MB + 2 S + 100 B x 2^22.
TEST(CliMemory, ASweepManifestOfManyValuesIsRefusedWithinItsBound) {
  SKIP_UNDER_ASAN();
  const fs::path d = dvp_test::scratch_folder("memory-sweep");
  const fs::path spec = d / "spec.toml";
  std::ofstream(spec) << "name = \"one\"\nscenarios = [\"" DVP_SOURCE_DIR
                         "/scenarios/fig1_two_mevs.toml\"]\n[variants.dvp]\nprofile = \"paper\"\n";
  const fs::path out = d / "out";
  ASSERT_EQ(
      run_dvp({"sweep", spec.string(), "-o", out.string(), "--worst", "0", "--jobs", "1"}).code, 0);
  for (const std::size_t objects : {std::size_t{(64 << 20) / 3 - 1}, std::size_t{(1 << 22) - 1}}) {
    {
      std::ofstream manifest(out / "sweep.json", std::ios::binary | std::ios::trunc);
      manifest << "[";
      for (std::size_t i = 1; i < objects; ++i) manifest << "{},";
      manifest << "{}]";
    }
    const double s = size_of(out / "sweep.json");
    const auto r = run_dvp(
        {"sweep", spec.string(), "-o", out.string(), "--resume", "--worst", "0", "--jobs", "1"},
        limit(kBaseBytes + 2 * s + 100.0 * (1 << 22) + kOneThreadBytes));
    EXPECT_EQ(r.code, 2) << objects << ": " << r.err;
    EXPECT_EQ(dvp_test::count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("sweep.json: "), std::string::npos) << r.err;
  }
  fs::remove_all(d);
}

// golden diff: the two images and the diff, each at the PNG limit of 2^26 pixels, compared
// by a worker per core.
TEST(CliMemory, AGoldenDiffOfTheLargestImagesStaysWithinItsBound) {
  SKIP_UNDER_ASAN();
  const fs::path d = dvp_test::scratch_folder("memory-golden");
  constexpr int kSide = 8192;  // 2^26 pixels
  for (const auto& [name, grey] : {std::pair{"a.png", 10}, std::pair{"b.png", 200}}) {
    dvp::image::Image image(kSide, kSide);
    for (std::size_t i = 0; i < image.rgba.size(); ++i)
      image.rgba[i] = i % 4 == 3 ? 255 : static_cast<std::uint8_t>(grey);
    dvp::image::write_png(image, d / name);
  }
  const auto r = run_dvp({"golden", "diff", (d / "a.png").string(), (d / "b.png").string(), "-o",
                          (d / "diff.png").string()},
                         limit(kBaseBytes + 3 * 4.0 * kSide * kSide + kPoolBytes));
  EXPECT_EQ(r.code, 1) << r.err;  // every pixel differs
  EXPECT_NE(r.err.find("mismatched pixels exceed"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(d / "diff.png"));
  fs::remove_all(d);
}

}  // namespace
