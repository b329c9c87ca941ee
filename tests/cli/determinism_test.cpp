// docs/design.md#determinism: the same scenario and build give a bit-identical run.json
// whatever the thread count. For every shipped use-case, `dvp run` in separate processes
// at --threads 1 (twice), 2 and 8 must write the same bytes, and those bytes must be a
// whole record of that scenario: it reads back (read_run) as the scenario loaded here,
// with every step, and writing it again gives the same bytes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "dvp/record/record.hpp"
#include "dvp/record/scenario.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<std::string> use_cases() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(fs::path(DVP_SOURCE_DIR) / "scenarios")) {
    const auto name = e.path().filename().string();
    if (e.path().extension() == ".toml" && name != "weights.toml")
      out.push_back(e.path().stem().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class Determinism : public ::testing::TestWithParam<std::string> {};

TEST_P(Determinism, SameBytesAtEveryThreadCountAndInEveryProcess) {
  const fs::path scenario = fs::path(DVP_SOURCE_DIR) / "scenarios" / (GetParam() + ".toml");
  // Per process: checkouts tested side by side share the temporary folder.
  const fs::path dir = fs::temp_directory_path() /
                       ("dvp_determinism_" + std::to_string(::getpid()) + "_" + GetParam());
  fs::remove_all(dir);
  fs::create_directories(dir);

  struct Run {
    int threads;
    fs::path out;
  };
  const std::vector<Run> runs = {
      {1, dir / "t1.json"}, {1, dir / "t1-again.json"}, {2, dir / "t2.json"}, {8, dir / "t8.json"}};
  for (const auto& r : runs) {
    const std::string cmd = std::string(DVP_BINARY) + " run " + scenario.string() + " -o " +
                            r.out.string() + " --threads " + std::to_string(r.threads) +
                            " >/dev/null";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
  }

  const std::string first = read_bytes(runs[0].out);
  for (std::size_t i = 1; i < runs.size(); ++i) {
    // Not EXPECT_EQ on the strings: a failure would print two records of ~1 MB.
    EXPECT_TRUE(read_bytes(runs[i].out) == first)
        << runs[i].out << " (--threads " << runs[i].threads << ") differs from " << runs[0].out
        << " (--threads 1)";
  }

  const dvp::record::Scenario loaded = dvp::record::load_scenario(scenario);
  const dvp::record::RunRecord record = dvp::record::parse_run(first, runs[0].out.string());
  EXPECT_TRUE(record.scenario == loaded) << "the record does not embed the scenario as loaded";
  ASSERT_EQ(record.steps.size(), static_cast<std::size_t>(loaded.steps()) + 1);
  for (const auto& step : record.steps) EXPECT_EQ(step.vehicles.size(), loaded.vehicles.size());
  EXPECT_TRUE(dvp::record::to_json_text(record) == first)
      << "reading and writing the record again changes its bytes";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(UseCases, Determinism, ::testing::ValuesIn(use_cases()),
                         [](const auto& info) { return info.param; });

}  // namespace
