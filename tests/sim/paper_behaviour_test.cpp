// Acceptance: every shipped scenario file (scenarios/, its subfolders included) declares
// the paper's qualitative results as [[expect]] criteria, and each criterion holds on
// the run the simulator produces in-process from that file. A new scenario file is
// covered as soon as it is shipped.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "dvp/record/criteria.hpp"
#include "dvp/sim/simulator.hpp"
#include "record_names.hpp"

namespace dvp::sim {
namespace {

namespace fs = std::filesystem;

const fs::path kScenarios = DVP_SOURCE_DIR "/scenarios";

// Every scenario file shipped (weights.toml is the default weight set, not a scenario),
// as a path relative to scenarios/.
std::vector<std::string> shipped_scenarios() {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(kScenarios)) {
    if (e.is_regular_file() && e.path().extension() == ".toml" &&
        e.path().filename() != "weights.toml")
      out.push_back(fs::relative(e.path(), kScenarios).generic_string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> with_criteria() {
  std::vector<std::string> out;
  for (const auto& f : shipped_scenarios()) {
    if (!load_scenario(kScenarios / f).expect.empty()) out.push_back(f);
  }
  return out;
}

TEST(PaperBehaviour, EveryShippedScenarioDeclaresCriteria) {
  for (const auto& f : shipped_scenarios())
    EXPECT_FALSE(load_scenario(kScenarios / f).expect.empty()) << f;
}

class PaperBehaviour : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperBehaviour, Holds) {
  const auto run = simulate(load_scenario(kScenarios / GetParam()), {2});
  for (const auto& r : evaluate_criteria(run)) {
    // An open criterion (a known deviation, docs/results/fidelity.md) must still fail:
    // once it holds, its note goes.
    EXPECT_TRUE(r.accepted()) << GetParam() << ": " << r.description << " - measured " << r.measured
                              << (r.open.empty() ? ""
                                                 : "\n  holds now: remove its open note: " + r.open)
                              << (r.detail.empty() ? "" : " (" + r.detail + ")")
                              << "\n  paper: " << r.paper;
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, PaperBehaviour, ::testing::ValuesIn(with_criteria()),
                         [](const auto& info) {
                           std::string name =
                               info.param.substr(0, info.param.size() - 5);  // without ".toml"
                           std::replace_if(
                               name.begin(), name.end(),
                               [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); },
                               '_');
                           return name;
                         });

}  // namespace
}  // namespace dvp::sim
