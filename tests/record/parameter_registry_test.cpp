// The parameter registry is the one list: docs/parameters.md's table is generated from
// it, scenarios/weights.toml gives every parameter a value inside its range, the loader
// refuses a value outside it, and what the tuner may vary follows it.
#include "dvp/record/parameter_registry.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include "dvp/base/error.hpp"
#include "dvp/record/scenario.hpp"

namespace {

using namespace dvp::record;

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ParameterRegistry, TheDocsTableIsTheGeneratedOne) {
  const std::string page = read_text(DVP_SOURCE_DIR "/docs/parameters.md");
  const std::string begin = "<!-- generated:begin -->\n", end = "<!-- generated:end -->";
  const auto a = page.find(begin), b = page.find(end);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  const std::string table = page.substr(a + begin.size(), b - a - begin.size());
  EXPECT_EQ(table, parameters_markdown())
      << "docs/parameters.md is out of date; put this between its generated markers:\n"
      << parameters_markdown();
}

TEST(ParameterRegistry, KeysAreUniqueAndOnlyDoublesAreTunable) {
  std::set<std::string> seen;
  for (const auto& p : parameter_registry()) {
    EXPECT_TRUE(seen.insert(std::string(p.key) + (p.planner() ? "@planner" : "")).second) << p.key;
    EXPECT_FALSE(p.tunable && p.integer()) << p.key;
    EXPECT_LT(p.range.min, p.range.max) << p.key;
    EXPECT_FALSE(p.doc.empty() || p.unit.empty() || p.paper.empty()) << p.key;
    EXPECT_EQ(find_parameter(p.key, p.planner()), &p);
  }
  EXPECT_EQ(find_parameter("stickiness", false), nullptr);  // a [planner] setting
  EXPECT_NE(find_tunable("stickiness"), nullptr);
  EXPECT_EQ(find_tunable("halting"), nullptr);  // scores runs, plans nothing
  EXPECT_EQ(find_tunable("max_evaluations"), nullptr);
}

// Every parameter has its shipped value in weights.toml, in its block, inside its range.
TEST(ParameterRegistry, TheShippedWeightsFileGivesEveryParameterAValueInItsRange) {
  const toml::table file = toml::parse_file(DVP_SOURCE_DIR "/scenarios/weights.toml");
  const toml::table* planner = file["planner"].as_table();
  ASSERT_NE(planner, nullptr);
  for (const auto& p : parameter_registry()) {
    const toml::node* node = p.planner() ? planner->get(p.key) : file.get(p.key);
    ASSERT_NE(node, nullptr) << p.key << " has no value in scenarios/weights.toml";
    const double v = node->value<double>().value_or(-1e300);
    EXPECT_TRUE(p.range.contains(v)) << p.key << " = " << v;
  }
}

TEST(ParameterRegistry, TheLoaderRefusesAValueOutsideItsRange) {
  for (const auto& p : parameter_registry()) {
    const std::string text = p.planner()
                                 ? fmt::format("[planner]\n{} = {}\n", p.key, p.range.max * 2 + 1)
                                 : fmt::format("{} = {}\n", p.key, p.range.max * 2 + 1);
    EXPECT_THROW((void)parse_parameters(text, "w.toml", Parameters{}), dvp::InputError) << p.key;
  }
}

}  // namespace
