// The reports subcommands through the real `dvp` binary: exit codes, one-line errors,
// nothing half-written, and what they print.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "dvp_run.hpp"

namespace fs = std::filesystem;

namespace {

using Result = dvp::test::DvpRun;
Result run(const std::string& args) { return dvp::test::run_dvp(args); }

class CliReports : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / fmt::format("dvp-cli-reports-{}", ::getpid());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const Result r = run(fmt::format("run '{}/tests/reports/data/browser_xss.toml' -o '{}'",
                                     DVP_SOURCE_DIR, (dir_ / "run.json").string()));
    ASSERT_EQ(r.code, 0) << r.err;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
};
fs::path CliReports::dir_;

}  // namespace

TEST_F(CliReports, VideoWritesAnMp4AndSaysWhat) {
  const fs::path out = dir_ / "v.mp4";
  const Result r =
      run(fmt::format("video '{}' -o '{}' --size 320x120 --fps 10 --preset veryfast --camera fit",
                      (dir_ / "run.json").string(), out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(out));
  // 1 s at 40 ms: 26 steps -> 26 frames, 2.6 s at 10 fps.
  EXPECT_NE(r.out.find("26 frames, 320x120, 2.60 s at 10 fps (libx264)"), std::string::npos)
      << r.out;
  // The default camera (follow) keeps the width and fits the height to the road.
  const Result f = run(fmt::format("video '{}' -o '{}' --size 320x120 --fps 10 --preset veryfast",
                                   (dir_ / "run.json").string(), (dir_ / "f.mp4").string()));
  ASSERT_EQ(f.code, 0) << f.err;
  EXPECT_NE(f.out.find("26 frames, 320x"), std::string::npos) << f.out;
  EXPECT_EQ(f.out.find("320x120"), std::string::npos) << f.out;
}

TEST_F(CliReports, VideoErrorsAreOneLineExit2AndLeaveNothing) {
  const std::string run_json = (dir_ / "run.json").string();
  for (const std::string& args :
       {fmt::format("video '{}' -o '{}/missing/v.mp4'", run_json, dir_.string()),
        fmt::format("video '{}' -o '{}/v.avi'", run_json, dir_.string()),
        fmt::format("video '{}' -o '{}/v2.mp4' --crf 99", run_json, dir_.string()),
        fmt::format("video '{}' -o '{}/v3.mp4' --size 0x10", run_json, dir_.string()),
        fmt::format("video '{}/nope.json' -o '{}/v4.mp4'", dir_.string(), dir_.string())}) {
    const Result r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("dvp: ", 0), 0u) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
  for (const auto& e : fs::directory_iterator(dir_)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
    EXPECT_NE(name, "v.avi");
    EXPECT_NE(name, "v2.mp4");
    EXPECT_NE(name, "v3.mp4");
    EXPECT_NE(name, "v4.mp4");
  }
}

TEST_F(CliReports, FramesWritesOnePngPerStep) {
  const fs::path out = dir_ / "frames";
  const Result r = run(
      fmt::format("frames '{}' -o '{}' --size 160x60", (dir_ / "run.json").string(), out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  int n = 0;
  for (const auto& e : fs::directory_iterator(out)) n += e.path().extension() == ".png" ? 1 : 0;
  EXPECT_EQ(n, 26);
  EXPECT_TRUE(fs::is_regular_file(out / "frame-00000.png"));
  EXPECT_TRUE(fs::is_regular_file(out / "frame-00025.png"));
  EXPECT_FALSE(fs::exists(out / "frame-00026.png"));
}

TEST_F(CliReports, ReportPrintsOutcomeLinesAndThePathOfIndex) {
  const fs::path out = dir_ / "report";
  const Result r = run(fmt::format(
      "report '{}/tests/reports/data/browser_xss.toml' -o '{}' --size 320x120 --preset veryfast",
      DVP_SOURCE_DIR, out.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("browser_xss: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("speed kept M1 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("report: 1 use-cases, "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find((out / "index.html").string()), std::string::npos) << r.out;
  // Not a terminal: plain progress lines, no carriage returns.
  EXPECT_NE(r.err.find("report: [1/1] browser_xss: simulate"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(out / "index.html"));
  const Result bad =
      run(fmt::format("report '{}/nope.toml' -o '{}'", dir_.string(), (dir_ / "r2").string()));
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "r2"));
}

// `dvp frames`, `dvp generate` and a use-case of `dvp report` that fill the disk part-way
// (a 40 KiB tmpfs, mounted in a user and mount namespace of their own) stop with one line
// naming the file they could not write, exit 2, and leave no partial set: a new folder
// is not there, an old one holds what it held.
TEST_F(CliReports, AFullDiskPartWayLeavesNoPartialSet) {
  if (dvp::test::run_command("unshare -rm true").code != 0)
    GTEST_SKIP() << "no user namespaces here";
  const fs::path mnt = dir_ / "small";
  fs::create_directories(mnt);
  const std::string dvp = DVP_BINARY, m = mnt.string();
  const std::string script = fmt::format(
      "mount -t tmpfs -o size=40k tmpfs '{m}' || exit 99; mkdir '{m}/old'; echo kept > "
      "'{m}/old/note.txt';"
      "'{dvp}' frames '{run}' -o '{m}/f' --size 160x60 >/dev/null 2>>'{m}/../err'; echo "
      "frames=\\$?;"
      "'{dvp}' frames '{run}' -o '{m}/old' --size 160x60 >/dev/null 2>>'{m}/../err'; echo old=\\$?;"
      "'{dvp}' generate --count 100 --keep-trivial -o '{m}/g' >/dev/null 2>>'{m}/../err'; echo "
      "generate=\\$?;"
      "'{dvp}' report '{src}/tests/reports/data/browser_xss.toml' -o '{m}/r' --size 320x120 "
      "--preset veryfast "
      "--no-golden --no-non-cooperative >/dev/null 2>/dev/null; echo report=\\$?;"
      "'{dvp}' report '{src}/tests/reports/data/browser_xss.toml' -o '{m}/old' --size 320x120 "
      "--preset veryfast "
      "--no-golden --no-non-cooperative >/dev/null 2>/dev/null; echo report_old=\\$?;"
      "ls -A '{m}' '{m}/old'",
      fmt::arg("m", m), fmt::arg("dvp", dvp), fmt::arg("run", (dir_ / "run.json").string()),
      fmt::arg("src", DVP_SOURCE_DIR));
  fs::remove(dir_ / "err");
  const Result r = dvp::test::run_command(fmt::format("unshare -rm sh -c \"{}\"", script));
  EXPECT_EQ(
      r.out,
      fmt::format(
          "frames=2\nold=2\ngenerate=2\nreport=2\nreport_old=2\n{0}:\nold\n\n{0}/old:\nnote.txt\n",
          m))
      << r.err;
  const std::string err = dvp::test::read_file(dir_ / "err");
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 3) << err;
  EXPECT_NE(err.find(fmt::format("dvp: {}/f/frame-", m)), std::string::npos) << err;
  EXPECT_NE(err.find(fmt::format("dvp: {}/old/frame-", m)), std::string::npos) << err;
  EXPECT_NE(err.find(fmt::format("dvp: {}/g/gen_0_", m)), std::string::npos) << err;
  EXPECT_NE(err.find(".png: cannot write: write failed (disk full?)\n"), std::string::npos) << err;
  EXPECT_EQ(err.find(".tmp-"), std::string::npos) << err;
}

// A read-only folder is reported as the system names it ("Read-only file system"), not as
// a missing file, by every kind of output.
TEST_F(CliReports, AReadOnlyFolderIsNamedSo) {
  if (dvp::test::run_command("unshare -rm true").code != 0)
    GTEST_SKIP() << "no user namespaces here";
  const fs::path mnt = dir_ / "read-only";
  fs::create_directories(mnt);
  std::ofstream(dir_ / "ro-spec.toml")
      << "scenarios = [\"" << DVP_SOURCE_DIR
      << "/scenarios/fig1_two_mevs.toml\"]\n[variants.a]\nduration_s = 0.2\n";
  const std::string dvp = DVP_BINARY, m = mnt.string(), run = (dir_ / "run.json").string();
  const std::string script = fmt::format(
      "mount -t tmpfs -o ro,size=64k tmpfs '{m}' || exit 99;"
      "'{dvp}' run '{src}/tests/reports/data/browser_xss.toml' -o '{m}/x.json' >/dev/null;"
      "'{dvp}' render '{run}' --step 0 -o '{m}/a.png'; '{dvp}' export '{run}' -o '{m}/e.csv';"
      "'{dvp}' frames '{run}' -o '{m}/f'; '{dvp}' sweep '{spec}' -o '{m}/s' --worst 0; true",
      fmt::arg("m", m), fmt::arg("dvp", dvp), fmt::arg("run", run), fmt::arg("src", DVP_SOURCE_DIR),
      fmt::arg("spec", (dir_ / "ro-spec.toml").string()));
  const Result r = dvp::test::run_command(fmt::format("unshare -rm sh -c \"{}\"", script));
  EXPECT_EQ(r.err,
            fmt::format("dvp: {0}/x.json: cannot write: Read-only file system\n"
                        "dvp: {0}/a.png: cannot write: Read-only file system\n"
                        "dvp: {0}/e.csv: cannot write: Read-only file system\n"
                        "dvp: {0}/f: cannot create the folder: Read-only file system\n"
                        "dvp: {0}/s: cannot create the output folder: Read-only file system\n",
                        m));
}
