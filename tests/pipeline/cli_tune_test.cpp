// `dvp tune` through the real binary on a tiny budget (two 1-second use-cases to train
// on, one to validate): the outputs are there and valid, the same for --jobs 1 and 2,
// --resume simulates nothing again, and bad input is one line with exit code 2.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "dvp/pipeline/tune.hpp"
#include "dvp/record/scenario.hpp"
#include "dvp_run.hpp"

namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& file) { return dvp::test::read_file(file); }

// progress.csv without its last column (wall_s).
std::string without_wall(const std::string& csv) { return dvp::test::without_last_column(csv); }

}  // namespace
namespace dvp::test {
inline int count_of(const std::string& s, const std::string& what) {
  int n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}
}  // namespace dvp::test
namespace {

class CliTune : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           fmt::format("dvp-cli-tune-{}-{}", ::getpid(),
                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const std::string sc = std::string(DVP_SOURCE_DIR) + "/scenarios/";
    std::ofstream(dir_ / "t.toml")
        << "name = \"tiny\"\nmethod = \"cmaes\"\nseed = 4\nbudget = 16\n"
        << "[weights]\noverlap_planned = { min = 90, max = 9000 }\n"
        << "progress = { min = 0.19, max = 19 }\n"
        << "[training]\nscenarios = [\"" << sc << "fig1_two_mevs.toml\", \"" << sc
        << "fig5_race_offset_5m.toml\"]\noverrides = [\"duration_s=1\"]\n"
        << "[validation]\nscenarios = [\"" << sc
        << "fig3_three_mevs_3_lanes.toml\"]\noverrides = [\"duration_s=1\"]\n"
        << "[objective]\ncollision_penalty = 100\n[cmaes]\npopulation = 4\n"
        << "[ga]\npopulation = 4\n[random]\nbatch = 4\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CliTune, WritesWeightsProgressAndPageTheSameForAnyJobs) {
  const auto a = dvp::test::run_dvp(
      fmt::format("tune '{}' -o '{}' --jobs 1", (dir_ / "t.toml").string(), (dir_ / "a").string()));
  ASSERT_EQ(a.code, 0) << a.err;
  const auto b = dvp::test::run_dvp(
      fmt::format("tune '{}' -o '{}' --jobs 2", (dir_ / "t.toml").string(), (dir_ / "b").string()));
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_NE(a.out.find("tune cmaes: 8 weight sets, 16 training runs"), std::string::npos) << a.out;
  const std::string wa = read(dir_ / "a" / "weights.toml");
  EXPECT_EQ(wa, read(dir_ / "b" / "weights.toml"));
  const std::string pa = read(dir_ / "a" / "progress.csv");
  EXPECT_EQ(without_wall(pa), without_wall(read(dir_ / "b" / "progress.csv")));
  // Two batches: the start and 4 samples, then the budget's last 3 (8 weight sets).
  EXPECT_EQ(std::count(pa.begin(), pa.end(), '\n'), 3) << pa;
  EXPECT_NE(wa.find("method cmaes, seed 4, budget 16"), std::string::npos) << wa;
  // A valid --weights file: dvp's own loader reads it.
  const auto p = dvp::record::parse_parameters(wa, "weights.toml", {});
  EXPECT_GE(p.weights.overlap_planned, 90.0);
  EXPECT_LE(p.weights.overlap_planned, 9000.0);
  const std::string html = read(dir_ / "a" / "index.html");
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("MEV collision rate"), std::string::npos);
  // A different seed searches elsewhere.
  const auto c = dvp::test::run_dvp(
      fmt::format("tune '{}' -o '{}' --seed 5", (dir_ / "t.toml").string(), (dir_ / "c").string()));
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(without_wall(read(dir_ / "c" / "progress.csv")), without_wall(pa));
}

TEST_F(CliTune, ResumeSimulatesNothingAgainAndEveryMethodRuns) {
  const std::string spec = (dir_ / "t.toml").string(), out = (dir_ / "o").string();
  const auto a =
      dvp::test::run_dvp(fmt::format("tune '{}' -o '{}' --method random --budget 8", spec, out));
  ASSERT_EQ(a.code, 0) << a.err;
  const std::string first = read(dir_ / "o" / "weights.toml");
  const auto b = dvp::test::run_dvp(
      fmt::format("tune '{}' -o '{}' --method random --budget 8 --resume", spec, out));
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_NE(b.out.find("8 training runs (8 from the cache)"), std::string::npos) << b.out;
  EXPECT_EQ(read(dir_ / "o" / "weights.toml"), first);
  for (const char* m : {"twiddle", "ga"}) {
    const auto r = dvp::test::run_dvp(
        fmt::format("tune '{}' -o '{}' --method {} --budget 6 --resume", spec, out, m));
    ASSERT_EQ(r.code, 0) << m << r.err;
    EXPECT_TRUE(fs::exists(dir_ / "o" / fmt::format("progress_{}.csv", m)));
  }
  EXPECT_NE(read(dir_ / "o" / "weights.toml").find("method ga"), std::string::npos);
  // A changed spec refuses the old cache.
  std::ofstream(dir_ / "t.toml", std::ios::app) << "\n";
  const auto c = dvp::test::run_dvp(
      fmt::format("tune '{}' -o '{}' --method random --budget 8 --resume", spec, out));
  EXPECT_EQ(c.code, 2);
  EXPECT_NE(c.err.find("cache.json"), std::string::npos) << c.err;
}

// A cache entry that encode() cannot have written (malformed, or out of range) is bad
// input under --resume: one line naming cache.json, never an internal error or a result.
TEST_F(CliTune, ResumeRefusesATamperedCacheEntry) {
  const std::string spec = (dir_ / "t.toml").string(), out = (dir_ / "o").string();
  ASSERT_EQ(
      dvp::test::run_dvp(fmt::format("tune '{}' -o '{}' --method random --budget 4", spec, out))
          .code,
      0);
  const std::string cache = read(dir_ / "o" / "cache.json");
  const std::regex entry(R"("-?[0-9][^"]* [^"]+ [0-9]+ [0-9]+ [0-9]+")");
  ASSERT_TRUE(std::regex_search(cache, entry)) << cache;
  for (const char* bad :
       {"hello", "", "5", "0 nan 0 9 10", "0 -1000000000 0 9 10", "0 0 0 99 10", "0 0 0 1 1 7"}) {
    std::ofstream(dir_ / "o" / "cache.json") << std::regex_replace(
        cache, entry, fmt::format("\"{}\"", bad), std::regex_constants::format_first_only);
    const auto r = dvp::test::run_dvp(
        fmt::format("tune '{}' -o '{}' --method random --budget 4 --resume", spec, out));
    EXPECT_EQ(r.code, 2) << bad << ": " << r.out << r.err;
    EXPECT_NE(r.err.find("cache.json: entry "), std::string::npos) << bad << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

// A well-formed result edited by hand (no collision cost, no halting cost) is refused
// by the entries' digest; so is a cache of other inputs (a scenario file changed, other
// --weights), and a FIFO where cache.json belongs is refused, not waited on.
TEST_F(CliTune, ResumeRefusesAnEditedResultOtherInputsAndAFifo) {
  fs::copy_file(std::string(DVP_SOURCE_DIR) + "/scenarios/fig1_two_mevs.toml", dir_ / "fig1.toml");
  std::string spec_text = read(dir_ / "t.toml");
  const std::string shipped = std::string(DVP_SOURCE_DIR) + "/scenarios/fig1_two_mevs.toml";
  spec_text.replace(spec_text.find(shipped), shipped.size(), (dir_ / "fig1.toml").string());
  std::ofstream(dir_ / "t.toml", std::ios::trunc) << spec_text;
  const std::string spec = (dir_ / "t.toml").string(), out = (dir_ / "o").string();
  const std::string resume =
      fmt::format("tune '{}' -o '{}' --method random --budget 4 --resume", spec, out);
  ASSERT_EQ(
      dvp::test::run_dvp(fmt::format("tune '{}' -o '{}' --method random --budget 4", spec, out))
          .code,
      0);
  const fs::path cache_file = dir_ / "o" / "cache.json";
  const std::string cache = read(cache_file);
  const std::regex entry(R"("-?[0-9][^"]* [^"]+ [0-9]+ [0-9]+ [0-9]+")");
  ASSERT_TRUE(std::regex_search(cache, entry)) << cache;
  std::ofstream(cache_file, std::ios::trunc)
      << std::regex_replace(cache, entry, "\"0 0 0 0 0\"", std::regex_constants::format_first_only);
  auto r = dvp::test::run_dvp(resume);
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_EQ(
      r.err,
      fmt::format("dvp: {}: its entries do not match their digest (edited?); use a fresh folder or "
                  "drop --resume\n",
                  cache_file.string()));
  std::ofstream(cache_file, std::ios::trunc) << cache;
  ASSERT_EQ(dvp::test::run_dvp(resume).code, 0);
  const std::string other = fmt::format(
      "dvp: {}: tuned with another spec, scenario file, --weights, --set, --max-work or dvp "
      "version; use a fresh "
      "folder or drop --resume\n",
      cache_file.string());
  std::ofstream(dir_ / "w.toml") << "progress = 2\n";
  r = dvp::test::run_dvp(resume + fmt::format(" --weights '{}'", (dir_ / "w.toml").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, other);
  std::ofstream(dir_ / "fig1.toml", std::ios::app) << "# an edit\n";
  r = dvp::test::run_dvp(resume);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, other);
  fs::remove(cache_file);
  ASSERT_EQ(::mkfifo(cache_file.c_str(), 0644), 0);
  r = dvp::test::run_dvp(resume);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, fmt::format("dvp: {}: is not a regular file, expected a tune cache\n",
                               cache_file.string()));
}

// validation_every: the current best is scored on the validation set at the first row,
// then only after that many training runs, and always at the end.
TEST_F(CliTune, ValidationEveryScoresTheBestLessOftenAndAlwaysAtTheEnd) {
  const std::string spec =
      "validation_every = 1000\n" + read(dir_ / "t.toml");  // a top-level key: first
  std::ofstream(dir_ / "t.toml") << spec;
  const auto a =
      dvp::test::run_dvp(fmt::format("tune '{}' -o '{}' --method twiddle --budget 10 --jobs 2",
                                     (dir_ / "t.toml").string(), (dir_ / "o").string()));
  ASSERT_EQ(a.code, 0) << a.err;
  std::istringstream csv(read(dir_ / "o" / "progress.csv"));
  std::string line;
  std::vector<std::string> validation;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::istringstream row(line);
    for (std::string x; std::getline(row, x, ',');) f.push_back(x);
    validation.push_back(f.at(7));
  }
  ASSERT_GE(validation.size(), 4u);
  for (std::size_t i = 1; i + 1 < validation.size(); ++i)
    EXPECT_EQ(validation[i], validation[0]) << i;
  // The last row is the end point's, as the summary says.
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(a.out, m, std::regex("validation objective: start \\S+, tuned (\\S+);")))
      << a.out;
  // The closing line says how the tuned set did on validation, never only "weights in".
  std::smatch v;
  ASSERT_TRUE(
      std::regex_search(a.out, v, std::regex("validation objective: start (\\S+), tuned (\\S+);")))
      << a.out;
  const double start = std::stod(v[1]), tuned = std::stod(v[2]);
  // Compared as printed (6 digits): equal text leaves the verdict to the digits not shown.
  const std::string verdict = tuned > start ? "(worse than" : tuned < start ? "(better than" : "(";
  EXPECT_NE(a.out.find("tuned weights " + verdict), std::string::npos) << a.out;
  EXPECT_EQ(fmt::format("{:.6g}", std::stod(validation.back())), m[1].str());
}

#ifdef DVP_MPIRUN
TEST_F(CliTune, TwoMpiRanksGiveTheSameWeightsAndProgress) {
  const std::string spec = (dir_ / "t.toml").string();
  const auto a =
      dvp::test::run_dvp(fmt::format("tune '{}' -o '{}' --jobs 1", spec, (dir_ / "a").string()));
  ASSERT_EQ(a.code, 0) << a.err;
  const auto m = dvp::test::run_command(fmt::format(
      "{} tune '{}' -o '{}' --jobs 1", dvp::test::mpirun_two_ranks(), spec, (dir_ / "m").string()));
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_EQ(read(dir_ / "a" / "weights.toml"), read(dir_ / "m" / "weights.toml"));
  EXPECT_EQ(without_wall(read(dir_ / "a" / "progress.csv")),
            without_wall(read(dir_ / "m" / "progress.csv")));
  // Rank 0 alone prints the summary.
  EXPECT_EQ(dvp::test::count_of(m.out, "tune cmaes:"), 1) << m.out;
}
#endif

TEST_F(CliTune, BadInputIsOneLineAndExitCode2) {
  std::ofstream(dir_ / "bad.toml") << "method = \"sgd\"\n";
  const auto a = dvp::test::run_dvp(
      fmt::format("tune '{}' -o '{}'", (dir_ / "bad.toml").string(), (dir_ / "x").string()));
  EXPECT_EQ(a.code, 2);
  EXPECT_NE(a.err.find("bad.toml:1:"), std::string::npos) << a.err;
  EXPECT_EQ(std::count(a.err.begin(), a.err.end(), '\n'), 1) << a.err;
  EXPECT_FALSE(fs::exists(dir_ / "x" / "weights.toml"));
  const auto b = dvp::test::run_dvp(fmt::format("tune '{}' -o '{}' --method sgd",
                                                (dir_ / "t.toml").string(), (dir_ / "x").string()));
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.err.find("--method"), std::string::npos) << b.err;
  const auto c = dvp::test::run_dvp(fmt::format("tune '{}' -o '{}' --budget 0",
                                                (dir_ / "t.toml").string(), (dir_ / "x").string()));
  EXPECT_EQ(c.code, 2);
  // A spec override a scenario refuses names the spec and its set, and leaves no folder.
  std::string lanes = read(dir_ / "t.toml");
  const std::string duration = "overrides = [\"duration_s=1\"]";
  lanes.replace(lanes.find(duration), duration.size(), "overrides = [\"road.lanes=99\"]");
  std::ofstream(dir_ / "lanes.toml") << lanes;
  const auto l = dvp::test::run_dvp(fmt::format("tune '{}' -o '{}'", (dir_ / "lanes.toml").string(),
                                                (dir_ / "lanes-out").string()));
  EXPECT_EQ(l.code, 2);
  EXPECT_EQ(
      l.err,
      fmt::format(
          "dvp: {} [training]: --set road.lanes=99: 'lanes' must be an integer in 1..16, got 99\n",
          (dir_ / "lanes.toml").string()));
  EXPECT_FALSE(fs::exists(dir_ / "lanes-out"));
  // A cache of the earlier schema (keys of the tuned weights only) is refused, by name.
  fs::create_directories(dir_ / "old");
  std::ofstream(dir_ / "old" / "cache.json")
      << R"({"schema": "dvpsim.tune-cache/1", "spec_hash": "0", "entries": {}})";
  const auto d = dvp::test::run_dvp(fmt::format(
      "tune '{}' -o '{}' --resume", (dir_ / "t.toml").string(), (dir_ / "old").string()));
  EXPECT_EQ(d.code, 2);
  EXPECT_NE(d.err.find("cache.json: schema \"dvpsim.tune-cache/1\", not dvpsim.tune-cache/3"),
            std::string::npos)
      << d.err;
  EXPECT_EQ(std::count(d.err.begin(), d.err.end(), '\n'), 1) << d.err;
}

}  // namespace
