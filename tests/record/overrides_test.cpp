// `--set PATH=VALUE` (LoadOptions::overrides): applied to the file's TOML before
// validation, so a bad override fails exactly as the file would, naming the override;
// the applied overrides are recorded in the scenario (and so in run.json).
#include <gtest/gtest.h>

#include <string>

#include "dvp/base/error.hpp"
#include "dvp/record/scenario.hpp"

namespace dvp::record {
namespace {

const char* kFile = R"(name = "ok"
duration_s = 1.0
[road]
lanes = 3
[[vehicles]]
id = "M1"
kind = "mev"
lane = 0
x = 0.0
speed = 15.0
[[vehicles]]
id = "M2"
kind = "mev"
lane = 1
x = 0.0
speed = 15.0
[[vehicles]]
id = "H1"
kind = "hdv"
lane = 0
x = 22
speed = 0
)";

Scenario with(std::vector<std::string> overrides) {
  LoadOptions o;
  o.overrides = std::move(overrides);
  return parse_scenario_text(kFile, "case.toml", o);
}

std::string error_of(const std::string& override) {
  try {
    with({override});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Overrides, SetWeightsPlannerRoadTimeAndVehicles) {
  const Scenario sc =
      with({"weights.overlap_planned=500", "planner.tolerance=0.1", "road.lanes=4", "duration_s=6",
            "vehicles.M1.speed=12", "vehicles.*.mode=non_cooperative", "vehicles.M2.x=-6.5"});
  EXPECT_EQ(sc.weights.overlap_planned, 500.0);
  EXPECT_EQ(sc.weights.overlap_hdv, default_weights().overlap_hdv);  // the rest untouched
  EXPECT_EQ(sc.planner.tolerance, 0.1);
  EXPECT_EQ(sc.road.lanes, 4);
  EXPECT_EQ(sc.duration_s, 6.0);
  EXPECT_EQ(sc.vehicles[0].initial.speed, 12.0);
  EXPECT_EQ(sc.vehicles[1].initial.speed, 15.0);
  EXPECT_EQ(sc.vehicles[1].initial.x, -6.5);
  // `*` is every vehicle the key applies to: mode only MEVs have.
  EXPECT_EQ(sc.vehicles[0].spec.mode, Mode::kNonCooperative);
  EXPECT_EQ(sc.vehicles[1].spec.mode, Mode::kNonCooperative);
  EXPECT_EQ(sc.vehicles[2].spec.mode, Mode::kCooperative);
  EXPECT_EQ(sc.overrides.size(), 7u);
  EXPECT_EQ(sc.overrides.front(), "weights.overlap_planned=500");
}

TEST(Overrides, LaterOverridesWin) {
  EXPECT_EQ(with({"duration_s=2", "duration_s=3"}).duration_s, 3.0);
}

TEST(Overrides, BadOnesAreCheckedAsTheFileIsAndNameTheOverride) {
  EXPECT_EQ(error_of("weights.bogus=1"), "--set weights.bogus=1: unknown weight 'bogus'");
  EXPECT_EQ(error_of("road.lanes=99"),
            "--set road.lanes=99: 'lanes' must be an integer in 1..16, got 99");
  EXPECT_EQ(error_of("vehicles.M1.speed=fast"),
            "--set vehicles.M1.speed=fast: 'speed' must be a number");
  EXPECT_EQ(error_of("vehicles.M9.speed=1"),
            "--set vehicles.M9.speed=1: no vehicle 'M9' in the scenario");
  EXPECT_EQ(error_of("vehicles.H1.mode=non_cooperative"),
            "--set vehicles.H1.mode=non_cooperative: vehicle 'H1': 'mode' is for MEVs (an HDV "
            "never cooperates)");
  EXPECT_EQ(error_of("vehicles.M1.mode=sometimes"),
            "--set vehicles.M1.mode=sometimes: 'mode' must be \"cooperative\" or "
            "\"non_cooperative\", got \"sometimes\"");
  EXPECT_EQ(error_of("colour=red"), "--set colour=red: unknown key 'colour' in the scenario");
  EXPECT_EQ(error_of("duration_s"), "--set duration_s: expected PATH=VALUE");
  EXPECT_EQ(error_of("=3"), "--set =3: expected PATH=VALUE");
  // One override, one assignment: a newline cannot smuggle in a second.
  EXPECT_EQ(error_of("road.lanes=4\nseed=5"),
            "--set road.lanes=4\\nseed=5: must not contain control characters");
  EXPECT_NE(error_of("duration_s=1e6").find("--set duration_s=1e6: 'duration_s' must be in"),
            std::string::npos);
}

TEST(Overrides, AModeInTheFileIsCheckedToo) {
  std::string text = kFile;
  text.replace(text.find("kind = \"hdv\""), 12, "kind = \"hdv\"\nmode = \"cooperative\"");
  EXPECT_THROW(parse_scenario_text(text, "case.toml"), InputError);
}

}  // namespace
}  // namespace dvp::record
