// A copied checkout is checked against its own scenarios and baselines, with no flag:
// `dvp golden check` run inside a copy whose Fig. 1 has a vehicle moved fails there,
// and says which tree it used (issue 12).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Result {
  int code = -1;
  std::string out;
};

// Runs dvp in `dir`; stdout and stderr together.
Result dvp_in(const fs::path& dir, const std::string& args) {
  const fs::path out = dir / "dvp-output.txt";
  const std::string cmd = fmt::format("cd '{}' && '{}' {} >'{}' 2>&1", dir.string(), DVP_BINARY, args, out.string());
  const int status = std::system(cmd.c_str());
  std::ifstream in(out);
  std::stringstream s;
  s << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, s.str()};
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CliTree, GoldenCheckInACopiedCheckoutUsesTheCopy) {
  const fs::path copy = fs::temp_directory_path() / fmt::format("dvp-copied-checkout-{}", ::getpid());
  fs::remove_all(copy);
  fs::create_directories(copy / ".git");
  fs::copy(fs::path(DVP_SOURCE_DIR) / "scenarios", copy / "scenarios", fs::copy_options::recursive);
  fs::copy(fs::path(DVP_SOURCE_DIR) / "golden", copy / "golden", fs::copy_options::recursive);
  fs::create_directories(copy / "work");

  // Unchanged, the copy passes its own baselines.
  const Result same = dvp_in(copy / "work", "golden check cairo/fig1_two_mevs");
  EXPECT_EQ(same.code, 0) << same.out;
  EXPECT_NE(same.out.find(fmt::format("tree {} (found from the current folder)", copy.string())), std::string::npos)
      << same.out;

  // M2 starts half a lane higher: every frame of Fig. 1 moves.
  const fs::path fig1 = copy / "scenarios" / "fig1_two_mevs.toml";
  std::string text = read(fig1);
  const auto at = text.find("lane = 1");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 8, "y = 4.5");
  std::ofstream(fig1) << text;
  const Result moved = dvp_in(copy / "work", "golden check cairo/fig1_two_mevs");
  EXPECT_EQ(moved.code, 1) << moved.out;
  EXPECT_NE(moved.out.find("FAIL"), std::string::npos) << moved.out;
  EXPECT_NE(moved.out.find(fmt::format("tree {}", copy.string())), std::string::npos) << moved.out;
  fs::remove_all(copy);
}

}  // namespace
