// Replays tests/fuzz_regressions/<target>/* (inputs the fuzz targets of fuzz/ once found
// to crash, or that pin an edge case) through the same calls as the fuzz targets, in
// the normal build: each must end in dvp::InputError or load fine. Any other exception
// fails the test; a crash fails the test executable.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

#include "fuzz_inputs.hpp"

namespace dvp::fuzz {
// Names the target in test output ("run_json", not "16-byte object <...>").
void PrintTo(const Target& target, std::ostream* os) { *os << target.name; }
}  // namespace dvp::fuzz

namespace {

namespace fs = std::filesystem;

const fs::path kRegressions = fs::path(DVP_SOURCE_DIR) / "tests" / "fuzz_regressions";

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file()) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(FuzzRegressions, EveryFolderNamesAFuzzTarget) {
  for (const auto& e : fs::directory_iterator(kRegressions)) {
    if (!e.is_directory()) continue;
    const auto name = e.path().filename().string();
    EXPECT_TRUE(std::any_of(std::begin(dvp::fuzz::kTargets), std::end(dvp::fuzz::kTargets),
                            [&](const auto& t) { return name == t.name; }))
        << e.path() << " is not a fuzz target (fuzz/fuzz_inputs.hpp lists them)";
  }
}

class FuzzRegression : public ::testing::TestWithParam<dvp::fuzz::Target> {};

TEST_P(FuzzRegression, EveryInputLoadsOrIsAnInputError) {
  const auto& target = GetParam();
  for (const auto& file : files_in(kRegressions / target.name)) {
    SCOPED_TRACE(file.string());
    const std::string bytes = read_bytes(file);
    EXPECT_NO_THROW(target.run(bytes));
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzRegression, ::testing::ValuesIn(dvp::fuzz::kTargets),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
