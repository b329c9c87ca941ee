// `dvp generate` through the real binary: same bytes for the same seed, files `dvp run`
// accepts, what it prints, and one-line errors with exit code 2.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "dvp_run.hpp"

namespace fs = std::filesystem;

namespace {

using Result = dvp::test::DvpRun;
Result run(const std::string& args) { return dvp::test::run_dvp(args); }

std::map<std::string, std::string> files_in(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    out[e.path().filename().string()].assign(std::istreambuf_iterator<char>(in),
                                             std::istreambuf_iterator<char>());
  }
  return out;
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

class CliGenerate : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           fmt::format("dvp-cli-gen-{}-{}", ::getpid(),
                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CliGenerate, SameSeedSameBytesAndRunAcceptsThem) {
  const fs::path a = dir_ / "a" / "nested", b = dir_ / "b";
  const Result ra =
      run(fmt::format("generate --count 10 --seed 11 -o '{}' --keep-trivial", a.string()));
  ASSERT_EQ(ra.code, 0) << ra.err;
  const Result rb =
      run(fmt::format("generate --count 10 --seed 11 -o '{}' --keep-trivial", b.string()));
  ASSERT_EQ(rb.code, 0) << rb.err;
  const auto fa = files_in(a);
  ASSERT_EQ(fa.size(), 10u);
  EXPECT_EQ(fa, files_in(b));
  EXPECT_TRUE(fa.count("gen_11_00000.toml"));
  EXPECT_TRUE(fa.count("gen_11_00009.toml"));
  EXPECT_EQ(lines(ra.out), 11) << ra.out;  // one per file, then the summary
  EXPECT_NE(ra.out.find((a / "gen_11_00000.toml").string() + " (not simulated)\n"),
            std::string::npos)
      << ra.out;
  EXPECT_NE(ra.out.find("10 scenarios written, trivial ones kept (seed 11)\n"), std::string::npos)
      << ra.out;
  const Result r = run(fmt::format("run '{}' -o '{}'", (a / "gen_11_00003.toml").string(),
                                   (dir_ / "run.json").string()));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "run.json"));
}

TEST_F(CliGenerate, PrintsEachFileWithItsScoreAndTheSkippedCount) {
  const Result r = run(fmt::format("generate --count 2 --seed 3 -o '{}'", dir_.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(files_in(dir_).size(), 2u);
  EXPECT_EQ(lines(r.out), 3) << r.out;
  EXPECT_NE(r.out.find(" score "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 scenarios written, "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" candidates skipped as trivial (score under 0.5; seed 3)\n"),
            std::string::npos)
      << r.out;
}

TEST_F(CliGenerate, BadInputIsOneLineExit2AndWritesNothing) {
  fs::create_directories(dir_);
  std::ofstream(dir_ / "file") << "x";
  const std::string out = (dir_ / "out").string();
  for (const auto& [args, expected] : std::initializer_list<std::pair<std::string, std::string>>{
           {fmt::format("generate --count 0 -o '{}'", out),
            "dvp: --count: expected a whole number in 1..100000, got 0\n"},
           {fmt::format("generate --count 100001 -o '{}'", out),
            "dvp: --count: expected a whole number in 1..100000, got 100001\n"},
           {fmt::format("generate --count ten -o '{}'", out),
            "dvp: --count: expected a whole number in 1..100000, got ten\n"},
           {fmt::format("generate --seed -1 -o '{}'", out),
            "dvp: --seed: expected a whole number >= 0, got -1\n"},
           {fmt::format("generate --count 1 -o '{}'", (dir_ / "file").string()),
            fmt::format("dvp: {}: cannot write scenarios: exists and is not a folder\n",
                        (dir_ / "file").string())},
       }) {
    const Result r = run(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(r.err, expected) << args;
    EXPECT_EQ(r.out, "") << args;
  }
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
