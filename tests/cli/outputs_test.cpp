// Outputs through the real `dvp` binary: nothing half-written, nothing replaced that is
// not a regular file, nothing left behind by a signal, no stale frames, no file under a
// name that lies about its format, no folder created for work that was refused.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/staged_folder.hpp"
#include "dvp_process.hpp"

namespace {

namespace fs = std::filesystem;
using dvp_test::count_lines;
using dvp_test::DvpResult;
using dvp_test::run_dvp;

const std::string kScenario = DVP_SOURCE_DIR "/scenarios/fig1_two_mevs.toml";
const std::string kShortScenario = DVP_SOURCE_DIR "/tests/reports/data/browser_xss.toml";

inline bool is_char_device(const fs::path& p) {
  return fs::is_character_file(fs::symlink_status(p));
}

// Names of temporary files ("*.tmp-*") anywhere under `dir`.
inline std::vector<std::string> temporaries_under(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.find(".tmp-") != std::string::npos) out.push_back(it->path().string());
  }
  return out;
}

// Starts dvp with `args`, waits until a temporary file exists under `watch`, sends
// `signal_number` and expects dvp to die of it leaving no temporary file.
inline void expect_signal_leaves_nothing(const std::vector<std::string>& args,
                                         const fs::path& watch, int signal_number) {
  const fs::path out = watch.string() + ".stdout", err = watch.string() + ".stderr";
  const pid_t pid = dvp_test::spawn_dvp(args, out, err);
  // Wait until a temporary file exists, then interrupt.
  bool seen = false;
  for (int i = 0; i < 3000 && !seen; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    seen = !temporaries_under(watch).empty();
  }
  ASSERT_TRUE(seen) << "no temporary file appeared under " << watch;
  ::kill(pid, signal_number);
  const DvpResult r = dvp_test::wait_dvp(pid, out, err);
  EXPECT_EQ(r.signal, signal_number) << "exit " << r.code << ": " << r.err;
  EXPECT_TRUE(temporaries_under(watch).empty()) << temporaries_under(watch).front();
}

class CliOutputs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = dvp_test::scratch_folder("outputs");
    for (const auto& [scenario, name] :
         {std::pair{kScenario, "long.json"}, std::pair{kShortScenario, "short.json"}}) {
      const DvpResult r = run_dvp({"run", scenario, "-o", (dir_ / name).string()});
      ASSERT_EQ(r.code, 0) << r.err;
    }
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string path(const std::string& name) { return (dir_ / name).string(); }
  static fs::path dir_;
};
fs::path CliOutputs::dir_;

// Class C.1: what the target already is decides how it is written.
TEST_F(CliOutputs, DevicesAreWrittenThroughNeverReplaced) {
  const DvpResult null = run_dvp({"run", kShortScenario, "-o", "/dev/null"});
  EXPECT_EQ(null.code, 0) << null.err;
  EXPECT_TRUE(is_char_device("/dev/null"));
  const DvpResult full = run_dvp({"run", kShortScenario, "-o", "/dev/full"});
  EXPECT_EQ(full.code, 2);
  EXPECT_EQ(full.err, "dvp: /dev/full: cannot write: write failed (disk full?)\n");
  EXPECT_TRUE(is_char_device("/dev/full"));

  // A device node of our own (as root), written to under its own folder.
  const fs::path node = dir_ / "full-node";
  if (::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0) GTEST_SKIP() << "mknod needs root";
  const DvpResult r = run_dvp({"run", kShortScenario, "-o", node.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "dvp: " + node.string() + ": cannot write: write failed (disk full?)\n");
  EXPECT_TRUE(is_char_device(node));
  EXPECT_TRUE(temporaries_under(dir_).empty());
  fs::remove(node);
}

TEST_F(CliOutputs, SymlinksAreFollowedAndStayLinks) {
  fs::create_directories(dir_ / "dest");
  fs::create_symlink("dest/real.json", dir_ / "link.json");
  fs::create_symlink("link.json", dir_ / "link2.json");         // a chain
  fs::create_symlink("dest/new.json", dir_ / "dangling.json");  // to a file not yet there
  for (const char* name : {"link2.json", "dangling.json"}) {
    const DvpResult r = run_dvp({"run", kShortScenario, "-o", path(name)});
    EXPECT_EQ(r.code, 0) << r.err;
  }
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.json"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "link2.json"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "dangling.json"));
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir_ / "dest" / "real.json")));
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir_ / "dest" / "new.json")));
  EXPECT_EQ(dvp_test::read_text(dir_ / "dest" / "real.json"),
            dvp_test::read_text(dir_ / "short.json"));
  // A video through a link to /dev/null: made, copied into the device, link untouched.
  fs::create_symlink("/dev/null", dir_ / "null.mp4");
  const DvpResult v =
      run_dvp({"video", path("short.json"), "-o", path("null.mp4"), "--size", "64x32"});
  EXPECT_EQ(v.code, 0) << v.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "null.mp4"));
  EXPECT_TRUE(is_char_device("/dev/null"));
  EXPECT_TRUE(temporaries_under(dir_).empty());
  // /dev/null itself has no extension: a device gets the MP4; a plain file still needs one.
  const DvpResult null =
      run_dvp({"video", path("short.json"), "-o", "/dev/null", "--size", "64x32"});
  EXPECT_EQ(null.code, 0) << null.err;
  EXPECT_TRUE(is_char_device("/dev/null"));
  const DvpResult plain =
      run_dvp({"video", path("short.json"), "-o", path("clip.avi"), "--size", "64x32"});
  EXPECT_EQ(plain.code, 2);
  EXPECT_NE(plain.err.find("unknown video format"), std::string::npos) << plain.err;
}

// A tall road under the follow camera (16 lanes of 10 m, a 0.5 m MEV) would need a frame
// of 1280 x ~20700 pixels: refused before anything is drawn or written, for every command.
TEST_F(CliOutputs, AFrameTooTallForTheLimitIsRefusedBeforeAnythingIsWritten) {
  fs::create_directories(dir_ / "tall");
  std::ofstream(dir_ / "tall" / "tall.toml")
      << "name = \"tall\"\nduration_s = 0.2\n[road]\nlanes = 16\n"
         "lane_width_m = 10.0\n[[vehicles]]\nid = \"M1\"\nkind = \"mev\"\n"
         "lane = 0\nx = 0.0\nspeed = 5.0\nlength_m = 0.5\nwidth_m = 0.5\n";
  ASSERT_EQ(run_dvp({"run", path("tall/tall.toml"), "-o", path("tall.json")}).code, 0);
  const std::vector<std::vector<std::string>> commands = {
      {"video", path("tall.json"), "-o", path("tall.mp4")},
      {"frames", path("tall.json"), "-o", path("frames")},
      {"report", path("tall/tall.toml"), "-o", path("report")}};
  for (const auto& c : commands) {
    const DvpResult r = run_dvp(c);
    EXPECT_EQ(r.code, 2) << c[0] << ": " << r.err;
    // One error line (the report's progress lines come before it).
    EXPECT_EQ(r.err.find("dvp: "), r.err.rfind("dvp: ")) << r.err;
    EXPECT_NE(r.err.find("dvp: tall: the follow camera's frame for this road would be 1280x"),
              std::string::npos)
        << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "tall.mp4"));
  EXPECT_FALSE(fs::exists(dir_ / "frames"));
  EXPECT_FALSE(fs::exists(dir_ / "report" / "tall"));
}

TEST_F(CliOutputs, FolderAsTargetIsOneLine) {
  fs::create_directories(dir_ / "a-folder");
  fs::create_directories(dir_ / "clip.mp4");
  const DvpResult run = run_dvp({"run", kShortScenario, "-o", path("a-folder")});
  EXPECT_EQ(run.code, 2);
  EXPECT_EQ(run.err, "dvp: " + path("a-folder") + ": cannot write: is a folder\n");
  const DvpResult video =
      run_dvp({"video", path("short.json"), "-o", path("clip.mp4"), "--size", "64x32"});
  EXPECT_EQ(video.code, 2);
  EXPECT_EQ(video.err, "dvp: " + path("clip.mp4") + ": cannot write: is a folder\n");
  const DvpResult render =
      run_dvp({"render", path("short.json"), "--step", "0", "-o", path("a-folder")});
  EXPECT_EQ(render.code, 2);
  EXPECT_EQ(count_lines(render.err), 1) << render.err;
  EXPECT_TRUE(fs::is_directory(dir_ / "a-folder"));
  EXPECT_TRUE(fs::is_empty(dir_ / "a-folder"));
}

// Class C.2: a signal during a long write leaves no temporary file.
TEST_F(CliOutputs, SigtermDuringVideoLeavesNoTemporaryFile) {
  const fs::path folder = dir_ / "sigterm";
  fs::create_directories(folder);
  expect_signal_leaves_nothing({"video", path("long.json"), "-o", (folder / "v.mp4").string(),
                                "--size", "1920x720", "--preset", "slow"},
                               folder, SIGTERM);
  EXPECT_FALSE(fs::exists(folder / "v.mp4"));
}

TEST_F(CliOutputs, SigintDuringReportLeavesNoTemporaryFile) {
  const fs::path folder = dir_ / "sigint";
  expect_signal_leaves_nothing({"report", kScenario, "-o", folder.string(), "--size", "1920x720",
                                "--preset", "slow", "--no-golden", "--jobs", "1"},
                               folder, SIGINT);
  EXPECT_FALSE(fs::exists(folder / "index.html"));
}

TEST(TemporaryFiles, TheSignalHandlerRemovesLiveOnes) {
  const fs::path dir = dvp_test::scratch_folder("registry");
  const fs::path target = dir / "out.bin";
  const pid_t pid = ::fork();
  if (pid == 0) {
    dvp::install_temporary_file_cleanup();
    dvp::TemporaryFile tmp(dvp::temporary_name_for(target));
    std::ofstream(tmp.path()) << "half";
    ::raise(SIGTERM);
    ::_exit(0);  // not reached
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

// A staging folder (staged_folder.hpp) goes on a signal with everything in it, and the
// folder it was for stays as it was.
TEST(TemporaryFiles, TheSignalHandlerRemovesAStagingFolder) {
  const fs::path dir = dvp_test::scratch_folder("staging");
  fs::create_directories(dir / "old");
  std::ofstream(dir / "old" / "note.txt") << "kept";
  const pid_t pid = ::fork();
  if (pid == 0) {
    dvp::install_temporary_file_cleanup();
    dvp::StagedFolder fresh(dir / "new", dvp::StagedFolder::Mode::kMerge);
    dvp::StagedFolder merged(dir / "old", dvp::StagedFolder::Mode::kMerge);
    for (const auto* staged : {&fresh, &merged}) {
      fs::create_directories(staged->path() / "sub");
      std::ofstream(staged->path() / "a.png") << "half";
      std::ofstream(staged->path() / "sub" / "b.png") << "half";
    }
    ::raise(SIGTERM);
    ::_exit(0);  // not reached
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
  std::vector<std::string> left;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    left.push_back(e.path().lexically_relative(dir).string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"old", "old/note.txt"}));
  fs::remove_all(dir);
}

// Class C.3: a shorter run into the folder of a longer one.
TEST_F(CliOutputs, FramesRemovesStaleFramesOfALongerRun) {
  const fs::path folder = dir_ / "frames";
  // --camera fit: the size asked for (follow would choose the height).
  ASSERT_EQ(run_dvp({"frames", path("long.json"), "-o", folder.string(), "--size", "40x16",
                     "--camera", "fit"})
                .code,
            0);
  std::ofstream(folder / "notes.txt") << "keep";
  std::ofstream(folder / "frame-1.png") << "not ours";
  const DvpResult r = run_dvp(
      {"frames", path("short.json"), "-o", folder.string(), "--size", "40x16", "--camera", "fit"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out,
            folder.string() + ": 26 frames (40x16), removed 75 stale frames of a longer run\n");
  int frames = 0, others = 0;
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    (name.size() == 15 && name.rfind("frame-", 0) == 0 ? frames : others) += 1;
  }
  EXPECT_EQ(frames, 26);
  EXPECT_EQ(others, 2);  // notes.txt and frame-1.png are not frames of a sequence
  EXPECT_TRUE(fs::exists(folder / "frame-00025.png"));
  EXPECT_FALSE(fs::exists(folder / "frame-00026.png"));
}

// Class C.4-C.6: outputs whose name or folder is wrong are refused before any work.
TEST_F(CliOutputs, GoldenDiffWritesOnlyPngNames) {
  const std::string png = DVP_SOURCE_DIR "/golden/baselines/cairo/fig1_two_mevs/step-0000.png";
  const DvpResult r = run_dvp({"golden", "diff", png, png, "-o", path("diff.jpg")});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "dvp: " + path("diff.jpg") + ": -o must name a .png file (the diff image is a PNG)\n");
  EXPECT_FALSE(fs::exists(dir_ / "diff.jpg"));
  EXPECT_EQ(run_dvp({"golden", "diff", png, png, "-o", path("diff.png")}).code, 0);
  EXPECT_TRUE(fs::is_regular_file(dir_ / "diff.png"));
}

// Byte-identical files are decoded once (cli/golden.cpp): still checked, still compared.
TEST_F(CliOutputs, GoldenDiffOfIdenticalFilesStillChecksThem) {
  const std::string png = DVP_SOURCE_DIR "/golden/baselines/cairo/fig1_two_mevs/step-0000.png";
  const DvpResult same = run_dvp({"golden", "diff", png, png});
  EXPECT_EQ(same.code, 0) << same.err;
  EXPECT_NE(same.out.find("0 mismatched pixels"), std::string::npos) << same.out;
  EXPECT_NE(same.out.find(", identical"), std::string::npos) << same.out;
  std::ifstream in(png, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes[bytes.size() / 2] =
      static_cast<char>(bytes[bytes.size() / 2] ^ 0x55);  // inside IDAT: bad CRC
  std::ofstream(dir_ / "bad.png", std::ios::binary) << bytes;
  const DvpResult bad = run_dvp({"golden", "diff", path("bad.png"), path("bad.png")});
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err.rfind("dvp: " + path("bad.png") + ": corrupt PNG file", 0), 0u) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1);
}

// Different files are decoded at the same time (cli/golden.cpp): a bad one is still one
// line naming it, whichever side it is on, and when both are bad the first is named.
TEST_F(CliOutputs, GoldenDiffOfDifferentFilesNamesTheBadOne) {
  const std::string png = DVP_SOURCE_DIR "/golden/baselines/cairo/fig1_two_mevs/step-0000.png";
  const std::string other = DVP_SOURCE_DIR "/golden/baselines/cairo/fig1_two_mevs/step-0040.png";
  const DvpResult good = run_dvp({"golden", "diff", png, other});
  EXPECT_EQ(good.code, 1) << good.err;
  EXPECT_NE(good.out.find("mismatched pixels of"), std::string::npos) << good.out;
  std::ifstream in(png, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes[bytes.size() / 2] =
      static_cast<char>(bytes[bytes.size() / 2] ^ 0x55);  // inside IDAT: bad CRC
  std::ofstream(dir_ / "corrupt.png", std::ios::binary) << bytes;
  std::ofstream(dir_ / "cut.png", std::ios::binary) << bytes.substr(0, bytes.size() / 3);
  const auto expect_refused = [&](const std::vector<std::string>& args, const std::string& start) {
    const DvpResult r = run_dvp(args);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.err.rfind(start, 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.out, "");
  };
  expect_refused({"golden", "diff", png, path("corrupt.png")},
                 "dvp: " + path("corrupt.png") + ": corrupt PNG file");
  expect_refused({"golden", "diff", path("corrupt.png"), png},
                 "dvp: " + path("corrupt.png") + ": corrupt PNG file");
  expect_refused({"golden", "diff", other, path("cut.png")},
                 "dvp: " + path("cut.png") + ": truncated PNG file");
  expect_refused({"golden", "diff", path("cut.png"), path("corrupt.png")},
                 "dvp: " + path("cut.png") + ": truncated PNG file");
  expect_refused({"golden", "diff", path("corrupt.png"), path("cut.png")},
                 "dvp: " + path("corrupt.png") + ": corrupt PNG file");
}

TEST_F(CliOutputs, GoldenCheckIntoAFileIsOneLine) {
  std::ofstream(dir_ / "a-file") << "x";
  const DvpResult r =
      run_dvp({"golden", "check", "-o", path("a-file"), "cairo/fig1_two_mevs/step-0000"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "dvp: " + path("a-file") + ": cannot write: exists and is not a folder\n");
  const DvpResult below =
      run_dvp({"golden", "check", "-o", path("a-file/sub"), "cairo/fig1_two_mevs/step-0000"});
  EXPECT_EQ(below.code, 2);
  EXPECT_EQ(below.err,
            "dvp: " + path("a-file/sub") + ": cannot create the folder: Not a directory\n");
}

TEST_F(CliOutputs, FiguresRefusedBeforeTheFolderIsCreated) {
  const DvpResult r =
      run_dvp({"figures", "-o", path("figs"), "--scenarios", path("no-such-folder")});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("no-such-folder"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "figs"));
}

}  // namespace
