// limits.hpp at the loaders' boundary: every number a scenario or weight file carries is
// range-checked (integers before narrowing), the work budget refuses runs that would not
// end in reasonable time, and names carry no control characters. One test per class of
// hostile input; each error is one line naming the file, line and key.
#include <gtest/gtest.h>

#include <string>

#include "dvp/base/error.hpp"
#include "dvp/record/scenario.hpp"
#include "dvp/sim/simulator.hpp"

namespace dvp::record {
namespace {

const char* kGood = R"(name = "ok"
duration_s = 1.0
[road]
lanes = 3
lane_width_m = 2.5
[weights]
collision_hdv = 500.0
[[vehicles]]
id = "M1"
kind = "mev"
lane = 0
x = 0.0
speed = 15.0
[[vehicles]]
id = "H1"
kind = "hdv"
lane = 0
x = 22
speed = 0
)";

std::string with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

std::string error_of(const std::string& text, double max_work = limits::kDefaultMaxWork) {
  try {
    LoadOptions options;
    options.max_work = max_work;
    parse_scenario_text(text, "case.toml", options);
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what;
  }
  return "";
}

TEST(Limits, TimeStepsAndHorizonOutOfRange) {
  // 1e-9 made the control blocks overflow (a heap-buffer-overflow in predict); 1e308 and
  // 1e-300 an internal vector error; 1000 points took minutes.
  EXPECT_EQ(error_of(kGood + std::string("[prediction]\ndt_s = 1e-9\n")),
            "case.toml:21:8: 'dt_s' must be in 0.001..1 s, got 1e-09");
  EXPECT_NE(error_of(with("duration_s = 1.0", "duration_s = 1.0\ndt_s = 1e308"))
                .find("'dt_s' must be in 0.001..1 s"),
            std::string::npos);
  EXPECT_NE(error_of(with("duration_s = 1.0", "duration_s = 1.0\ndt_s = 1e-300"))
                .find("'dt_s' must be in"),
            std::string::npos);
  EXPECT_NE(error_of(with("duration_s = 1.0", "duration_s = 1e6"))
                .find("'duration_s' must be in 0.001..600 s"),
            std::string::npos);
  EXPECT_NE(error_of(kGood + std::string("[prediction]\npoints = 1000\n"))
                .find("'points' must be an integer in 1..200"),
            std::string::npos);
  EXPECT_NE(error_of(kGood + std::string("[prediction]\ndecimation = 0\n")).find("'decimation'"),
            std::string::npos);
}

TEST(Limits, IntegersAreCheckedBeforeNarrowing) {
  // Once accepted as lane 0, reported as lane -2147483648, or as an overlap.
  EXPECT_NE(error_of(with("lane = 0", "lane = 4294967296"))
                .find("'lane' must be an integer in 0..15, got 4294967296"),
            std::string::npos);
  EXPECT_NE(error_of(with("lane = 0", "lane = 2147483648")).find("got 2147483648"),
            std::string::npos);
  EXPECT_NE(error_of(with("lane = 0", "lane = -4294967295")).find("got -4294967295"),
            std::string::npos);
  EXPECT_NE(
      error_of(with("lanes = 3", "lanes = 4294967299")).find("'lanes' must be an integer in 1..16"),
      std::string::npos);
}

TEST(Limits, ImplausiblePhysicalValuesAreRefused) {
  // Each once gave a record full of nulls and "score -nan".
  EXPECT_NE(error_of(with("speed = 15.0", "speed = 1e308")).find("'speed' must be in 0..100 m/s"),
            std::string::npos);
  EXPECT_NE(error_of(with("speed = 15.0", "speed = 15.0\naccel = 1e308"))
                .find("'accel' must be in -20..20 m/s^2"),
            std::string::npos);
  EXPECT_NE(error_of(with("lane_width_m = 2.5", "lane_width_m = 1e308"))
                .find("'lane_width_m' must be in 1..10 m"),
            std::string::npos);
  EXPECT_NE(error_of(with("x = 0.0", "x = 1e9")).find("'x' must be in -10000..10000 m"),
            std::string::npos);
  EXPECT_NE(error_of(with("speed = 15.0", "speed = 15.0\nyaw_rate = 50")).find("'yaw_rate'"),
            std::string::npos);
}

TEST(Limits, WeightsAreFiniteAndNonNegative) {
  EXPECT_NE(error_of(with("collision_hdv = 500.0", "collision_hdv = -1e308"))
                .find("'collision_hdv' must be in 0..1000000000"),
            std::string::npos);
  EXPECT_NE(
      error_of(with("collision_hdv = 500.0", "overlap_epsilon_m = 0")).find("'overlap_epsilon_m'"),
      std::string::npos);
  EXPECT_THROW(parse_parameters("progress = -1\n", "w.toml", {}), InputError);
  EXPECT_THROW(parse_parameters("progress = inf\n", "w.toml", {}), InputError);
  EXPECT_THROW(parse_parameters("[planner]\ngrow = 0.5\n", "w.toml", {}), InputError);
  EXPECT_THROW(parse_parameters("# nothing\n", "w.toml", {}), InputError);
}

TEST(Limits, WorkBudgetRefusesRunsThatWouldNotEnd) {
  // 1 s, 25 steps x 1 MEV x 2 vehicles x 23 points = 1150 units.
  EXPECT_EQ(error_of(kGood, 1150), "");
  const auto e = error_of(kGood, 1149);
  EXPECT_NE(e.find("case.toml: the run needs 1.15e+03 units of work (25 steps x 1 MEVs x 2 "
                   "vehicles x 23 prediction "
                   "points), above the limit of 1.15e+03; raise it with --max-work"),
            std::string::npos)
      << e;
  // 600 s at 1 ms with 200 points: 600000 steps x 1 x 2 x 200 = 2.4e8 units.
  EXPECT_NE(error_of(with("duration_s = 1.0", "duration_s = 600\ndt_s = 0.001") +
                     "[prediction]\npoints = 200\n")
                .find("the run needs 2.4e+08 units of work"),
            std::string::npos);
}

// The record's size has a bound of its own, above any --max-work: 600 s at 1 ms would
// write a record larger than dvp reads.
TEST(Limits, ARecordLargerThanDvpReadsIsRefusedWhateverTheBudget) {
  const auto e = error_of(with("duration_s = 1.0", "duration_s = 600\ndt_s = 0.001"), 1e15);
  EXPECT_EQ(e.rfind("case.toml: its run record could take ", 0), 0u) << e;
  EXPECT_NE(e.find(" bytes (600001 steps x 2 vehicles, 23 prediction points), more than the "
                   "1073741824 dvp reads "
                   "back; shorten duration_s, or raise dt_s"),
            std::string::npos)
      << e;
  EXPECT_EQ(error_of(with("duration_s = 1.0", "duration_s = 60\ndt_s = 0.001"), 1e15), "");
}

// What the planner really does counts: a planner set to search far longer than the
// default is stopped once its evaluations pass the budget, not at the end of the run, and
// a setting under which one planning update alone could pass it is refused at load.
TEST(Limits, ThePlannerIsStoppedAtTheWorkBudget) {
  const std::string heavy = kGood + std::string(
                                        "[planner]\nmax_evaluations = 100000\ntolerance = 1e-6\n"
                                        "shrink = 0.99\ngrow = 10\n");
  LoadOptions options;
  options.max_work = 2000;  // above the load-time estimate of 1150
  const Scenario sc = parse_scenario_text(heavy, "case.toml", options);
  try {
    (void)sim::simulate(sc, {1});
    ADD_FAILURE() << "the run was not stopped";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(
        what.rfind("ok: the planner passed the work limit of 2e+03 units at step 0 of 25 (", 0), 0u)
        << what;
    EXPECT_NE(what.find(" cost evaluations x (2 vehicles + 1) x 23 prediction points / 500); raise "
                        "it with --max-work"),
              std::string::npos)
        << what;
  }
  // Within its budget the same run is the same as ever: the count does not change it.
  const Scenario plain = parse_scenario_text(kGood, "case.toml", {});
  EXPECT_EQ(sim::simulate(plain, {1}),
            sim::simulate(parse_scenario_text(kGood, "case.toml", options), {1}));
  std::string many =
      "name = \"many\"\nduration_s = 0.2\nprofile = \"paper\"\n[road]\nlanes = "
      "3\n[prediction]\npoints = 200\n"
      "[planner]\nmax_evaluations = 1000000\n";
  for (int i = 0; i < 10; ++i) {
    many += "[[vehicles]]\nid = \"M" + std::to_string(i) +
            "\"\nkind = \"mev\"\nlane = 0\nx = " + std::to_string(i * 10) + "\nspeed = 10\n";
  }
  EXPECT_EQ(
      error_of(many),
      "case.toml: one planning update could take 1.76e+08 units of work (10 MEVs x 4e+06 cost "
      "evaluations x (10 vehicles + 1) x 200 prediction points / 500), above the limit of 1e+08; "
      "lower [planner] max_evaluations or raise --max-work");
}

TEST(Limits, VehicleCountIsCapped) {
  std::string text = "name = \"many\"\nduration_s = 0.04\n[road]\nlanes = 3\n";
  for (int i = 0; i < 1025; ++i) {
    text += "[[vehicles]]\nid = \"V" + std::to_string(i) +
            "\"\nkind = \"hdv\"\nlane = 0\nx = " + std::to_string(i * 5) + "\nspeed = 0\n";
  }
  EXPECT_NE(error_of(text).find("at most 1024 vehicles, got 1025"), std::string::npos);
}

TEST(Limits, ControlCharactersInNamesAreRefused) {
  EXPECT_EQ(error_of(with("id = \"M1\"", "id = \"A\\nsecond line\"")),
            "case.toml:9:6: 'id' must not contain control characters");
  EXPECT_NE(error_of(with("kind = \"mev\"", "kind = \"mev\\nline2\""))
                .find("'kind' must not contain control"),
            std::string::npos);
  EXPECT_NE(error_of(with("name = \"ok\"", "name = \"o\\u001b[31mk\""))
                .find("'name' must not contain control"),
            std::string::npos);
  EXPECT_NE(error_of(with("id = \"M1\"", "id = \"M\\u0000\"")).find("control characters"),
            std::string::npos);
}

// The smallest steps the limits allow, with a one-point horizon whose control block
// starts a hair before a period boundary: planning stays inside its control vector
// (the sanitizer build checks the reads).
TEST(Limits, SmallestStepsPlanInsideTheirControls) {
  const auto sc = parse_scenario_text(with("duration_s = 1.0", "duration_s = 0.05\ndt_s = 0.001") +
                                          "[prediction]\npoints = 1\ndt_s = 0.001\n",
                                      "case.toml");
  const auto run = sim::simulate(sc, {1});
  EXPECT_EQ(run.steps.size(), 51u);  // steps 0..50
  EXPECT_GE(Prediction{}.block_of(-1e-12, 0), 0);
}

}  // namespace
}  // namespace dvp::record
