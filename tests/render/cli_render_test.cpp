// `dvp render` from the outside: exit codes, one error line, no file left on bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "dvp/sim/record.hpp"
#include "test_runs.hpp"

#ifndef DVP_CLI
#error "tests/render/CMakeLists.txt defines DVP_CLI"
#endif

namespace dvp::render {
namespace {

namespace fs = std::filesystem;

class CliRender : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dvp_cli_render_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    sim::write_run(testing::two_mev_run(4), dir_ / "run.json");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs dvp with `args`; returns the exit code, stderr in err_.
  int dvp(const std::string& args) {
    const std::string cmd = std::string(DVP_CLI) + " " + args + " 2>" + (dir_ / "err.txt").string();
    const int status = std::system(cmd.c_str());
    std::ifstream in(dir_ / "err.txt");
    err_.assign(std::istreambuf_iterator<char>(in), {});
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string p(const std::string& name) const { return (dir_ / name).string(); }
  int files() const {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir_))
      n += e.path().filename() != "run.json" && e.path().filename() != "err.txt";
    return n;
  }

  fs::path dir_;
  std::string err_;
};

TEST_F(CliRender, WritesPngSvgAndPdfWithEitherBackend) {
  EXPECT_EQ(dvp("render " + p("run.json") + " --step 2 -o " + p("a.png")), 0) << err_;
  EXPECT_EQ(
      dvp("render " + p("run.json") + " --step 2 --backend gl --size 800x300 -o " + p("b.png")), 0)
      << err_;
  EXPECT_EQ(dvp("render " + p("run.json") + " --step 3 --view 0,30,-1,8.5 -o " + p("c.svg")), 0)
      << err_;
  EXPECT_EQ(dvp("render " + p("run.json") + " --step 0 -o " + p("d.pdf")), 0) << err_;
  EXPECT_EQ(files(), 4);
  for (const char* f : {"a.png", "b.png", "c.svg", "d.pdf"})
    EXPECT_GT(fs::file_size(dir_ / f), 1000u) << f;
}

TEST_F(CliRender, BadInputExitsTwoWithOneLineAndWritesNothing) {
  std::ofstream(dir_ / "wrong_schema.json") << R"({"schema": "something.else/9"})";
  std::ofstream(dir_ / "garbage.json") << "not json";
  const std::string out = " -o " + p("out.png");
  const std::string cases[] = {
      "render " + p("missing.json") + " --step 0" + out,
      "render " + p("wrong_schema.json") + " --step 0" + out,
      "render " + p("garbage.json") + " --step 0" + out,
      "render " + p("run.json") + " --step 4" + out,  // steps 0..3
      "render " + p("run.json") + " --step -1" + out,
      "render " + p("run.json") + " --step 0 --backend vulkan" + out,
      "render " + p("run.json") + " --step 0 -o " + p("out.jpg"),
      "render " + p("run.json") + " --step 0 --backend gl -o " + p("out.svg"),
      "render " + p("run.json") + " --step 0 --size 0x10" + out,
      "render " + p("run.json") + " --step 0 --view 5,1,0,7" + out,
      // Once a Cairo "invalid value for a dash setting" (exit 1): outside the view limits.
      "render " + p("run.json") + " --step 0 --view -1e308,1e308,0,5" + out,
  };
  for (const auto& c : cases) {
    EXPECT_EQ(dvp(c), 2) << c;
    EXPECT_EQ(std::count(err_.begin(), err_.end(), '\n'), 1) << c << "\n" << err_;
    EXPECT_EQ(err_.rfind("dvp: ", 0), 0u) << err_;
  }
  fs::remove(dir_ / "wrong_schema.json");
  fs::remove(dir_ / "garbage.json");
  EXPECT_EQ(files(), 0);
}

TEST_F(CliRender, FiguresWritesPdfSvgAndPngForFig1) {
  const std::string out = p("figs");
  ASSERT_EQ(dvp("figures --only 1 -o " + out), 0) << err_;
  for (const char* f : {"fig1.pdf", "fig1.svg", "fig1.png"}) {
    ASSERT_TRUE(fs::exists(fs::path(out) / f)) << f;
    EXPECT_GT(fs::file_size(fs::path(out) / f), 5000u) << f;
  }
  std::ifstream pdf(fs::path(out) / "fig1.pdf", std::ios::binary);
  std::string head(5, '\0');
  pdf.read(head.data(), 5);
  EXPECT_EQ(head, "%PDF-");
  EXPECT_FALSE(fs::exists(fs::path(out) / "fig2.pdf"));
  EXPECT_EQ(dvp("figures --only 9 -o " + out), 2);
  EXPECT_EQ(dvp("figures --only 1 --scenarios " + p("no_such_dir") + " -o " + p("figs2")), 2);
  EXPECT_FALSE(fs::exists(fs::path(p("figs2")) / "fig1.pdf"));
}

}  // namespace
}  // namespace dvp::render
