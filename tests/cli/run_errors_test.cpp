// `dvp run` end to end: bad input is one line on stderr naming the file, exit code 2,
// and no output file; good input writes a record identical for 1 and 2 threads.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string err;
};

Result dvp(const std::string& args) {
  // Per process and test: checkouts tested side by side share the temporary folder.
  const fs::path err = fs::temp_directory_path() /
                       ("dvp_cli_stderr_" + std::to_string(::getpid()) + "_" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt");
  const int status =
      std::system((std::string(DVP_BINARY) + " " + args + " >/dev/null 2>" + err.string()).c_str());
  std::ifstream in(err);
  std::stringstream s;
  s << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, s.str()};
}

fs::path scratch_dir() {
  const auto d =
      fs::temp_directory_path() / ("dvp_cli_" + std::to_string(::getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(CliRun, MissingScenario) {
  const auto d = scratch_dir();
  const auto r = dvp("run " + (d / "nope.toml").string() + " -o " + (d / "run.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("nope.toml"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "run.json"));
}

// A FIFO would block the read until a writer came and /dev/zero never ends; a file past
// the input limit is refused by its size, before a byte is read.
TEST(CliRun, NonRegularAndOversizedInputsAreRefusedAtOnce) {
  const auto d = scratch_dir();
  ASSERT_EQ(::mkfifo((d / "pipe.toml").c_str(), 0600), 0);
  for (const std::string& in : {(d / "pipe.toml").string(), std::string("/dev/zero")}) {
    const auto r = dvp("run " + in + " -o " + (d / "run.json").string());
    EXPECT_EQ(r.code, 2) << in;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(in + ": is not a regular file, expected a "), std::string::npos) << r.err;
  }
  { std::ofstream(d / "huge.json"); }
  fs::resize_file(d / "huge.json", (std::uintmax_t{1} << 30) + 1);  // sparse: no disk used
  const auto r =
      dvp("render " + (d / "huge.json").string() + " --step 0 -o " + (d / "a.png").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is larger than 1073741824 bytes"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "a.png"));
  { std::ofstream(d / "huge.toml"); }
  // A TOML input is parsed into a tree of about 40 bytes per byte: it may be 16 MiB.
  fs::resize_file(d / "huge.toml", (std::uintmax_t{16} << 20) + 1);
  for (const std::string& args : {"run " + (d / "huge.toml").string(),
                                  "run " DVP_SOURCE_DIR "/scenarios/fig1_two_mevs.toml --weights " +
                                      (d / "huge.toml").string()}) {
    const auto t = dvp(args + " -o " + (d / "run.json").string());
    EXPECT_EQ(t.code, 2) << args;
    EXPECT_EQ(lines(t.err), 1) << t.err;
    EXPECT_NE(t.err.find(" is larger than 16777216 bytes"), std::string::npos) << t.err;
  }
  EXPECT_FALSE(fs::exists(d / "run.json"));
}

// The same for every other kind of input: a run record, a weight file, a golden
// manifest, and a PNG (which was read to its end, so a FIFO blocked and /dev/zero never
// ended).
TEST(CliRun, EveryKindOfInputRefusesAFifo) {
  const auto d = scratch_dir();
  ASSERT_EQ(::mkfifo((d / "pipe").c_str(), 0600), 0);
  const std::string pipe = (d / "pipe").string(),
                    png = DVP_SOURCE_DIR "/golden/baselines/cairo/fig1_two_mevs/step-0000.png";
  for (const auto& [args, what] : std::initializer_list<std::pair<std::string, std::string>>{
           {"render " + pipe + " --step 0 -o " + (d / "a.png").string(), "run record"},
           {"run " DVP_SOURCE_DIR "/scenarios/fig1_two_mevs.toml --weights " + pipe + " -o " +
                (d / "r.json").string(),
            "weight file"},
           {"golden check --manifest " + pipe, "golden manifest"},
           {"golden diff " + pipe + " " + png, "PNG file"},
           {"golden diff " + png + " /dev/zero", "PNG file"}}) {
    const auto r = dvp(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(": is not a regular file, expected a " + what), std::string::npos)
        << args << ": " << r.err;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator{}),
            1);  // only the FIFO
}

// A run record of 64 MiB whose steps are empty objects: read as a whole tree it took 27
// times its size (2.8 GB for 100 MB) before the first step was found wrong; read a step
// at a time it stays near its size, so under a 700 MB address-space limit it is one line
// and exit 2, not an abort.
TEST(CliRun, ARecordOfManyEmptyStepsIsRefusedInBoundedMemory) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP()
      << "AddressSanitizer reserves far more address space than the ulimit -v this test sets";
#endif
  const auto d = scratch_dir();
  ASSERT_EQ(dvp("run " DVP_SOURCE_DIR "/tests/reports/data/browser_xss.toml -o " +
                (d / "small.json").string())
                .code,
            0);
  std::ifstream in(d / "small.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("\"steps\": [");
  ASSERT_NE(at, std::string::npos);
  {
    std::ofstream out(d / "empty.json", std::ios::binary);
    out << text.substr(0, at) << "\"steps\": [";
    const std::string chunk = [] {
      std::string c;
      for (int i = 0; i < 4096; ++i) c += "{},";
      return c;
    }();
    for (int i = 0; i < (64 << 20) / static_cast<int>(chunk.size()); ++i) out << chunk;
    out << "{}]}";
  }
  const fs::path err = d / "err.txt";
  const int status = std::system(("ulimit -v 700000; exec " + std::string(DVP_BINARY) + " export " +
                                  (d / "empty.json").string() + " -o " + (d / "out.csv").string() +
                                  " 2>" + err.string())
                                     .c_str());
  std::ifstream e(err);
  std::stringstream message;
  message << e.rdbuf();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << status << ": " << message.str();
  EXPECT_EQ(message.str(),
            "dvp: " + (d / "empty.json").string() + ": /steps/0: missing field 'step'\n");
  EXPECT_FALSE(fs::exists(d / "out.csv"));
  fs::remove_all(d);
}

// The work limit counts what the planner does: Fig. 4 with a planner set to search far
// longer (43 s against 0.2 s before, for the same load-time estimate) stops once its cost
// evaluations pass --max-work, one line, exit 2, no record.
TEST(CliRun, APlannerPastTheWorkLimitStopsTheRun) {
  const auto d = scratch_dir();
  const auto r = dvp("run " DVP_SOURCE_DIR
                     "/scenarios/fig4_five_mevs.toml --set planner.max_evaluations=100000 "
                     "--set planner.tolerance=1e-6 --set planner.shrink=0.99 --set planner.grow=10 "
                     "--max-work 2e5 -o " +
                     (d / "run.json").string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_EQ(
      r.err.rfind("dvp: fig4_five_mevs: the planner passed the work limit of 2e+05 units at step ",
                  0),
      0u)
      << r.err;
  EXPECT_FALSE(fs::exists(d / "run.json"));
}

TEST(CliRun, MalformedScenarioLeavesNothingBehind) {
  const auto d = scratch_dir();
  std::ofstream(d / "bad.toml") << "name = \"bad\"\nduration_s = nan\n[road]\nlanes = 3\n";
  const auto r = dvp("run " + (d / "bad.toml").string() + " -o " + (d / "run.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("bad.toml:2:"), std::string::npos) << r.err;
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator{}),
            1);  // only bad.toml
}

TEST(CliRun, UnwritableOutput) {
  const auto d = scratch_dir();
  const auto r = dvp("run " DVP_SOURCE_DIR "/scenarios/fig1_two_mevs.toml -o " +
                     (d / "missing" / "run.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
}

TEST(CliRun, ThreadCountDoesNotChangeTheRecord) {
  const auto d = scratch_dir();
  const std::string sc = DVP_SOURCE_DIR "/scenarios/fig4_five_mevs.toml";
  ASSERT_EQ(dvp("run " + sc + " -o " + (d / "a.json").string() + " --threads 1").code, 0);
  ASSERT_EQ(dvp("run " + sc + " -o " + (d / "b.json").string() + " --threads 2").code, 0);
  auto read = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  const auto a = read(d / "a.json");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, read(d / "b.json"));
}

}  // namespace
