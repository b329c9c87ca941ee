// `dvp export`, `dvp import csv` and `dvp import commonroad` end to end: bad input is one
// line naming the file (and line), exit code 2, and no output file; good input round-trips
// through `dvp run`, and an exported CommonRoad file is valid against CommonRoad's schema.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "dvp_process.hpp"

namespace {

using namespace dvp_test;

// A short run of Fig. 1 (0.2 s), written by `dvp run`.
fs::path short_run(const fs::path& d) {
  const fs::path run = d / "run.json";
  const auto r = run_dvp({"run", std::string(DVP_SOURCE_DIR) + "/scenarios/fig1_two_mevs.toml",
                          "-o", run.string(), "--set", "duration_s=0.2"});
  EXPECT_EQ(r.code, 0) << r.err;
  return run;
}

bool has_entries(const fs::path& d, std::size_t expected) {
  return static_cast<std::size_t>(
             std::distance(fs::directory_iterator(d), fs::directory_iterator())) == expected;
}

TEST(CliExport, WritesBothTables) {
  const auto d = scratch_folder("export-ok");
  const auto run = short_run(d);
  const auto r = run_dvp({"export", run.string(), "--format", "csv", "-o",
                          (d / "steps.csv").string(), "--points", (d / "points.csv").string()});
  EXPECT_EQ(r.code, 0) << r.err;
  const std::string steps = read_text(d / "steps.csv");
  const std::string header =
      "step,t,id,kind,mode,x,y,heading,speed,accel,importance,planned_cost,desired_cost,collided\n";
  EXPECT_EQ(steps.rfind(header, 0), 0u);
  // 5 steps (0.2 s / 0.04 s, and step 0) of 3 vehicles, and the header.
  EXPECT_EQ(count_lines(steps), 1 + 6 * 3);
  EXPECT_EQ(read_text(d / "points.csv").rfind("step,id,trajectory,k,t,x,y\n", 0), 0u);
}

TEST(CliExport, BadInputIsOneLineAndNoFile) {
  const auto d = scratch_folder("export-bad");
  const std::string out = (d / "steps.csv").string();
  expect_one_line(
      {"export", (d / "nope.json").string(), "-o", out},
      "dvp: " + (d / "nope.json").string() + ": cannot open run record (missing or unreadable)");
  std::ofstream(d / "corrupt.json") << "{\"schema\": \"dvpsim.run/1\", \"scenario\": ";
  const DvpResult corrupt = run_dvp({"export", (d / "corrupt.json").string(), "-o", out});
  EXPECT_EQ(corrupt.code, 2);
  EXPECT_EQ(count_lines(corrupt.err), 1) << corrupt.err;
  EXPECT_EQ(corrupt.err.rfind("dvp: " + (d / "corrupt.json").string() + ":", 0), 0u) << corrupt.err;
  const auto run = short_run(d);
  expect_one_line(
      {"export", run.string(), "--format", "parquet", "-o", out},
      "dvp: --format: parquet is not available: Debian 12 packages no Apache Arrow/Parquet library "
      "(libarrow, pyarrow); use --format csv");
  expect_one_line({"export", run.string(), "--format", "xlsx", "-o", out},
                  "dvp: --format: unknown format 'xlsx' (expected csv or commonroad)");
  // A --points file that cannot be written: neither table is written.
  const DvpResult no_folder = run_dvp(
      {"export", run.string(), "-o", out, "--points", (d / "missing" / "points.csv").string()});
  EXPECT_EQ(no_folder.code, 2) << no_folder.err;
  EXPECT_EQ(count_lines(no_folder.err), 1) << no_folder.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(has_entries(d, 2u));  // corrupt.json and run.json: no table, no temporary file
  // One that fails while being written (/dev/full): the earlier -o file is left as it was.
  std::ofstream(out) << "old\n";
  const DvpResult full = run_dvp({"export", run.string(), "-o", out, "--points", "/dev/full"});
  EXPECT_EQ(full.code, 2) << full.err;
  EXPECT_EQ(full.err, "dvp: /dev/full: cannot write: write failed (disk full?)\n");
  EXPECT_EQ(read_text(out), "old\n");
  EXPECT_TRUE(has_entries(d, 3u));  // and no temporary file
}

// xmllint (Debian's libxml2-utils) on `xml` against CommonRoad's 2020a schema; its
// verdict line ("... validates" or the first error).
std::pair<int, std::string> xmllint_verdict(const fs::path& xml) {
  const fs::path xsd =
      fs::path(DVP_SOURCE_DIR) / "tests" / "data" / "commonroad" / "XML_commonRoad_XSD.xsd";
  const fs::path log = xml.string() + ".xmllint";
  const std::string cmd = "xmllint --noout --schema '" + xsd.string() + "' '" + xml.string() +
                          "' > '" + log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string text = read_text(log);
  fs::remove(log);
  return {status, text.substr(0, text.find('\n'))};
}

TEST(CliExportCommonRoad, ValidAgainstCommonRoadsSchema) {
  const auto d = scratch_folder("export-commonroad");
  const auto run = short_run(d);
  const auto r =
      run_dvp({"export", run.string(), "--format", "commonroad", "-o", (d / "fig1.xml").string()});
  EXPECT_EQ(r.code, 0) << r.err;
  const auto [status, verdict] = xmllint_verdict(d / "fig1.xml");
  EXPECT_EQ(status, 0) << verdict;
  EXPECT_NE(verdict.find("validates"), std::string::npos) << verdict;
  // An imported US-101 run with replayed cars.
  const std::string toml =
      std::string(DVP_SOURCE_DIR) + "/tests/data/commonroad/USA_US101-3_3_T-1.toml";
  EXPECT_EQ(run_dvp({"run", toml, "-o", (d / "us101.json").string(), "--set", "duration_s=1"}).code,
            0);
  EXPECT_EQ(run_dvp({"export", (d / "us101.json").string(), "--format", "commonroad", "-o",
                     (d / "us101.xml").string()})
                .code,
            0);
  const auto [status2, verdict2] = xmllint_verdict(d / "us101.xml");
  EXPECT_EQ(status2, 0) << verdict2;
  EXPECT_NE(read_text(d / "us101.xml").find("<dynamicObstacle id=\"112\">"),
            std::string::npos);  // 13 vehicles
}

TEST(CliExportCommonRoad, PointsAreForCsv) {
  const auto d = scratch_folder("export-commonroad-bad");
  const auto run = short_run(d);
  expect_one_line({"export", run.string(), "--format", "commonroad", "-o", (d / "x.xml").string(),
                   "--points", (d / "p.csv").string()},
                  "dvp: --points: is for --format csv (a CommonRoad file has no plans)");
  EXPECT_TRUE(has_entries(d, 1u));  // run.json only
}

TEST(CliImportCsv, ConvertsAndTheScenarioRuns) {
  const auto d = scratch_folder("import-ok");
  std::ofstream(d / "log.csv")
      << "id,kind,lane,x,speed\nM1,mev,0,0,15\nM2,mev,1,0,15\nH1,hdv,0,22,0\n";
  const auto r = run_dvp({"import", "csv", (d / "log.csv").string(), "-o",
                          (d / "log.toml").string(), "--lanes", "3", "--duration", "0.2"});
  EXPECT_EQ(r.code, 0) << r.err;
  const auto run = run_dvp({"run", (d / "log.toml").string(), "-o", (d / "run.json").string()});
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_NE(read_text(d / "run.json").find("\"name\": \"log\""), std::string::npos);
}

TEST(CliImportCsv, BadCsvIsOneLineNamingFileAndLine) {
  const auto d = scratch_folder("import-bad");
  const std::string csv = (d / "log.csv").string(), out = (d / "log.toml").string();
  const auto expect = [&](const std::string& text, const std::string& line) {
    std::ofstream(csv, std::ios::trunc) << text;
    expect_one_line({"import", "csv", csv, "-o", out}, "dvp: " + csv + line);
    EXPECT_FALSE(fs::exists(out));
  };
  expect("id,kind,lane,x\nM1,mev,0,0\n", ":1: missing column 'speed'");
  expect("id,kind,lane,x,speed\nM1,mev,0,nan,15\n", ":2: x: 'nan' is not a finite number");
  expect("id,kind,lane,x,speed\nM1,bus,0,0,15\n", ":2: kind: 'bus' is not mev or hdv");
  expect("id,kind,lane,x,speed\nM1,mev,0,0,15\nM1,mev,1,0,15\n",
         ":3: duplicate id 'M1' (first on line 2)");
  expect_one_line(
      {"import", "csv", (d / "nope.csv").string(), "-o", out},
      "dvp: " + (d / "nope.csv").string() + ": cannot open states CSV (missing or unreadable)");
  EXPECT_TRUE(has_entries(d, 1u));  // log.csv only
}

TEST(CliImportCommonRoad, ImportsAPublicScenarioAndItRuns) {
  const auto d = scratch_folder("import-commonroad");
  const std::string xml =
      std::string(DVP_SOURCE_DIR) + "/tests/data/commonroad/USA_US101-3_3_T-1.xml";
  const auto r =
      run_dvp({"import", "commonroad", xml, "-o", (d / "us101.toml").string(), "--mev", "none"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("6 lanes of 3.49 m"), std::string::npos) << r.out;
  const auto run = run_dvp({"run", (d / "us101.toml").string(), "-o", (d / "run.json").string()});
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("0 collisions"), std::string::npos) << run.out;
  EXPECT_NE(read_text(d / "run.json").find("\"track\""), std::string::npos);
}

TEST(CliImportCommonRoad, RefusalIsOneLineAndNoFile) {
  const auto d = scratch_folder("import-commonroad-bad");
  const std::string xml = (d / "s.xml").string(), out = (d / "s.toml").string();
  std::ofstream(xml)
      << "<commonRoad commonRoadVersion=\"2020a\" timeStepSize=\"0.1\"><lanelet id=\"1\">";
  expect_one_line({"import", "commonroad", xml, "-o", out},
                  "dvp: " + xml + ": not well-formed XML (byte 72): Start-end tags mismatch");
  std::ofstream(xml, std::ios::trunc)
      << "<commonRoad commonRoadVersion=\"2020a\" timeStepSize=\"0.1\"/>";
  expect_one_line(
      {"import", "commonroad", xml, "-o", out},
      "dvp: " + xml +
          ": no planning problem: its initial state is what finds the road and the MEV");
  const std::string us101 =
      std::string(DVP_SOURCE_DIR) + "/tests/data/commonroad/USA_US101-3_3_T-1.xml";
  expect_one_line({"import", "commonroad", us101, "-o", out, "--mev", "ego,4"},
                  "dvp: --mev: " + us101 + " has no dynamic obstacle '4' on the imported road");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(has_entries(d, 1u));  // s.xml only: no scenario, no temporary file
}

}  // namespace
