// Behaviour profiles (profile.hpp): a scenario file that names none gets the safe profile,
// the paper profile changes nothing, the file's own tables and --set go over the profile,
// and the profile survives a run record's round trip.
#include "dvp/record/profile.hpp"

#include <gtest/gtest.h>

#include <string>

#include "dvp/base/error.hpp"
#include "dvp/record/record.hpp"
#include "dvp/record/scenario.hpp"

namespace dvp::record {
namespace {

std::string scenario_text(const std::string& extra) {
  return "name = \"p\"\nduration_s = 1.0\n" + extra +
         "\n[road]\nlanes = 3\nlane_width_m = 2.5\n"
         "[[vehicles]]\nid = \"M1\"\nkind = \"mev\"\nlane = 0\nx = 0.0\nspeed = 15.0\n";
}

Scenario load(const std::string& extra, std::vector<std::string> overrides = {}) {
  LoadOptions options;
  options.overrides = std::move(overrides);
  return parse_scenario_text(scenario_text(extra), "p.toml", options);
}

TEST(Profile, AFileThatNamesNoneGetsTheSafeProfile) {
  const Scenario sc = load("");
  EXPECT_EQ(sc.profile, Profile::kSafe);
  EXPECT_EQ(sc.planner.safe_default_decel, kSafeDecelMps2);
  EXPECT_EQ(sc.planner.brake_start_decel, kSafeDecelMps2);
  EXPECT_EQ(sc.weights.collision_mev, kSafeMevCollisionShare * sc.weights.collision_hdv);
}

TEST(Profile, ThePaperProfileChangesNothing) {
  const Scenario sc = load("profile = \"paper\"");
  EXPECT_EQ(sc.profile, Profile::kPaper);
  EXPECT_EQ(sc.weights, default_weights());
  EXPECT_EQ(sc.planner, default_planner());
}

TEST(Profile, TheFilesTablesAndSetGoOverTheProfile) {
  // [planner] sorts before `profile` in toml++'s table: the profile is still applied first.
  const Scenario sc =
      load("profile = \"safe\"\n[planner]\nsafe_default_decel = 5.0", {"weights.collision_mev=3"});
  EXPECT_EQ(sc.planner.safe_default_decel, 5.0);
  EXPECT_EQ(sc.planner.brake_start_decel, kSafeDecelMps2);
  EXPECT_EQ(sc.weights.collision_mev, 3.0);
  EXPECT_EQ(load("", {"profile=paper"}).planner, default_planner());
}

TEST(Profile, AnUnknownProfileIsRefusedNamingTheFile) {
  try {
    load("profile = \"fast\"");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.toml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("\"paper\" or \"safe\""), std::string::npos) << e.what();
  }
  EXPECT_THROW(load("profile = 1"), InputError);
}

TEST(Profile, NamesRoundTrip) {
  for (const Profile p : {Profile::kPaper, Profile::kSafe})
    EXPECT_EQ(profile_named(to_string(p)), p);
  EXPECT_FALSE(profile_named("Safe").has_value());
}

}  // namespace
}  // namespace dvp::record
