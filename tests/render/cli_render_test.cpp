// `dvp render` from the outside: exit codes, one error line, no file left on bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "dvp/record/record.hpp"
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
    record::write_run(testing::two_mev_run(4), dir_ / "run.json");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs dvp with `args` (after environment assignments `env`); returns the exit code,
  // stdout in out_ and stderr in err_.
  int dvp(const std::string& args, const std::string& env = "") {
    const std::string cmd = env + " " + std::string(DVP_CLI) + " " + args + " >" +
                            (dir_ / "out.txt").string() + " 2>" + (dir_ / "err.txt").string();
    const int status = std::system(cmd.c_str());
    out_ = slurp("out.txt");
    err_ = slurp("err.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string slurp(const std::string& name) const {
    std::ifstream in(dir_ / name);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  std::string p(const std::string& name) const { return (dir_ / name).string(); }
  int files() const {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir_))
      n += e.path().filename() != "run.json" && e.path().filename() != "err.txt" &&
           e.path().filename() != "out.txt";
    return n;
  }

  fs::path dir_;
  std::string out_, err_;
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

// Cairo, Mesa (with libLLVM) and the codec stack are plugins: `dvp --help` loads none of
// them, a Cairo frame loads Cairo only, a GL frame its provider only (the dynamic loader
// lists every object it opens).
TEST_F(CliRender, OnlyACommandThatDrawsLoadsItsBackend) {
  const auto loaded = [](const std::string& log, const std::string& lib) {
    return log.find(lib) != std::string::npos;
  };
  ASSERT_EQ(dvp("--help", "LD_DEBUG=files"), 0);
  for (const std::string lib : {"libdvp_cairo", "libcairo", "libX11", "libdvp_gl_", "libLLVM",
                                "libOSMesa", "libEGL", "libavcodec", "libx264", "libdvp_video"}) {
    EXPECT_FALSE(loaded(err_, lib)) << "dvp --help loads " << lib;
  }
  ASSERT_EQ(dvp("render " + p("run.json") + " --step 1 -o " + p("a.png"), "LD_DEBUG=files"), 0)
      << err_;
  EXPECT_TRUE(loaded(err_, "libdvp_cairo"));
  EXPECT_FALSE(loaded(err_, "libdvp_gl_"));
  EXPECT_FALSE(loaded(err_, "libavcodec"));
  ASSERT_EQ(
      dvp("render " + p("run.json") + " --step 1 --backend gl --size 320x120 -o " + p("b.png"),
          "LD_DEBUG=files"),
      0);
  EXPECT_TRUE(loaded(err_, "libdvp_gl_"));
  EXPECT_FALSE(loaded(err_, "libcairo"));
  EXPECT_FALSE(loaded(err_, "libavcodec"));
}

// `dvp render --backend gl` says which provider drew the frame; DVP_GL_PROVIDER picks
// one, and an unknown name is one line and exit 2 with no file.
TEST_F(CliRender, GlFrameNamesItsProvider) {
  const fs::path plugins = fs::path(DVP_CLI).parent_path();
  if (!fs::exists(plugins / "libdvp_gl_egl.so") || !fs::exists(plugins / "libdvp_gl_osmesa.so"))
    GTEST_SKIP() << "this build has one GL provider";
  ASSERT_EQ(
      dvp("render " + p("run.json") + " --step 1 --backend gl --size 320x120 -o " + p("egl.png"),
          "DVP_GL_PROVIDER=egl"),
      0)
      << err_;
  EXPECT_NE(out_.find("drawn by EGL surfaceless: llvmpipe"), std::string::npos) << out_;
  ASSERT_EQ(
      dvp("render " + p("run.json") + " --step 1 --backend gl --size 320x120 -o " + p("osmesa.png"),
          "DVP_GL_PROVIDER=osmesa"),
      0)
      << err_;
  EXPECT_NE(out_.find("drawn by OSMesa: llvmpipe"), std::string::npos) << out_;
  EXPECT_EQ(slurp("egl.png"), slurp("osmesa.png"));  // the same llvmpipe draws both
  EXPECT_EQ(dvp("render " + p("run.json") + " --step 1 --backend gl -o " + p("bad.png"),
                "DVP_GL_PROVIDER=vulkan"),
            2);
  EXPECT_EQ(std::count(err_.begin(), err_.end(), '\n'), 1) << err_;
  EXPECT_NE(err_.find("DVP_GL_PROVIDER: unknown GL provider 'vulkan'"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(dir_ / "bad.png"));
}

}  // namespace
}  // namespace dvp::render
