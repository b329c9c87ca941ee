// `dvp tune SPEC --evaluate POINTS.csv|-` through the real binary: it scores weight sets
// with the tuner's own objective (the numbers `dvp tune` reports for the same weights),
// answers each batch of a stream, and rejects a malformed points file with one line
// naming the file and line, exit code 2 and nothing on standard output.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "dvp_run.hpp"

namespace fs = std::filesystem;

namespace {

class CliTuneEvaluate : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           fmt::format("dvp-cli-tune-evaluate-{}-{}", ::getpid(),
                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const std::string sc = std::string(DVP_SOURCE_DIR) + "/scenarios/";
    std::ofstream(spec()) << "name = \"tiny\"\nmethod = \"random\"\nseed = 4\nbudget = 8\n"
                          << "[weights]\noverlap_planned = { min = 90, max = 9000 }\n"
                          << "progress = { min = 0.5, max = 4, scale = \"linear\" }\n"
                          << "[training]\nscenarios = [\"" << sc << "fig1_two_mevs.toml\", \"" << sc
                          << "fig5_race_offset_5m.toml\"]\noverrides = [\"duration_s=1\"]\n"
                          << "[validation]\nscenarios = [\"" << sc
                          << "fig3_three_mevs_3_lanes.toml\"]\noverrides = [\"duration_s=1\"]\n"
                          << "[objective]\ncollision_penalty = 100\n[random]\nbatch = 4\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string spec() const { return (dir_ / "t.toml").string(); }
  std::string points(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  dvp::test::DvpRun evaluate(const std::string& file, const std::string& more = "") const {
    return dvp::test::run_dvp(
        fmt::format("tune '{}' --evaluate '{}' --jobs 2 {}", spec(), file, more));
  }
  fs::path dir_;
};

// The objective column of each data row of `csv` (the evaluation's output).
std::vector<double> objectives(const std::string& csv) {
  std::vector<double> out;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "point,objective,runs,collided,halting_cost_mean,checks_passed,checks_total");
  while (std::getline(in, line)) out.push_back(std::stod(line.substr(line.find(',') + 1)));
  return out;
}

std::string six_digits(double v) { return fmt::format("{:.6g}", v); }

TEST_F(CliTuneEvaluate, ScoresWeightSetsAsTheTunerDoes) {
  const auto t =
      dvp::test::run_dvp(fmt::format("tune '{}' -o '{}' --jobs 1", spec(), (dir_ / "o").string()));
  ASSERT_EQ(t.code, 0) << t.err;
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(t.out, m, std::regex("training objective: start (\\S+), tuned (\\S+)")))
      << t.out;
  const std::string start = m[1], tuned = m[2];
  // The tuned set, as weights.toml wrote it (shortest round-trip values).
  const std::string w = dvp::test::read_file(dir_ / "o" / "weights.toml");
  std::smatch planned, progress;
  ASSERT_TRUE(std::regex_search(w, planned, std::regex("\noverlap_planned = (\\S+)\n")));
  ASSERT_TRUE(std::regex_search(w, progress, std::regex("\nprogress = (\\S+)\n")));
  // Row 0: the weights as shipped (nothing named: an empty header is not allowed, so
  // name one weight at its shipped value); row 1: the tuned set.
  const auto a =
      evaluate(points("p.csv", fmt::format("overlap_planned,progress\n895.28,1.90851\n{},{}\n",
                                           planned[1].str(), progress[1].str())));
  ASSERT_EQ(a.code, 0) << a.err;
  const auto v = objectives(a.out);
  ASSERT_EQ(v.size(), 2u) << a.out;
  EXPECT_EQ(six_digits(v[0]), start) << a.out;
  EXPECT_EQ(six_digits(v[1]), tuned) << a.out;
  EXPECT_NE(a.out.find("\n0,"), std::string::npos);
  EXPECT_NE(a.out.find(",2,"), std::string::npos) << "two training runs per weight set: " << a.out;
  // --unit: coordinates of the spec's bounds (progress is linear: 0 is its min exactly).
  const auto u = evaluate(points("u.csv", "progress,overlap_planned\n0,0.5\n"), "--unit");
  const auto x = evaluate(points("x.csv", "progress,overlap_planned\n0.5,900\n"));
  ASSERT_EQ(u.code, 0) << u.err;
  ASSERT_EQ(x.code, 0) << x.err;
  EXPECT_NEAR(objectives(u.out).at(0), objectives(x.out).at(0),
              1e-3 * std::abs(objectives(x.out).at(0)) + 1e-9);
  // --on validation: the validation set (one scenario).
  const auto val = evaluate(points("p.csv", "progress\n1.90851\n"), "--on validation");
  ASSERT_EQ(val.code, 0) << val.err;
  EXPECT_NE(val.out.find("\n0,"), std::string::npos);
  EXPECT_NE(val.out.find(",1,"), std::string::npos) << val.out;
}

TEST_F(CliTuneEvaluate, AnswersEachBatchOfAStream) {
  const auto r = dvp::test::run_command(
      fmt::format("printf 'progress\\n1\\n2\\n\\n3\\n' | '{}' tune '{}' --evaluate - --jobs 2",
                  DVP_BINARY, spec()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(objectives(r.out).size(), 3u) << r.out;
  EXPECT_NE(r.out.find("\n2,"), std::string::npos) << r.out;
  // The same weight sets from a file give the same numbers.
  const auto f = evaluate(points("p.csv", "progress\n1\n2\n\n3\n"));
  ASSERT_EQ(f.code, 0) << f.err;
  EXPECT_EQ(f.out, r.out);
}

TEST_F(CliTuneEvaluate, MalformedPointsAreOneLineNamingFileAndLine) {
  struct Bad {
    std::string name, text, more, expected;
  };
  const std::vector<Bad> bad = {
      {"empty.csv", "", "", "empty.csv: empty"},
      {"header_only.csv", "progress\n", "", "header_only.csv: no weight sets"},
      {"unknown.csv", "progress,speedy\n1,2\n", "",
       "unknown.csv:1: 'speedy' is not a tunable weight"},
      {"twice.csv", "progress,progress\n1,2\n", "", "twice.csv:1: 'progress' is given twice"},
      {"short.csv", "progress,overlap_hdv\n1,80\n1\n", "", "short.csv:3: expected 2 values"},
      {"word.csv", "progress\n1\nfast\n", "",
       "word.csv:3: 'progress': expected a finite number, got 'fast'"},
      {"nan.csv", "progress\nnan\n", "", "nan.csv:2: 'progress': expected a finite number"},
      {"range.csv", "overlap_hdv\n-1\n", "", "range.csv:2: 'overlap_hdv' must be in"},
      {"unit_range.csv", "progress,overlap_planned\n0.5,1.5\n", "--unit",
       "unit_range.csv:2: 'overlap_planned' must be in 0..1"},
      {"unit_other.csv", "progress,overlap_planned,overlap_hdv\n0,0,0\n", "--unit",
       "unit_other.csv:1: 'overlap_hdv' is not a tuned weight"},
      {"unit_missing.csv", "progress\n0\n", "--unit",
       "unit_missing.csv:1: --unit: no column for 'overlap_planned'"},
  };
  for (const auto& b : bad) {
    const auto r = evaluate(points(b.name, b.text), b.more);
    EXPECT_EQ(r.code, 2) << b.name << ": " << r.err;
    EXPECT_NE(r.err.find(b.expected), std::string::npos) << b.name << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << b.name << ": " << r.err;
    EXPECT_EQ(r.out, "") << b.name << ": a file is checked whole before anything is scored";
  }
  const auto missing = evaluate((dir_ / "missing.csv").string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("missing.csv"), std::string::npos) << missing.err;
  // Options that only mean something with (or without) --evaluate.
  const auto unit =
      dvp::test::run_dvp(fmt::format("tune '{}' -o '{}' --unit", spec(), (dir_ / "o").string()));
  EXPECT_EQ(unit.code, 2);
  EXPECT_NE(unit.err.find("--unit: only with --evaluate"), std::string::npos) << unit.err;
  const auto budget = evaluate(points("p.csv", "progress\n1\n"), "--budget 4");
  EXPECT_EQ(budget.code, 2);
  EXPECT_NE(budget.err.find("--evaluate: tunes nothing"), std::string::npos) << budget.err;
  const auto on = evaluate(points("p.csv", "progress\n1\n"), "--on testing");
  EXPECT_EQ(on.code, 2);
  EXPECT_NE(on.err.find("--on"), std::string::npos) << on.err;
}

}  // namespace
