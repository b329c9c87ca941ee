// `dvp sweep` through the real binary, on a tiny spec (two short use-cases, one
// generated scenario, two variants): the same results.csv for --jobs 1 and 2, --resume
// redoes nothing, and shards merged give the unsharded sweep.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "dvp_run.hpp"

namespace fs = std::filesystem;

namespace {

using Result = dvp::test::DvpRun;
Result run(const std::string& args) { return dvp::test::run_dvp(args); }

std::string read(const fs::path& file) { return dvp::test::read_file(file); }

// results.csv without its last column (wall_s).
std::string without_wall(const std::string& csv) { return dvp::test::without_last_column(csv); }

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

class CliSweep : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           fmt::format("dvp-cli-sweep-{}-{}", ::getpid(),
                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const std::string scenarios = (fs::path(DVP_SOURCE_DIR) / "scenarios").string();
    std::ofstream(dir_ / "tiny.toml") << fmt::format(
        "name = \"tiny\"\n"
        "scenarios = [\"{0}/fig1_two_mevs.toml\", \"{0}/fig5_race_symmetric*.toml\"]\n"
        "[generate]\ncount = 1\nseed = 1\n"
        "[variants.dvp]\nduration_s = 1\n"
        "[variants.non_cooperative]\n\"vehicles.*.mode\" = \"non_cooperative\"\nduration_s = 1\n",
        scenarios);
    spec_ = (dir_ / "tiny.toml").string();
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string spec_;
};

constexpr int kRuns = 8;  // (3 files + 1 generated) x 2 variants

TEST_F(CliSweep, SameResultsForAnyJobsAndResumeRedoesNothing) {
  const fs::path a = dir_ / "a", b = dir_ / "b";
  const Result ra = run(fmt::format("sweep '{}' -o '{}' --jobs 1 --worst 2", spec_, a.string()));
  ASSERT_EQ(ra.code, 0) << ra.err;
  const Result rb = run(fmt::format("sweep '{}' -o '{}' --jobs 2 --worst 0", spec_, b.string()));
  ASSERT_EQ(rb.code, 0) << rb.err;
  const std::string csv = read(a / "results.csv");
  EXPECT_EQ(count(csv, "\n"), kRuns + 1) << csv;
  EXPECT_EQ(without_wall(csv), without_wall(read(b / "results.csv")));
  EXPECT_EQ(read(a / "summary.json"), read(b / "summary.json"));
  EXPECT_EQ(count(ra.err, "sweep: run ["), kRuns) << ra.err;
  EXPECT_NE(ra.err.find(fmt::format("sweep: run [{0}/{0}] ", kRuns)), std::string::npos) << ra.err;
  EXPECT_NE(csv.find("\nfig1_two_mevs,dvp,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\ngen_1_"), std::string::npos) << csv;
  // The page: its two plots beside it, and the two worst runs linked to their
  // use-case pages (video, run.json) drawn through the report pipeline.
  const std::string page = read(a / "index.html");
  EXPECT_NE(page.find("The 2 worst runs by score"), std::string::npos);
  EXPECT_NE(read(a / "collision_rate.svg").find("<svg"), std::string::npos);
  EXPECT_NE(read(a / "halting_cost.svg").find("<svg"), std::string::npos);
  // Each linked twice: in the worst runs and in the table of all runs.
  EXPECT_EQ(count(page, "<a href=\"run-"), 4) << page;
  EXPECT_EQ(count(page, ".html\">"), 4) << page;
  int pages = 0;
  for (const auto& e : fs::directory_iterator(a)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("run-", 0) != 0 || e.path().extension() != ".html") continue;
    ++pages;
    EXPECT_NE(page.find("href=\"" + n + "\""), std::string::npos) << n;
    EXPECT_TRUE(fs::is_regular_file(a / e.path().stem() / "video.mp4")) << n;
    EXPECT_TRUE(fs::is_regular_file(a / e.path().stem() / "run.json")) << n;
  }
  EXPECT_EQ(pages, 2);
  EXPECT_NE(ra.err.find("sweep: page [2/2] "), std::string::npos) << ra.err;
  EXPECT_NE(ra.out.find("dvp: MEV collision rate "), std::string::npos) << ra.out;

  // A resumed sweep on a complete folder runs nothing and writes the same table.
  const auto mtime = fs::last_write_time(a / "runs" / "0.json");
  const Result rr =
      run(fmt::format("sweep '{}' -o '{}' --jobs 2 --resume --worst 0", spec_, a.string()));
  ASSERT_EQ(rr.code, 0) << rr.err;
  EXPECT_EQ(count(rr.err, "sweep: run ["), 0) << rr.err;
  EXPECT_NE(rr.err.find(fmt::format("{0} of {0} runs already done", kRuns)), std::string::npos)
      << rr.err;
  EXPECT_EQ(read(a / "results.csv"), csv);
  EXPECT_EQ(fs::last_write_time(a / "runs" / "0.json"), mtime);

  // Two runs lost: only those are redone.
  fs::remove(a / "runs" / "3.json");
  fs::remove(a / "runs" / "6.json");
  const Result rp = run(fmt::format("sweep '{}' -o '{}' --resume --worst 0", spec_, a.string()));
  ASSERT_EQ(rp.code, 0) << rp.err;
  EXPECT_EQ(count(rp.err, "sweep: run ["), 2) << rp.err;
  EXPECT_EQ(without_wall(read(a / "results.csv")), without_wall(csv));
}

TEST_F(CliSweep, ShardsMergeIntoTheWholeSweep) {
  const fs::path whole = dir_ / "whole", s0 = dir_ / "s0", s1 = dir_ / "s1", s2 = dir_ / "s2",
                 merged = dir_ / "m";
  ASSERT_EQ(run(fmt::format("sweep '{}' -o '{}' --worst 0", spec_, whole.string())).code, 0);
  // The first shard resumes from a copy of the whole sweep: it runs nothing and keeps only its
  // runs.
  fs::copy(whole, s0, fs::copy_options::recursive);
  const Result r0 =
      run(fmt::format("sweep '{}' -o '{}' --shard 1/3 --resume --worst 0", spec_, s0.string()));
  ASSERT_EQ(r0.code, 0) << r0.err;
  EXPECT_EQ(count(r0.err, "sweep: run ["), 0) << r0.err;
  for (int i = 1; i < 3; ++i) {
    const Result r = run(fmt::format("sweep '{}' -o '{}' --shard {}/3 --worst 0", spec_,
                                     (dir_ / fmt::format("s{}", i)).string(), i + 1));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(count(r.err, "sweep: run ["), i == 1 ? 3 : 2) << r.err;
  }
  EXPECT_EQ(count(read(s0 / "results.csv"), "\n"), 1 + 3);  // runs 0, 3, 6
  EXPECT_EQ(std::distance(fs::directory_iterator(s0 / "runs"), fs::directory_iterator()), 3);
  const Result missing = run(fmt::format("sweep merge '{}' '{}' -o '{}' --worst 0", s0.string(),
                                         s1.string(), merged.string()));
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("run 2 ("), std::string::npos) << missing.err;
  const Result m = run(fmt::format("sweep merge '{}' '{}' '{}' -o '{}' --worst 1", s0.string(),
                                   s1.string(), s2.string(), merged.string()));
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_EQ(without_wall(read(merged / "results.csv")), without_wall(read(whole / "results.csv")));
  EXPECT_EQ(read(merged / "summary.json"), read(whole / "summary.json"));
  // The merged folder draws the worst run from its copy of the generated scenario.
  EXPECT_TRUE(fs::is_regular_file(merged / "scenarios" / "gen_1_00001.toml"));
  EXPECT_EQ(count(read(merged / "index.html"), "<a href=\"run-"),
            2);  // in the worst runs and in all runs
  // Other weights than the shards had would draw a page that contradicts the table.
  const Result other =
      run(fmt::format("sweep merge '{}' '{}' '{}' -o '{}' --worst 1 --set duration_s=2",
                      s0.string(), s1.string(), s2.string(), merged.string()));
  EXPECT_EQ(other.code, 2);
  EXPECT_EQ(
      other.err,
      "dvp: --set: not taken by sweep merge: each run's overrides are in its shard's run file\n");

  // A crafted manifest whose generated scenario points outside the folder is refused.
  std::string manifest = read(s0 / "sweep.json");
  const std::string from = "\"generated\": \"scenarios/gen_1_00001.toml\"";
  ASSERT_NE(manifest.find(from), std::string::npos) << manifest;
  manifest.replace(manifest.find(from), from.size(), "\"generated\": \"../../gen_1_00001.toml\"");
  std::ofstream(s0 / "sweep.json") << manifest;
  const Result crafted =
      run(fmt::format("sweep merge '{}' -o '{}' --worst 0", s0.string(), (dir_ / "c").string()));
  EXPECT_EQ(crafted.code, 2);
  EXPECT_EQ(crafted.err, fmt::format("dvp: {}: not a sweep manifest (written by dvp sweep)\n",
                                     (s0 / "sweep.json").string()));
}

// `mpirun -np 2 dvp sweep` on loopback: the same table as one process, written by rank 0.
TEST_F(CliSweep, MpiRanksGiveTheSameResults) {
#ifndef DVP_MPIRUN
  GTEST_SKIP() << "built without OpenMPI (scripts/install-deps.sh installs libopenmpi-dev)";
#else
  const std::string mpirun = dvp::test::mpirun_two_ranks();
  const fs::path one = dir_ / "one", two = dir_ / "two";
  ASSERT_EQ(run(fmt::format("sweep '{}' -o '{}' --jobs 1 --worst 0", spec_, one.string())).code, 0);
  const Result r = dvp::test::run_command(
      fmt::format("{} sweep '{}' -o '{}' --jobs 1 --worst 1", mpirun, spec_, two.string()));
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_EQ(without_wall(read(two / "results.csv")), without_wall(read(one / "results.csv")));
  EXPECT_EQ(read(two / "summary.json"), read(one / "summary.json"));
  EXPECT_EQ(std::distance(fs::directory_iterator(two / "runs"), fs::directory_iterator()), kRuns);
  EXPECT_EQ(count(r.out, "dvp: MEV collision rate "), 1) << r.out;  // rank 0 alone prints
  // Resumed under mpirun: the ranks run what rank 0 found missing, and only that.
  fs::remove(two / "runs" / "2.json");
  fs::remove(two / "runs" / "5.json");
  const Result resumed = dvp::test::run_command(
      fmt::format("{} sweep '{}' -o '{}' --worst 0 --resume", mpirun, spec_, two.string()));
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(count(resumed.err, "sweep: run ["), 2) << resumed.err;
  EXPECT_EQ(without_wall(read(two / "results.csv")), without_wall(read(one / "results.csv")));
  // A bad override is one line, from rank 0, and the job's exit code is 2.
  std::ofstream(dir_ / "lanes.toml") << fmt::format(
      "scenarios = [\"{}/fig1_two_mevs.toml\"]\n[variants.wide]\n\"road.lanes\" = 99\n",
      (fs::path(DVP_SOURCE_DIR) / "scenarios").string());
  const Result bad = dvp::test::run_command(fmt::format(
      "{} sweep '{}' -o '{}'", mpirun, (dir_ / "lanes.toml").string(), (dir_ / "o").string()));
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_EQ(count(bad.err, "dvp: "), 1) << bad.err;
  EXPECT_NE(bad.err.find("'lanes' must be an integer in 1..16, got 99"), std::string::npos)
      << bad.err;
#endif
}

// A small sweep of its own for the resume checks: one copied scenario, two variants.
class CliSweepResume : public CliSweep {
 protected:
  void SetUp() override {
    CliSweep::SetUp();
    fs::copy_file(fs::path(DVP_SOURCE_DIR) / "scenarios" / "fig1_two_mevs.toml",
                  dir_ / "fig1.toml");
    std::ofstream(dir_ / "small.toml")
        << "scenarios = [\"fig1.toml\"]\n[variants.a]\nduration_s = 0.5\n"
        << "[variants.b]\nduration_s = 0.6\n";
    small_ = (dir_ / "small.toml").string();
    out_ = dir_ / "o";
    ASSERT_EQ(run(fmt::format("sweep '{}' -o '{}' --worst 0", small_, out_.string())).code, 0);
    csv_ = read(out_ / "results.csv");
  }
  Result resume(const std::string& more = "") {
    return run(
        fmt::format("sweep '{}' -o '{}' --worst 0 --resume {}", small_, out_.string(), more));
  }
  std::string small_;
  fs::path out_;
  std::string csv_;
};

// Anything that decides a run (the spec, a scenario file, --weights, --set, --max-work)
// differing from what the folder was swept with: one line naming sweep.json, exit 2, and
// the folder as it was.
TEST_F(CliSweepResume, RefusesOtherInputs) {
  const std::string line = fmt::format(
      "dvp: {}: the sweep ran with another spec, scenario file, --weights, --set, --max-work or "
      "dvp version; use a "
      "fresh folder or drop --resume\n",
      (out_ / "sweep.json").string());
  std::ofstream(dir_ / "w.toml") << "collision_hdv = 1\n";
  const std::string manifest = read(out_ / "sweep.json");
  for (const std::string& more : {fmt::format("--weights '{}'", (dir_ / "w.toml").string()),
                                  std::string("--set seed=7"), std::string("--max-work 1e9")}) {
    const Result r = resume(more);
    EXPECT_EQ(r.code, 2) << more << r.err;
    EXPECT_EQ(r.err, line) << more;
    EXPECT_EQ(read(out_ / "sweep.json"), manifest);
    EXPECT_EQ(read(out_ / "results.csv"), csv_);
  }
  ASSERT_EQ(resume().code, 0);  // the same inputs: fine
  std::ofstream(dir_ / "fig1.toml", std::ios::app) << "# an edit\n";
  Result r = resume();
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, line);
  std::ofstream(small_, std::ios::app) << "# an edit\n";
  r = resume();
  EXPECT_EQ(r.err, line);
  // A folder of an older dvp (no inputs recorded) is refused by its schema.
  std::ofstream(out_ / "sweep.json") << R"({"schema": "dvpsim.sweep/1", "runs": []})";
  r = resume();
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(
      r.err,
      fmt::format("dvp: {}: schema \"dvpsim.sweep/1\", not dvpsim.sweep/2: written by another dvp "
                  "version; use a fresh folder or drop --resume\n",
                  (out_ / "sweep.json").string()));
}

// A run file edited since dvp wrote it is refused by its digest, naming it, by --resume
// and by merge; so is one that is not a run file at all or not a regular file.
TEST_F(CliSweepResume, RefusesAnEditedRunFile) {
  const fs::path file = out_ / "runs" / "1.json";
  const std::string text = read(file);
  const auto at = text.find("\"score\":");
  ASSERT_NE(at, std::string::npos) << text;
  std::string edited = text;
  edited.replace(at, text.find(',', at) - at, "\"score\":-999");
  std::ofstream(file, std::ios::trunc) << edited;
  const std::string line = fmt::format(
      "dvp: {}: does not match its digest (edited since dvp wrote it); delete it to run it again\n",
      file.string());
  Result r = resume();
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, line);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(read(out_ / "results.csv"), csv_);
  r = run(fmt::format("sweep merge '{}' -o '{}' --worst 0", out_.string(), (dir_ / "m").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, line);
  std::ofstream(file, std::ios::trunc) << "{\"score\": 1}\n";
  r = resume();
  EXPECT_EQ(r.err,
            fmt::format(
                "dvp: {}: not a sweep run file (written by dvp sweep); delete it to run it again\n",
                file.string()));
  // Deleted, it is run again.
  fs::remove(file);
  r = resume();
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(count(r.err, "sweep: run ["), 1) << r.err;
  EXPECT_EQ(without_wall(read(out_ / "results.csv")), without_wall(csv_));
  // A FIFO there is refused at once, not waited on.
  fs::remove(file);
  ASSERT_EQ(::mkfifo(file.c_str(), 0644), 0);
  r = resume();
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, fmt::format("dvp: {}: is not a regular file, expected a sweep run file\n",
                               file.string()));
}

// A run file that is a symbolic link stays one: a new sweep writes through it, --resume
// reads through it.
TEST_F(CliSweepResume, ARunFileThatIsALinkStaysALink) {
  const fs::path file = out_ / "runs" / "0.json", elsewhere = dir_ / "kept-0.json";
  fs::rename(file, elsewhere);
  fs::create_symlink(elsewhere, file);
  Result r = resume();
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(count(r.err, "sweep: run ["), 0) << r.err;
  std::ofstream(elsewhere, std::ios::trunc) << "";  // a new sweep overwrites it, through the link
  r = run(fmt::format("sweep '{}' -o '{}' --worst 0", small_, out_.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(file));
  EXPECT_NE(read(elsewhere).find("\"digest\""), std::string::npos);
  EXPECT_EQ(without_wall(read(out_ / "results.csv")), without_wall(csv_));
}

TEST_F(CliSweep, BadInputIsOneLineWithExitCode2) {
  std::ofstream(dir_ / "bad.toml") << "scenarios = [\"nope*.toml\"]\n[variants.a]\n";
  Result r =
      run(fmt::format("sweep '{}' -o '{}'", (dir_ / "bad.toml").string(), (dir_ / "o").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, fmt::format("dvp: {}:1:14: 'nope*.toml' matches no file\n",
                               (dir_ / "bad.toml").string()));
  std::ofstream(dir_ / "lanes.toml") << fmt::format(
      "scenarios = [\"{}/fig1_two_mevs.toml\"]\n[variants.wide]\n\"road.lanes\" = 99\n",
      (fs::path(DVP_SOURCE_DIR) / "scenarios").string());
  r = run(fmt::format("sweep '{}' -o '{}'", (dir_ / "lanes.toml").string(), (dir_ / "o").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, fmt::format("dvp: {} [variants.wide]: --set road.lanes=99: 'lanes' must be an "
                               "integer in 1..16, got 99\n",
                               (dir_ / "lanes.toml").string()));
  EXPECT_FALSE(fs::exists(dir_ / "o"));  // refused before sweep.json and runs/ are written
  r = run(fmt::format("sweep '{}' -o '{}' --shard 0/3", spec_, (dir_ / "o").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "dvp: --shard: shards count from 1 (1/3 is the first), got '0/3'\n");
  r = run(fmt::format("sweep '{}' -o '{}' --shard 4/3", spec_, (dir_ / "o").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "dvp: --shard: expected i/n with 1 <= i <= n <= 100000, got '4/3'\n");
  // The Markdown summary is written last; a folder there is refused before anything runs.
  fs::create_directories(dir_ / "md");
  r = run(fmt::format("sweep '{}' -o '{}' --summary-md '{}'", spec_, (dir_ / "o2").string(),
                      (dir_ / "md").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, fmt::format("dvp: {}: cannot write: is a folder\n", (dir_ / "md").string()));
  EXPECT_FALSE(fs::exists(dir_ / "o2"));
}

}  // namespace
