// The sweep's pieces as values: the Wilson interval, the spec's validation, the summary.
#include "dvp/pipeline/sweep.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "dvp/base/error.hpp"
#include "dvp/reports/sweep.hpp"

namespace fs = std::filesystem;
using dvp::pipeline::parse_sweep_spec;

namespace {

const fs::path kSpec = fs::path(DVP_SOURCE_DIR) / "experiments" / "test.toml";

std::string error_of(const std::string& text) {
  try {
    parse_sweep_spec(text, kSpec);
  } catch (const dvp::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(SweepWilson, KnownValues) {
  auto i = dvp::reports::wilson_interval(0, 10);
  EXPECT_NEAR(i.low, 0.0, 1e-12);
  EXPECT_NEAR(i.high, 0.2775, 5e-5);
  i = dvp::reports::wilson_interval(5, 10);
  EXPECT_NEAR(i.low, 0.2366, 5e-5);
  EXPECT_NEAR(i.high, 0.7634, 5e-5);
  i = dvp::reports::wilson_interval(10, 10);
  EXPECT_NEAR(i.low, 0.7225, 5e-5);
  EXPECT_NEAR(i.high, 1.0, 1e-12);
  i = dvp::reports::wilson_interval(0, 0);
  EXPECT_EQ(i.low, 0.0);
  EXPECT_EQ(i.high, 1.0);
}

TEST(SweepSpec, ParsesScenariosGlobsAndVariantsInFileOrder) {
  const auto spec = parse_sweep_spec(
      "name = \"t\"\nscenarios = [\"../scenarios/fig5*.toml\", "
      "\"../scenarios/fig1_two_mevs.toml\"]\n"
      "[generate]\ncount = 2\nseed = 3\n"
      "[variants.zeta]\n\"vehicles.*.mode\" = \"non_cooperative\"\nduration_s = 1\n"
      "[variants.alpha]\n[variants.alpha.weights]\noverlap_planned = 500.5\n",
      kSpec);
  EXPECT_EQ(spec.name, "t");
  ASSERT_EQ(spec.scenarios.size(), 4u);
  EXPECT_EQ(spec.scenarios[0].filename(), "fig1_two_mevs.toml");
  EXPECT_EQ(spec.scenarios[1].filename(), "fig5_race_offset_5m.toml");
  EXPECT_EQ(spec.scenarios[2].filename(), "fig5_race_symmetric.toml");
  EXPECT_EQ(spec.scenarios[3].filename(), "fig5_race_symmetric_mitigated.toml");
  ASSERT_TRUE(spec.generate_count);
  EXPECT_EQ(*spec.generate_count, 2u);
  EXPECT_EQ(spec.generate_seed, 3u);
  ASSERT_EQ(spec.variants.size(), 2u);
  EXPECT_EQ(spec.variants[0].name, "zeta");
  EXPECT_EQ(spec.variants[0].overrides,
            (std::vector<std::string>{"vehicles.*.mode=non_cooperative", "duration_s=1"}));
  EXPECT_EQ(spec.variants[1].name, "alpha");
  EXPECT_EQ(spec.variants[1].overrides,
            (std::vector<std::string>{"weights.overlap_planned=500.5"}));
}

TEST(SweepSpec, OneLineErrorsNamingTheFile) {
  const std::string f = kSpec.string();
  const std::string ok_scenarios = "scenarios = [\"../scenarios/fig1*.toml\"]\n";
  EXPECT_EQ(error_of(ok_scenarios + "bogus = 1\n[variants.a]\n"),
            f + ":2:1: unknown key 'bogus' (expected name, scenarios, generate, variants)");
  EXPECT_EQ(error_of("scenarios = \"x\"\n[variants.a]\n"),
            f + ":1:13: 'scenarios' must be an array of file names or globs");
  EXPECT_EQ(error_of("scenarios = [1]\n[variants.a]\n"),
            f + ":1:14: 'scenarios' entries must be strings");
  EXPECT_EQ(error_of("scenarios = [\"../scenarios/nope*.toml\"]\n[variants.a]\n"),
            f + ":1:14: '../scenarios/nope*.toml' matches no file");
  EXPECT_EQ(error_of("scenarios = [\"../scenarios/nope.toml\"]\n[variants.a]\n"),
            f + ":1:14: no scenario file '../scenarios/nope.toml'");
  EXPECT_EQ(error_of("scenarios = []\n[variants.a]\n"),
            f + ": 'scenarios' is empty and nothing is generated");
  EXPECT_EQ(error_of("[variants.a]\n"), f + ": no scenarios (give 'scenarios' or [generate])");
  EXPECT_EQ(error_of(ok_scenarios), f + ": no variants (add at least one [variants.NAME] table)");
  EXPECT_EQ(error_of(ok_scenarios + "variants = 3\n"),
            f + ":2:12: 'variants' must be a table of tables");
  EXPECT_EQ(error_of(ok_scenarios + "[variants]\na = 3\n"),
            f + ":3:5: variant 'a' must be a table of PATH = VALUE");
  EXPECT_EQ(error_of(ok_scenarios + "[generate]\ncount = 0\n[variants.a]\n"),
            f + ":3:9: 'count' must be an integer in 1..10000");
  EXPECT_EQ(error_of(ok_scenarios + "[generate]\ncount = 1\nsead = 1\n[variants.a]\n"),
            f + ":4:1: unknown key 'generate.sead' (expected count, seed, style)");
  EXPECT_EQ(error_of(ok_scenarios + "name = 5\n[variants.a]\n"),
            f + ":2:8: 'name' must be a non-empty string");
  // 10000 generated and one file, 10 variants: a run too many.
  std::string variants;
  for (int i = 0; i < 10; ++i) variants += "[variants.v" + std::to_string(i) + "]\n";
  EXPECT_EQ(error_of(ok_scenarios + "[generate]\ncount = 9999\n" + variants), "(no error)");
  EXPECT_EQ(error_of(ok_scenarios + "[generate]\ncount = 10000\n" + variants),
            f + ": 10001 scenarios x 10 variants make 100010 runs, more than the 100000 a sweep "
                "may have; split "
                "it into several specs");
  const std::string syntax = error_of("scenarios = [\n");
  EXPECT_EQ(syntax.rfind(f + ":", 0), 0u) << syntax;
  EXPECT_EQ(syntax.find('\n'), std::string::npos) << syntax;
}

TEST(SweepSummary, RatesMediansAndPairs) {
  using dvp::reports::SweepRow;
  std::vector<SweepRow> rows;
  auto add = [&](const std::string& s, const std::string& v, int mev_collisions, double halting) {
    SweepRow r;
    r.index = rows.size();
    r.scenario = s;
    r.variant = v;
    r.mev_collisions = mev_collisions;
    r.halting_cost = halting;
    r.score = halting;
    rows.push_back(r);
  };
  add("s1", "a", 1, 1.0);
  add("s1", "b", 0, 2.0);
  add("s2", "a", 1, 3.0);
  add("s2", "b", 1, 4.0);
  add("s3", "a", 0, 5.0);
  add("s3", "b", 0, 6.0);
  add("s4", "a", 0, 7.0);
  add("s4", "b", 2, 8.0);
  const auto s = dvp::reports::summarize_sweep("x", {"a", "b"}, rows);
  ASSERT_EQ(s.variants.size(), 2u);
  EXPECT_EQ(s.variants[0].runs, 4u);
  EXPECT_EQ(s.variants[0].mev_collision_runs, 2u);
  EXPECT_DOUBLE_EQ(s.variants[0].collision_rate, 0.5);
  EXPECT_DOUBLE_EQ(s.variants[0].halting_cost_mean, 4.0);
  EXPECT_DOUBLE_EQ(s.variants[0].halting_cost_median, 4.0);
  ASSERT_EQ(s.pairs.size(), 1u);
  EXPECT_EQ(s.pairs[0].a_only, 1u);
  EXPECT_EQ(s.pairs[0].b_only, 1u);
  EXPECT_EQ(s.pairs[0].both, 1u);
  EXPECT_EQ(s.pairs[0].neither, 1u);
  const std::string csv = dvp::reports::sweep_csv(rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), dvp::reports::kSweepCsvHeader);
  // s1: a collides, b does not; s4 the other way; each listed, linked where a page is.
  const auto a_only = dvp::reports::disagreements(rows, "a", "b");
  ASSERT_EQ(a_only.size(), 1u);
  EXPECT_EQ(a_only[0].scenario, "s1");
  EXPECT_EQ(a_only[0].collided, 0u);
  EXPECT_EQ(a_only[0].avoided, 1u);
  const auto b_only = dvp::reports::disagreements(rows, "b", "a");
  ASSERT_EQ(b_only.size(), 1u);
  EXPECT_EQ(b_only[0].scenario, "s4");
  EXPECT_EQ(b_only[0].collided, 7u);
  EXPECT_EQ(b_only[0].avoided, 6u);
  const std::string page =
      dvp::reports::sweep_page(s, rows, 3, {{0, "run-0.html"}, {7, "run-7.html"}});
  EXPECT_NE(page.find("The 3 worst runs by score"), std::string::npos);
  EXPECT_NE(page.find("<h2>a collides, b does not: 1 scenarios</h2>"), std::string::npos) << page;
  EXPECT_NE(page.find("<h2>b collides, a does not: 1 scenarios</h2>"), std::string::npos) << page;
  EXPECT_NE(page.find("<tr><td>s1</td><td class=\"num\"><a href=\"run-0.html\">1.00</a></td><td "
                      "class=\"num\">2.00</td>"),
            std::string::npos)
      << page;
  EXPECT_NE(page.find("<a href=\"run-7.html\">s4</a>"), std::string::npos)
      << page;  // s4 b is the worst run
  // Every run in one table, the files beside the page linked, numbers in one notation.
  EXPECT_NE(page.find(fmt::format("<h2>All {} runs</h2>", rows.size())), std::string::npos) << page;
  for (const char* file : {"results.csv", "summary.json", "sweep.json"})
    EXPECT_NE(page.find(fmt::format("<a href=\"{}\">{}</a>", file, file)), std::string::npos)
        << file;
  EXPECT_EQ(page.find("e+"), std::string::npos) << page;
}

TEST(SweepSummary, NamesAreQuotedInCsvAndEscapedInHtml) {
  dvp::reports::SweepRow r;
  r.scenario = "s";
  r.variant = "a,\"b\"<script>";
  r.min_gap_m = 1.5;
  r.mean_speed_kept = 0.25;
  r.wall_s = 0.5;
  r.mev_collisions = 6;
  r.avoidable_collisions = 1;
  r.mev_mev_collisions = 2;
  r.other_mev_collisions = 3;
  r.max_plan_flips = 4;
  r.mevs_passed = 5;
  r.lost_messages = 7;
  r.criteria_passed = 8;
  r.criteria_failed = 9;
  r.stranded_mevs = 1;
  std::string csv = dvp::reports::sweep_csv({r});
  // No TTC or THW measured: empty fields.
  EXPECT_EQ(csv.substr(csv.find('\n') + 1),
            "s,\"a,\"\"b\"\"<script>\",0,0,0,6,0,0,0,1.5,0.25,0,1,2,3,4,5,7,8,9,1,,,0,0.5\n");
  r.min_ttc_s = 1.25;
  r.min_thw_s = 0.75;
  r.ttc_below_s = 0.08;
  csv = dvp::reports::sweep_csv({r});
  EXPECT_EQ(
      csv.substr(csv.find('\n') + 1),
      "s,\"a,\"\"b\"\"<script>\",0,0,0,6,0,0,0,1.5,0.25,0,1,2,3,4,5,7,8,9,1,1.25,0.75,0.08,0.5\n");
  const auto s = dvp::reports::summarize_sweep("x<y", {r.variant}, {r});
  const std::string page = dvp::reports::sweep_page(s, {r});
  // The page's own two scripts only (sortable tables, image comparison).
  std::size_t scripts = 0, own = 0;
  for (auto at = page.find("<script"); at != std::string::npos; at = page.find("<script", at + 1)) {
    ++scripts;
    if (page.compare(at, 23, "<script>\n(function () {") == 0) ++own;
  }
  EXPECT_EQ(scripts, 2u);
  EXPECT_EQ(own, 2u);
  EXPECT_NE(page.find("a,&quot;b&quot;&lt;script&gt;"), std::string::npos);
  EXPECT_NE(dvp::reports::sweep_summary_json(s).find("\"variant\": \"a,\\\"b\\\"<script>\""),
            std::string::npos)
      << dvp::reports::sweep_summary_json(s);
}

TEST(SweepShard, Parse) {
  EXPECT_EQ(dvp::pipeline::parse_shard("1/3"), std::make_pair(std::size_t{0}, std::size_t{3}));
  EXPECT_EQ(dvp::pipeline::parse_shard("3/3"), std::make_pair(std::size_t{2}, std::size_t{3}));
  for (const char* bad : {"0/3", "4/3", "1", "a/b", "-1/2", "1/0", "1/2/3", " 1/2"}) {
    EXPECT_THROW(dvp::pipeline::parse_shard(bad), dvp::InputError) << bad;
  }
}

// The classes of MEV collisions are summed per variant, the runs with one
// braking would have avoided counted with their interval and listed, linked to pages.
TEST(SweepSummary, AvoidableCollisionsAreCountedAndListed) {
  std::vector<dvp::reports::SweepRow> rows(4);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i].index = i;
    rows[i].scenario = "gen_" + std::to_string(i);
    rows[i].variant = "dvp";
  }
  rows[1].mev_collisions = rows[1].avoidable_collisions = 2;
  rows[2].mev_collisions = rows[2].mev_mev_collisions = 1;
  rows[3].mev_collisions = 2;
  rows[3].avoidable_collisions = rows[3].other_mev_collisions = 1;
  const auto s = dvp::reports::summarize_sweep("x", {"dvp"}, rows);
  ASSERT_EQ(s.variants.size(), 1u);
  const auto& v = s.variants[0];
  EXPECT_EQ(v.mev_collision_runs, 3u);
  EXPECT_EQ(v.avoidable_runs, 2u);
  EXPECT_EQ(v.avoidable_collisions, 3);
  EXPECT_EQ(v.mev_mev_collisions, 1);
  EXPECT_EQ(v.other_mev_collisions, 1);
  const auto want = dvp::reports::wilson_interval(2, 4);
  EXPECT_EQ(v.avoidable_interval.low, want.low);
  EXPECT_EQ(v.avoidable_interval.high, want.high);
  EXPECT_EQ(dvp::reports::avoidable_runs(rows, 10), (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(dvp::reports::avoidable_runs(rows, 1), (std::vector<std::size_t>{1}));
  const std::string page = dvp::reports::sweep_page(s, rows, 10, {{1, "run-1.html"}});
  EXPECT_NE(page.find("Runs with a collision braking straight would have avoided: 2"),
            std::string::npos);
  EXPECT_NE(page.find("<a href=\"run-1.html\">gen_1</a>"), std::string::npos);
  const std::string json = dvp::reports::sweep_summary_json(s);
  EXPECT_NE(
      json.find(
          "\"collisions_by_class\": {\"avoidable_by_braking\": 3, \"mev_mev\": 1, \"other\": 1}"),
      std::string::npos);
}

// The acceptance criteria and stranded MEVs of each run are summed per variant.
TEST(SweepSummary, CriteriaAndStrandedMevsAreSummedPerVariant) {
  std::vector<dvp::reports::SweepRow> rows(3);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i].index = i;
    rows[i].scenario = "s" + std::to_string(i);
    rows[i].variant = i < 2 ? "dvp" : "nc";
    rows[i].criteria_passed = 3;
    rows[i].criteria_failed = static_cast<int>(i);
    rows[i].stranded_mevs = i == 1 ? 2 : 0;
  }
  const auto s = dvp::reports::summarize_sweep("x", {"dvp", "nc"}, rows);
  ASSERT_EQ(s.variants.size(), 2u);
  EXPECT_EQ(s.variants[0].criteria_passed, 6);
  EXPECT_EQ(s.variants[0].criteria_failed, 1);
  EXPECT_EQ(s.variants[0].stranded_mevs, 2);
  EXPECT_EQ(s.variants[1].criteria_failed, 2);
  EXPECT_NE(dvp::reports::sweep_page(s, rows).find(
                "<tr><td>dvp</td><td class=\"num\">6</td><td class=\"num\">1</td>"
                "<td class=\"num\">2</td></tr>"),
            std::string::npos);
  EXPECT_NE(dvp::reports::sweep_summary_json(s).find(
                "\"criteria_passed\": 6, \"criteria_failed\": 1, \"stranded_mevs\": 2}"),
            std::string::npos)
      << dvp::reports::sweep_summary_json(s);
}
