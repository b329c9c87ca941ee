// `dvp check FILES` through the real binary: one line per criterion a file declares
// ([[expect]]), a file without criteria is a failure, exit 1 when anything fails and 2
// (one line, nothing run) for a file that does not load.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "dvp_process.hpp"

namespace {

namespace fs = std::filesystem;
using dvp_test::DvpResult;
using dvp_test::run_dvp;

// One MEV cruising alone for 0.4 s, with the criteria `expect`.
std::string lone_mev(const std::string& expect) {
  return "name = \"lone\"\nduration_s = 0.4\n[road]\nlanes = 3\nlane_width_m = 2.5\n"
         "[[vehicles]]\nid = \"M1\"\nkind = \"mev\"\nlane = 1\nx = 0.0\nspeed = 10.0\n" +
         expect;
}

const std::string kHolds =
    "[[expect]]\nkind = \"no_collision\"\npaper = \"V: the safest trajectory it can find\"\n"
    "[[expect]]\nkind = \"brakes_below\"\npaper = \"IV.B.2: continuity of driving\"\nvehicle = "
    "\"M1\"\n"
    "speed_mps = 5.0\never = false\n";
const std::string kFails =
    "[[expect]]\nkind = \"motion\"\npaper = \"a speed it cannot reach\"\nvehicle = \"M1\"\n"
    "measure = \"final_speed\"\nmin = 20.0\n";

class Check : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = dvp_test::scratch_folder("check"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

TEST_F(Check, PrintsEachCriterionAndPassesWhenAllHold) {
  const DvpResult r = run_dvp({"check", write("ok.toml", lone_mev(kHolds))});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("  pass no collision (count)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("-- V: the safest trajectory it can find\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  pass M1 speed never falls below 5 m/s (minimum, m/s)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("measured 10.000"), std::string::npos) << r.out;
  EXPECT_TRUE(r.out.ends_with("2 passed, 0 failed, 0 skipped\n")) << r.out;
}

TEST_F(Check, AFailingCriterionIsExitOne) {
  const DvpResult r = run_dvp({"check", write("fails.toml", lone_mev(kHolds + kFails))});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.out.find("  FAIL M1 final speed (m/s) >= 20"), std::string::npos) << r.out;
  EXPECT_TRUE(r.out.ends_with("2 passed, 1 failed, 0 skipped\n")) << r.out;
  EXPECT_EQ(r.err, "dvp: 1 of 3 criteria failed\n");
}

// A known deviation: expected to fail (counted as skipped), and a failure once it holds.
TEST_F(Check, AnOpenCriterionIsExpectedToFailAndReportedOnceItHolds) {
  const std::string open = "open = \"not reached yet\"\n";
  DvpResult r = run_dvp({"check", write("open.toml", lone_mev(kHolds + kFails + open))});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("  open M1 final speed (m/s) >= 20"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[open: not reached yet]"), std::string::npos) << r.out;
  EXPECT_TRUE(r.out.ends_with("2 passed, 0 failed, 1 skipped\n")) << r.out;
  r = run_dvp(
      {"check",
       write("fixed.toml",
             lone_mev(kHolds + "[[expect]]\nkind = \"no_collision\"\npaper = \"p\"\n" + open))});
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("  FIXED no collision (count)"), std::string::npos) << r.out;
  EXPECT_TRUE(r.out.ends_with("2 passed, 1 failed, 0 skipped\n")) << r.out;
}

TEST_F(Check, AFileWithoutCriteriaIsAFailure) {
  const std::string none = write("none.toml", lone_mev(""));
  const DvpResult r = run_dvp({"check", write("ok.toml", lone_mev(kHolds)), none});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.out.find(none + ": no [[expect]] criteria\n"), std::string::npos) << r.out;
  EXPECT_TRUE(r.out.ends_with("2 passed, 1 failed, 0 skipped\n")) << r.out;
  EXPECT_EQ(r.err, "dvp: 0 of 2 criteria failed, 1 file(s) declaring none\n");
}

// A use-case whose vehicles are renamed keeps criteria naming the old ones: refused at
// load, naming the file and the criterion, before anything runs.
TEST_F(Check, ACriterionNamingAMissingVehicleIsBadInput) {
  std::ifstream in(DVP_SOURCE_DIR "/scenarios/fig1_two_mevs.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("id = \"M1\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 9, "id = \"A1\"");
  const std::string renamed = write("renamed.toml", text);
  const DvpResult r = run_dvp({"check", write("ok.toml", lone_mev(kHolds)), renamed});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(dvp_test::count_lines(r.err), 1) << r.err;
  EXPECT_TRUE(r.err.starts_with("dvp: " + renamed + ":")) << r.err;
  EXPECT_NE(r.err.find("[[expect]] 1 (trajectory): 'vehicle': no vehicle 'M1' in the scenario"),
            std::string::npos)
      << r.err;
}

}  // namespace
