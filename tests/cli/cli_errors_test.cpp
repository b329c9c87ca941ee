// Command-line errors through the real `dvp` binary: every parse or validation error,
// every refused option value and every third-party complaint is ONE line on stderr,
// "dvp: WHERE: problem", exit code 2; --help still prints the full text; control
// characters never reach the terminal raw.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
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
  EXPECT_EQ(escape_control("caf\xc3\xa9 \xe2\x80\x94 \xf0\x9f\x9a\x97"), "caf\xc3\xa9 \xe2\x80\x94 \xf0\x9f\x9a\x97");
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
  EXPECT_EQ(r.err, "dvp: " + dvp::escape_control(name) + ": cannot open scenario file (missing or unreadable)\n");
}

}  // namespace
