// The tuning spec (pipeline/src/tune_spec.cpp): defaults, and one line naming the file
// and the problem for bad input.
#include <gtest/gtest.h>

#include <filesystem>

#include "dvp/base/error.hpp"
#include "dvp/pipeline/tune.hpp"

namespace dvp::pipeline {
namespace {

const std::string kScenario = std::string(DVP_SOURCE_DIR) + "/scenarios/fig1_two_mevs.toml";

std::string sets() {
  return "[training]\nscenarios = [\"" + kScenario +
         "\"]\n[validation]\ngenerate = { count = 2, seed = 3 }\n";
}

std::string error_of(const std::string& text) {
  try {
    parse_tune_spec(text, "t.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TuneSpec, DefaultsTuneEveryPositivePlannerWeightOnALogScale) {
  const auto s = parse_tune_spec(sets(), "t.toml");
  EXPECT_EQ(s.method, TuneMethod::kCmaes);
  EXPECT_EQ(s.name, "t");
  ASSERT_EQ(s.training.files.size(), 1u);
  EXPECT_EQ(*s.validation.generate_count, 2u);
  bool halting = false, min_speed = false, planned = false;
  for (const auto& w : s.weights) {
    halting |= w.name == "halting";
    min_speed |= w.name == "min_speed";  // 0 in the shipped set: no log scale
    if (w.name == "overlap_planned") {
      planned = true;
      EXPECT_TRUE(w.log);
      EXPECT_NEAR(w.min * 100.0, w.max, 1e-6 * w.max);
    }
  }
  EXPECT_TRUE(planned);
  EXPECT_FALSE(halting);
  EXPECT_FALSE(min_speed);
  EXPECT_GT(s.collision_hdv, 0.0);
}

TEST(TuneSpec, ReadsMethodWeightsAndObjective) {
  const auto s = parse_tune_spec(
      "method = \"twiddle\"\nbudget = 40\nseed = 9\n"
      "[weights]\nprogress = { min = 0.1, max = 10, scale = \"linear\" }\n"
      "overlap_hdv = { min = 1, max = 100 }\n"
      "[objective]\nchecks = \"constraint\"\ncollision_penalty = 5\n"
      "[twiddle]\nstochastic = false\n" +
          sets(),
      "t.toml");
  EXPECT_EQ(s.method, TuneMethod::kTwiddle);
  EXPECT_EQ(s.budget, 40u);
  EXPECT_EQ(s.validation_every, 1u);  // the default: every batch
  ASSERT_EQ(s.weights.size(), 2u);
  EXPECT_EQ(s.weights[0].name, "overlap_hdv");  // weights.toml order
  EXPECT_FALSE(s.weights[1].log);
  EXPECT_EQ(s.checks, ChecksMode::kConstraint);
  EXPECT_FALSE(s.twiddle_stochastic);
}

// What may be tuned comes from the parameter registry: the IV.C.2 remedies in [planner]
// are, III.I's constraints and the optimiser's mechanics are not, and the default set
// leaves them out too.
TEST(TuneSpec, TunableParametersComeFromTheRegistry) {
  const auto s = parse_tune_spec(
      "[weights]\nstickiness = { min = 0.1, max = 10 }\nlane_priority = { min = 0, max = 4, "
      "scale = \"linear\" }\nprogress = { min = 0.1, max = 10 }\n" +
          sets(),
      "t.toml");
  ASSERT_EQ(s.weights.size(), 3u);
  EXPECT_EQ(s.weights[0].name, "progress");  // the registry's (weights.toml's) order
  EXPECT_EQ(s.weights[1].name, "stickiness");
  EXPECT_EQ(s.weights[2].name, "lane_priority");
  for (const char* fixed : {"max_braking_decel", "max_evaluations", "halting"}) {
    EXPECT_NE(error_of(std::string("[weights]\n") + fixed + " = { min = 1, max = 2 }\n" + sets())
                  .find(std::string("'") + fixed + "' is not a tunable weight"),
              std::string::npos)
        << fixed;
  }
  for (const auto& w : parse_tune_spec(sets(), "t.toml").weights) {
    EXPECT_NE(w.name, "constraint_violation");
    EXPECT_NE(w.name, "overlap_max_distance_m");
  }
}

TEST(TuneSpec, BadInputIsOneLineNamingTheFile) {
  {
    const auto e = error_of("method = \"sgd\"\n" + sets());
    EXPECT_NE(e.find("t.toml:1:"), std::string::npos) << e;
    EXPECT_NE(e.find("unknown method 'sgd'"), std::string::npos) << e;
  }
  EXPECT_NE(error_of("[weights]\nbogus = { min = 1, max = 2 }\n" + sets())
                .find("'bogus' is not a tunable weight"),
            std::string::npos);
  EXPECT_NE(error_of("[weights]\nprogress = { min = 0, max = 2 }\n" + sets())
                .find("log scale needs min > 0"),
            std::string::npos);
  EXPECT_NE(error_of("[weights]\nprogress = { min = 3, max = 2 }\n" + sets())
                .find("max must be above min"),
            std::string::npos);
  EXPECT_NE(
      error_of("[weights]\nprogress = { min = 1, max = 2e10 }\n" + sets()).find("progress.max"),
      std::string::npos);
  EXPECT_NE(error_of("budget = 0\n" + sets()).find("'budget'"), std::string::npos);
  EXPECT_NE(error_of("validation_every = 0\n" + sets()).find("t.toml:1:"), std::string::npos);
  EXPECT_NE(error_of("[validation]\ngenerate = { count = 1 }\n").find("needs a [training] table"),
            std::string::npos);
  EXPECT_NE(error_of("[training]\nscenarios = [\"/nonexistent/x.toml\"]\n[validation]\ngenerate = "
                     "{ count = 1 }\n")
                .find("no scenario file"),
            std::string::npos);
  EXPECT_NE(error_of("typo = 1\n" + sets()).find("unknown key 'typo'"), std::string::npos);
  EXPECT_NE(
      error_of("[objective]\nchecks = \"maybe\"\n" + sets()).find("off, penalty or constraint"),
      std::string::npos);
  EXPECT_NE(error_of("method = \n").find("t.toml:1:"), std::string::npos);
}

TEST(TuneSpec, TheShippedQuickSpecLoads) {
  const auto s = load_tune_spec(std::string(DVP_SOURCE_DIR) + "/experiments/tune_quick.toml");
  EXPECT_EQ(s.name, "tune_quick");
  EXPECT_EQ(s.weights.size(), 8u);
  EXPECT_EQ(*s.training.generate_count, 4u);
  EXPECT_NE(s.training.generate_seed, s.validation.generate_seed);  // separate sets
  EXPECT_EQ(s.training.overrides, (std::vector<std::string>{"profile=paper", "duration_s=2"}));
  EXPECT_EQ(s.collision_penalty, 100.0);
}

TEST(TuneSpec, TheShippedSpecsBehindTheResultsLoad) {
  const auto s = load_tune_spec(std::string(DVP_SOURCE_DIR) + "/experiments/tune.toml");
  EXPECT_EQ(s.budget, 1024u);
  EXPECT_EQ(s.validation_every, 256u);
  EXPECT_EQ(*s.validation.generate_count, 100u);
  EXPECT_NE(s.training.generate_seed, s.validation.generate_seed);
  const auto c = load_tune_spec(std::string(DVP_SOURCE_DIR) + "/experiments/tune_checks.toml");
  EXPECT_EQ(c.checks, ChecksMode::kConstraint);
  EXPECT_EQ(c.budget, 704u);
  EXPECT_EQ(c.training.files.size(), 6u);  // the six use-cases, whose 29 checks are the constraint
  EXPECT_EQ(c.training.generate_seed, s.training.generate_seed);
  EXPECT_EQ(c.validation.generate_seed, s.validation.generate_seed);
}

TEST(TuneSpec, MethodNamesRoundTrip) {
  for (auto m :
       {TuneMethod::kTwiddle, TuneMethod::kGenetic, TuneMethod::kCmaes, TuneMethod::kRandom}) {
    EXPECT_EQ(parse_method(method_name(m), "x"), m);
  }
  EXPECT_THROW(parse_method("GA", "--method"), InputError);
}

}  // namespace
}  // namespace dvp::pipeline
