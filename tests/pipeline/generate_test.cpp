// pipeline::generate_scenarios: trivial candidates are skipped (IV.B.1), files depend
// only on (seed, candidate), bad input is one InputError.
#include "dvp/pipeline/generate.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "dvp/base/error.hpp"
#include "dvp/record/generate.hpp"
#include "dvp/record/scenario.hpp"
#include "dvp/sim/simulator.hpp"

namespace dvp::pipeline {
namespace {
namespace fs = std::filesystem;

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every file of `dir`, by name.
std::map<std::string, std::string> files_in(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    out[e.path().filename().string()] = read_text(e.path());
  return out;
}

GenerateOptions options(std::uint64_t count, std::uint64_t seed, const fs::path& dir,
                        bool keep_trivial) {
  GenerateOptions o;
  o.count = count;
  o.seed = seed;
  o.out_dir = dir;
  o.keep_trivial = keep_trivial;
  return o;
}

class GenerateScenarios : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           fmt::format("dvp-generate-{}-{}", ::getpid(),
                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::vector<GeneratedFile> run(GenerateOptions o, GenerateSummary* summary = nullptr) {
    std::vector<GeneratedFile> files;
    const GenerateSummary s =
        generate_scenarios(o, [&](const GeneratedFile& f) { files.push_back(f); });
    if (summary) *summary = s;
    return files;
  }
  fs::path dir_;
};

// The seed of these tests: its first 6 candidates score 4.65, 7.46, 0.00, 0.74, 1.50 and
// 0.00 (default weights): trivial ones (2 and 5) among non-trivial ones.
constexpr std::uint64_t kSeed = 3;

TEST_F(GenerateScenarios, KeepTrivialWritesTheFirstCandidatesAndTheDefaultSkipsTheTrivialOnes) {
  GenerateSummary kept_summary, summary;
  const auto kept = run(options(6, kSeed, dir_ / "kept", true), &kept_summary);
  ASSERT_EQ(kept.size(), 6u);
  EXPECT_EQ(kept_summary.candidates, 6u);
  EXPECT_EQ(kept_summary.skipped, 0u);
  std::vector<std::uint64_t> nontrivial_indices;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    EXPECT_EQ(kept[i].index, i);
    EXPECT_FALSE(kept[i].scored);
    EXPECT_EQ(kept[i].file, dir_ / "kept" / (record::generated_name(kSeed, i) + ".toml"));
    // The file as written, simulated as `dvp run` would.
    const record::Scenario sc = record::load_scenario(kept[i].file);
    if (sim::simulate(sc, {1}).outcome.score >= kTrivialScore) nontrivial_indices.push_back(i);
  }
  const std::size_t trivial = kept.size() - nontrivial_indices.size();
  ASSERT_GT(trivial, 0u) << "pick a seed whose first candidates hold a trivial one";
  ASSERT_GT(nontrivial_indices.size(), 0u)
      << "pick a seed whose first candidates hold a non-trivial one";

  // Without --keep-trivial: the non-trivial ones among the same candidates, same bytes,
  // every score at the threshold or above, and the trivial ones before the last skipped.
  const auto nontrivial =
      run(options(nontrivial_indices.size(), kSeed, dir_ / "default", false), &summary);
  ASSERT_EQ(nontrivial.size(), nontrivial_indices.size());
  EXPECT_EQ(summary.candidates, nontrivial_indices.back() + 1);
  EXPECT_EQ(summary.skipped, summary.candidates - nontrivial.size());
  EXPECT_GT(summary.skipped, 0u);
  const auto kept_files = files_in(dir_ / "kept");
  for (std::size_t k = 0; k < nontrivial.size(); ++k) {
    const auto& f = nontrivial[k];
    EXPECT_EQ(f.index, nontrivial_indices[k]);
    EXPECT_TRUE(f.scored);
    EXPECT_GE(f.score, kTrivialScore);
    EXPECT_EQ(read_text(f.file), kept_files.at(f.file.filename().string()));
  }
  EXPECT_EQ(files_in(dir_ / "default").size(), nontrivial.size());
}

TEST_F(GenerateScenarios, FileIDoesNotDependOnTheCount) {
  run(options(3, kSeed, dir_ / "three", true));
  run(options(12, kSeed, dir_ / "twelve", true));
  const auto three = files_in(dir_ / "three");
  const auto twelve = files_in(dir_ / "twelve");
  ASSERT_EQ(three.size(), 3u);
  ASSERT_EQ(twelve.size(), 12u);
  for (const auto& [name, bytes] : three) EXPECT_EQ(bytes, twelve.at(name)) << name;
  // And a second run writes the same bytes again.
  run(options(12, kSeed, dir_ / "again", true));
  EXPECT_EQ(files_in(dir_ / "again"), twelve);
}

TEST_F(GenerateScenarios, BadInputIsOneInputError) {
  const auto message = [&](GenerateOptions o) -> std::string {
    try {
      run(o);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(message(options(0, 1, dir_, true)),
            "--count: expected a whole number in 1..100000, got 0");
  EXPECT_EQ(message(options(kMaxCount + 1, 1, dir_, true)),
            "--count: expected a whole number in 1..100000, got 100001");
  fs::create_directories(dir_);
  std::ofstream(dir_ / "file") << "x";
  EXPECT_EQ(message(options(1, 1, dir_ / "file", true)),
            (dir_ / "file").string() + ": cannot write scenarios: exists and is not a folder");
  // The bound on candidates: nothing scores 1e18, two candidates per file are drawn.
  GenerateOptions never = options(1, 1, dir_ / "never", false);
  never.trivial_score = 1e18;
  never.max_candidates_per_file = 2;
  EXPECT_EQ(message(never),
            "--count: only 0 of 2 candidates scored 1e+18 or more (seed 1); ask for fewer files or "
            "use --keep-trivial");
  EXPECT_FALSE(fs::exists(dir_ / "never"));  // staged: a failed generation leaves no folder
}

}  // namespace
}  // namespace dvp::pipeline

namespace dvp::pipeline {
namespace {

// Candidates are scored a batch at a time (16 here, fewer than the draws needed) on
// `jobs` threads: the files kept, their scores and the summary are the same for 1 and 2.
TEST(GenerateJobs, SameFilesForAnyJobs) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("dvp-generate-jobs-{}", ::getpid());
  fs::remove_all(dir);
  std::vector<std::vector<GeneratedFile>> kept;
  std::vector<GenerateSummary> summaries;
  for (const int jobs : {1, 2}) {
    GenerateOptions o;
    o.count = 10;
    o.seed = 3;
    o.jobs = jobs;
    o.out_dir = dir / fmt::format("j{}", jobs);
    std::vector<GeneratedFile> files;
    summaries.push_back(generate_scenarios(o, [&](const GeneratedFile& f) { files.push_back(f); }));
    kept.push_back(files);
  }
  ASSERT_EQ(kept[0].size(), 10u);
  EXPECT_GT(summaries[0].skipped, 0u);
  for (std::size_t j = 1; j < kept.size(); ++j) {
    EXPECT_EQ(summaries[j].candidates, summaries[0].candidates);
    EXPECT_EQ(summaries[j].skipped, summaries[0].skipped);
    ASSERT_EQ(kept[j].size(), kept[0].size());
    for (std::size_t k = 0; k < kept[0].size(); ++k) {
      EXPECT_EQ(kept[j][k].index, kept[0][k].index);
      EXPECT_EQ(kept[j][k].score, kept[0][k].score);
      EXPECT_EQ(kept[j][k].toml_text, kept[0][k].toml_text);
      EXPECT_EQ(read_text(kept[j][k].file), kept[0][k].toml_text);
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dvp::pipeline
