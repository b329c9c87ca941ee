// A copied checkout is checked against its own scenarios and baselines, with no flag:
// `dvp golden check` run inside a copy whose Fig. 1 has a vehicle moved fails there,
// and says which tree it used; its --junit and --summary-md outputs for CI.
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
  const std::string cmd =
      fmt::format("cd '{}' && '{}' {} >'{}' 2>&1", dir.string(), DVP_BINARY, args, out.string());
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
  const fs::path copy =
      fs::temp_directory_path() / fmt::format("dvp-copied-checkout-{}", ::getpid());
  fs::remove_all(copy);
  fs::create_directories(copy / ".git");
  fs::copy(fs::path(DVP_SOURCE_DIR) / "scenarios", copy / "scenarios", fs::copy_options::recursive);
  fs::copy(fs::path(DVP_SOURCE_DIR) / "golden", copy / "golden", fs::copy_options::recursive);
  fs::create_directories(copy / "work");

  // Unchanged, the copy passes its own baselines.
  const Result same = dvp_in(
      copy / "work", "golden check cairo/fig1_two_mevs --junit pass.xml --summary-md pass.md");
  EXPECT_EQ(same.code, 0) << same.out;
  EXPECT_NE(read(copy / "work" / "pass.md").find("### Golden images: all passed"),
            std::string::npos);
  EXPECT_NE(same.out.find(fmt::format("tree {} (found from the current folder)", copy.string())),
            std::string::npos)
      << same.out;

  // M2 starts half a lane higher: every frame of Fig. 1 moves.
  const fs::path fig1 = copy / "scenarios" / "fig1_two_mevs.toml";
  std::string text = read(fig1);
  const auto at = text.find("lane = 1");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 8, "y = 4.5");
  std::ofstream(fig1) << text;
  // The CI outputs of the failing check: JUnit failures naming the images (valid against
  // the common schema) and a Markdown table with the diffs inline (they sit below it).
  const Result moved = dvp_in(
      copy / "work",
      "golden check cairo/fig1_two_mevs -o out --junit out/junit.xml --summary-md out/summary.md");
  EXPECT_EQ(moved.code, 1) << moved.out;
  const std::string junit = read(copy / "work" / "out" / "junit.xml");
  EXPECT_NE(junit.find("<failure message="), std::string::npos) << junit;
  EXPECT_NE(junit.find("diff: out/"), std::string::npos) << junit;
  const std::string md = read(copy / "work" / "out" / "summary.md");
  EXPECT_NE(md.find("### Golden images: FAILED"), std::string::npos) << md;
  EXPECT_NE(md.find("| FAIL |"), std::string::npos) << md;
  EXPECT_NE(md.find("<img src=\""), std::string::npos) << md;
  for (const fs::path& xml : {copy / "work" / "pass.xml", copy / "work" / "out" / "junit.xml"}) {
    const std::string cmd =
        fmt::format("xmllint --noout --schema '{}' '{}'", DVP_JUNIT_XSD, xml.string());
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  EXPECT_NE(moved.out.find("FAIL"), std::string::npos) << moved.out;
  EXPECT_NE(moved.out.find(fmt::format("tree {}", copy.string())), std::string::npos) << moved.out;
  fs::remove_all(copy);
}

}  // namespace
