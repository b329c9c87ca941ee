// Command-line errors through the real `dvp` binary: every parse or validation error,
// every refused option value and every third-party complaint is ONE line on stderr,
// "dvp: WHERE: problem", exit code 2; --help still prints the full text; control
// characters never reach the terminal raw.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "dvp_process.hpp"

namespace {

namespace fs = std::filesystem;
using dvp_test::count_lines;
using dvp_test::DvpResult;
using dvp_test::expect_one_line;
using dvp_test::expect_some_line;
using dvp_test::has_raw_control;
using dvp_test::run_dvp;

const std::string kScenario = DVP_SOURCE_DIR "/scenarios/fig1_two_mevs.toml";
const std::string kShortScenario = DVP_SOURCE_DIR "/tests/reports/data/browser_xss.toml";

class CliErrors : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = dvp_test::scratch_folder("errors");
    const DvpResult r = run_dvp({"run", kShortScenario, "-o", (dir_ / "run.json").string()});
    ASSERT_EQ(r.code, 0) << r.err;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string run_json() { return (dir_ / "run.json").string(); }
  static std::string out(const std::string& name) { return (dir_ / name).string(); }
  static fs::path dir_;
};
fs::path CliErrors::dir_;

// Class A: CLI11 parse and validation errors.
TEST_F(CliErrors, NumberOptionsAreOneLineNamingTheOption) {
  expect_one_line({"run", kScenario, "-o", out("x.json"), "--threads", "-1"},
                  "dvp: --threads: expected a whole number >= 0, got -1");
  expect_one_line({"run", kScenario, "-o", out("x.json"), "--threads", "abc"},
                  "dvp: --threads: expected a whole number >= 0, got abc");
  expect_one_line({"report", "--jobs", "-1"}, "dvp: --jobs: expected a whole number >= 0, got -1");
  expect_one_line({"render", run_json(), "--step", "1e9", "-o", out("f.png")},
                  "dvp: --step: expected a whole number >= 0, got 1e9");
  expect_one_line(
      {"run", kScenario, "-o", out("x.json"), "--threads", std::string(400, '9')},
      "dvp: --threads: expected a whole number >= 0, got 999999999999999999999999... (at most "
      "2147483647)");
  expect_one_line({"video", run_json(), "-o", out("v.mp4"), "--fps", "0"},
                  "dvp: --fps: expected a whole number in 1..1000, got 0");
  expect_one_line({"figures", "-o", out("figs"), "--only", "1,7"},
                  "dvp: --only: expected a whole number in 1..5, got 7");
  EXPECT_FALSE(fs::exists(dir_ / "x.json"));
  EXPECT_FALSE(fs::exists(dir_ / "figs"));
}

TEST_F(CliErrors, FloatingOptionsMustBeFiniteAndInRange) {
  const std::string png = DVP_SOURCE_DIR "/golden/baselines/cairo/fig1_two_mevs/step-0000.png";
  expect_one_line({"golden", "diff", png, png, "--max-mismatched-fraction", "nan"},
                  "dvp: --max-mismatched-fraction: expected a finite number in 0..1, got nan");
  expect_one_line({"golden", "diff", png, png, "--threshold", "inf"},
                  "dvp: --threshold: expected a finite number in 0..1, got inf");
  expect_one_line({"golden", "diff", png, png, "--threshold", "1.5"},
                  "dvp: --threshold: expected a finite number in 0..1, got 1.5");
  EXPECT_EQ(
      run_dvp({"golden", "diff", png, png, "--threshold", "0.2", "--max-mismatched-fraction", "0"})
          .code,
      0);
}

TEST_F(CliErrors, OtherParseErrorsAreOneLine) {
  expect_one_line({}, "dvp: expected a command (see dvp --help)");
  expect_one_line({"bogus"}, "dvp: bogus: unknown command (see dvp --help)");
  expect_one_line({"golden", "bogus"}, "dvp: bogus: unknown command (see dvp golden --help)");
  expect_one_line({"run", kScenario}, "dvp: --output: required (see dvp run --help)");
  expect_one_line({"run", kScenario, "-o", out("x.json"), "--bogus"},
                  "dvp: --bogus: unexpected argument (see dvp run --help)");
  expect_one_line({"run", kScenario, "-o", out("x.json"), "--threads"},
                  "dvp: --threads: expected a value after it");
  expect_some_line({"run", kScenario, "-o", out("x.json"), "a", "b"});
  expect_some_line({"render", run_json(), "--step", "1", "-o", out("f.png"), "--backend"});
}

TEST_F(CliErrors, HelpStillPrintsTheFullText) {
  const DvpResult top = run_dvp({"--help"});
  EXPECT_EQ(top.code, 0) << top.err;
  for (const char* sub :
       {"run", "check", "render", "figures", "video", "frames", "report", "golden"}) {
    EXPECT_NE(top.out.find(sub), std::string::npos) << sub << "\n" << top.out;
  }
  const DvpResult run = run_dvp({"run", "--help"});
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("--threads"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("--weights"), std::string::npos) << run.out;
  EXPECT_EQ(run.err, "");
  // Only the named command's options are built (main.cpp); a nested command has its own.
  const DvpResult diff = run_dvp({"golden", "diff", "--help"});
  EXPECT_EQ(diff.code, 0) << diff.err;
  EXPECT_NE(diff.out.find("--threshold"), std::string::npos) << diff.out;
  const DvpResult all = run_dvp({"--help-all"});
  EXPECT_EQ(all.code, 0) << all.err;
  for (const char* option : {"--threads", "--camera", "--preset", "--jobs"}) {
    EXPECT_NE(all.out.find(option), std::string::npos) << option << "\n" << all.out;
  }
}

// Class B: third-party logs and limits.
TEST_F(CliErrors, VersionIsOneLineAndExitZero) {
  const DvpResult r = run_dvp({"--version"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::regex_match(
      r.out, std::regex("dvp [0-9]+\\.[0-9]+(\\.[0-9]+)? \\(run records dvpsim\\.run/1\\)\n")))
      << r.out;
}

TEST_F(CliErrors, VideoPresetIsCheckedUpFront) {
  expect_one_line({"video", run_json(), "-o", out("v.mp4"), "--preset", "bogus"},
                  "dvp: --preset: unknown x264 preset 'bogus' (expected ultrafast, superfast, "
                  "veryfast, faster, fast, "
                  "medium, slow, slower, veryslow, placebo)");
  expect_one_line({"report", kShortScenario, "-o", out("rep"), "--preset", "bogus"},
                  "dvp: --preset: unknown x264 preset 'bogus' (expected ultrafast, superfast, "
                  "veryfast, faster, fast, "
                  "medium, slow, slower, veryslow, placebo)");
  EXPECT_FALSE(fs::exists(dir_ / "v.mp4"));
  EXPECT_FALSE(fs::exists(dir_ / "rep"));
}

TEST_F(CliErrors, FrameSizeHasOneLimitForEveryCommand) {
  const std::string too_large =
      "dvp: --size: 16384x16384 is too large (at most 8192 pixels a side and 33554432 in all)";
  expect_one_line({"video", run_json(), "-o", out("v.mp4"), "--size", "16384x16384"}, too_large);
  expect_one_line({"render", run_json(), "--backend", "gl", "--size", "16384x16384", "--step", "1",
                   "-o", out("f.png")},
                  too_large);
  expect_one_line(
      {"frames", run_json(), "-o", out("frames"), "--size", "8192x8192"},
      "dvp: --size: 8192x8192 is too large (at most 8192 pixels a side and 33554432 in all)");
  expect_one_line(
      {"render", run_json(), "--size", "9000x10", "--step", "1", "-o", out("f.png")},
      "dvp: --size: 9000x10 is too large (at most 8192 pixels a side and 33554432 in all)");
  expect_one_line({"video", run_json(), "-o", out("v.mp4"), "--size", "0x10"},
                  "dvp: --size: '0x10' is not WIDTHxHEIGHT in pixels (e.g. 1280x480)");
  for (const char* f : {"v.mp4", "frames", "f.png"}) EXPECT_FALSE(fs::exists(dir_ / f)) << f;
}

TEST_F(CliErrors, EncoderLogsOnlyWithVerbose) {
  const DvpResult quiet = run_dvp({"video", run_json(), "-o", out("q.mp4"), "--size", "64x32"});
  EXPECT_EQ(quiet.code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  const DvpResult verbose =
      run_dvp({"video", run_json(), "-o", out("w.mp4"), "--size", "64x32", "--verbose"});
  EXPECT_EQ(verbose.code, 0) << verbose.err;
  EXPECT_NE(verbose.err.find("libx264"), std::string::npos) << verbose.err;
}

// --weights: a file that sets nothing is not silently the defaults.
TEST_F(CliErrors, WeightFileThatSetsNoWeightIsRefused) {
  const fs::path empty = dir_ / "empty_weights.toml";
  std::ofstream(empty) << "# nothing but a comment\n\n";
  expect_one_line(
      {"run", kScenario, "-o", out("w.json"), "--weights", empty.string()},
      "dvp: " + empty.string() +
          ": the weight file sets no weight (expected lines like 'overlap_hdv = 80.0')");
  expect_one_line(
      {"check", kScenario, "--weights", empty.string()},
      "dvp: " + empty.string() +
          ": the weight file sets no weight (expected lines like 'overlap_hdv = 80.0')");
  EXPECT_FALSE(fs::exists(dir_ / "w.json"));
}

// Class D: control characters in user strings.
TEST(EscapeControl, WritesEveryControlCharacterVisibly) {
  using dvp::escape_control;
  EXPECT_EQ(escape_control("plain M1 1.5 m/s"), "plain M1 1.5 m/s");
  EXPECT_EQ(escape_control("A\nsecond line"), "A\\nsecond line");
  EXPECT_EQ(escape_control("\r\t"), "\\r\\t");
  EXPECT_EQ(escape_control(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(escape_control("\x1b[31mred"), "\\x1b[31mred");
  EXPECT_EQ(escape_control("\x7f"), "\\x7f");
  EXPECT_EQ(escape_control("c1 \xc2\x85 \xc2\x9b"), "c1 \\u0085 \\u009b");  // NEL, CSI
  EXPECT_EQ(escape_control("lone \x9b byte \xff"), "lone \\x9b byte \\xff");
  EXPECT_EQ(escape_control("caf\xc3\xa9 \xe2\x80\x94 \xf0\x9f\x9a\x97"),
            "caf\xc3\xa9 \xe2\x80\x94 \xf0\x9f\x9a\x97");
  EXPECT_EQ(escape_control("back\\slash"), "back\\slash");
  EXPECT_EQ(escape_control(escape_control("\n\x1b")), escape_control("\n\x1b"));
}

TEST(EscapeControl, InputErrorIsAlwaysOneLine) {
  const dvp::InputError e("scenario.toml:3:7", "vehicle id 'A\nsecond line\x1b[2J' is used twice");
  EXPECT_STREQ(e.what(), "scenario.toml:3:7: vehicle id 'A\\nsecond line\\x1b[2J' is used twice");
}

TEST_F(CliErrors, ControlCharactersInPathsAreEscapedInErrors) {
  const std::string name = (dir_ / "bad\nname\x1b[2J.toml").string();
  const DvpResult r = run_dvp({"run", name, "-o", out("x.json")});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "dvp: " + dvp::escape_control(name) +
                       ": cannot open scenario file (missing or unreadable)\n");
}

// Ids and names with control characters: the loader may refuse them (one line), or
// accept them; then every summary line and page shows them escaped.
TEST_F(CliErrors, ControlCharactersInIdsNeverReachTheTerminalOrPagesRaw) {
  std::ifstream in(kShortScenario);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("name = \"browser_xss\"", "name = \"ctl\\u001b[31mred\"");
  replace("id = \"M1\"", "id = \"A\\nsecond line\"");
  const fs::path scenario = dir_ / "control.toml";
  std::ofstream(scenario) << text;
  const DvpResult run = run_dvp({"run", scenario.string(), "-o", out("control.json")});
  if (run.code == 2) {  // refused at load time: one line, escaped
    EXPECT_EQ(count_lines(run.err), 1) << run.err;
    EXPECT_FALSE(has_raw_control(run.err)) << run.err;
    return;
  }
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.out,
            "ctl\\x1b[31mred: 0 collisions (cost 0.0), speed kept A\\nsecond line 0.92 M2 1.01, 0 "
            "lane changes, min "
            "gap 0.27 m, score 0.13\n");
  const DvpResult report = run_dvp({"report", scenario.string(), "-o", out("control-report"),
                                    "--size", "160x60", "--no-golden"});
  ASSERT_EQ(report.code, 0) << report.err;
  EXPECT_FALSE(has_raw_control(report.out)) << report.out;
  EXPECT_FALSE(has_raw_control(report.err)) << report.err;
  int pages = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir_ / "control-report")) {
    const auto ext = e.path().extension();
    if (ext != ".html" && ext != ".svg") continue;
    ++pages;
    const std::string page = dvp_test::read_text(e.path());
    EXPECT_FALSE(has_raw_control(page)) << e.path();
    if (ext == ".html") {
      EXPECT_NE(page.find("ctl\\x1b[31mred"), std::string::npos) << e.path();
    }
  }
  EXPECT_GE(pages, 3);
  EXPECT_NE(dvp_test::read_text(dir_ / "control-report" / "index.html").find("A\\nsecond line"),
            std::string::npos);
}

// A manifest case that cannot be drawn is bad input, refused before any case is checked
// or any baseline written: one line naming the manifest and the case, exit 2.
TEST_F(CliErrors, GoldenCasesThatCannotBeDrawnAreBadInput) {
  const fs::path g = dir_ / "golden-bad";
  fs::create_directories(g);
  fs::copy_file(kShortScenario, g / "short.toml");
  std::ofstream(g / "nan.toml") << "name = \"nan\"\nduration_s = nan\n";
  const std::string head =
      "schema = \"dvpsim.golden/1\"\nscenarios_dir = \".\"\nbaselines_dir = \"baselines\"\n"
      "width_px = 80\nheight_px = 30\n[backends.cairo]\nthreshold = 0.1\ninclude_aa = false\n"
      "max_mismatched_pixels = 0\n";
  const std::string manifest = (g / "manifest.toml").string();
  for (const auto& [entry, message] :
       {std::pair{
            "[[entries]]\nscenario = \"short.toml\"\nsteps = [99999]\nbackends = [\"cairo\"]\n",
            ": case cairo/short/step-99999: step 99999 is past the end of the run"},
        std::pair{"[[entries]]\nscenario = \"nan.toml\"\nsteps = [0]\nbackends = [\"cairo\"]\n",
                  ": case cairo/nan/step-0000: "}}) {
    std::ofstream(manifest) << head << entry;
    for (const char* verb : {"check", "update"}) {
      const DvpResult r = run_dvp({"golden", verb, "--manifest", manifest});
      EXPECT_EQ(r.code, 2) << verb << ": " << r.out << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
      EXPECT_NE(r.err.find(manifest + message), std::string::npos) << r.err;
      EXPECT_FALSE(fs::exists(g / "baselines")) << verb;
    }
  }
}

// The golden check printout: case ids come from scenario file names.
TEST_F(CliErrors, GoldenCheckPrintsIdsEscaped) {
  const fs::path g = dir_ / "golden-control";
  fs::create_directories(g);
  fs::copy_file(kShortScenario, g / "x\x1b[31m.toml");
  std::ofstream(g / "manifest.toml")
      << "schema = \"dvpsim.golden/1\"\nscenarios_dir = \".\"\nbaselines_dir = "
         "\"baselines\"\nwidth_px = 80\nheight_px = 30\n"
         "[backends.cairo]\nthreshold = 0.1\ninclude_aa = false\n"
         "max_mismatched_pixels = 0\n"
         "[[entries]]\nscenario = \"x\\u001b[31m.toml\"\nsteps = [0]\n"
         "backends = [\"cairo\"]\n";
  const DvpResult r = run_dvp({"golden", "check", "--manifest", (g / "manifest.toml").string(),
                               "-o", (g / "out").string()});
  EXPECT_FALSE(has_raw_control(r.out)) << r.out;
  EXPECT_FALSE(has_raw_control(r.err)) << r.err;
  if (r.code == 2) return;        // the manifest refused the name: one line (checked above)
  EXPECT_EQ(r.code, 1) << r.err;  // the baseline is missing
  EXPECT_NE(r.out.find("MISSING cairo/x\\x1b[31m/step-0000"), std::string::npos) << r.out;
  EXPECT_FALSE(has_raw_control(dvp_test::read_text(g / "out" / "golden.html")));
}

}  // namespace
