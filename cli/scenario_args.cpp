#include "scenario_args.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "dvp/base/error.hpp"

namespace dvp::cli {

sim::Scenario load_scenario_with_weights(const std::string& scenario, const std::string& weights_file) {
  sim::Weights base = sim::default_weights();
  if (!weights_file.empty()) {
    std::ifstream in(weights_file, std::ios::binary);
    if (!in) throw InputError(weights_file, "cannot open weight file (missing or unreadable)");
    std::stringstream text;
    text << in.rdbuf();
    base = sim::parse_weights(text.str(), weights_file, base);
  }
  return sim::load_scenario(scenario, base);
}

std::string outcome_line(const sim::RunRecord& r) {
  std::string kept;
  int lane_changes = 0;
  const auto& first = r.steps.front().vehicles;
  const auto& last = r.steps.back().vehicles;
  const double lw = r.scenario.road.lane_width_m;
  for (std::size_t i = 0; i < first.size(); ++i) {
    if (first[i].spec.kind != sim::VehicleKind::kMev) continue;
    const double v0 = first[i].state.speed;
    kept += fmt::format(" {} {:.0f}%", first[i].spec.id, v0 > 0 ? 100.0 * last[i].state.speed / v0 : 100.0);
    lane_changes += std::floor(first[i].state.y / lw) != std::floor(last[i].state.y / lw);
  }
  return fmt::format("{}: collisions {}, speed kept{}, lane changes {}, score {:.2f}", r.scenario.name,
                     r.collisions.size(), kept, lane_changes, r.outcome.score);
}

}  // namespace dvp::cli

namespace dvp::cli {
std::vector<std::string> builtin_suite() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(DVP_SOURCE_DIR "/scenarios")) {
    if (e.path().extension() == ".toml" && e.path().filename() != "weights.toml") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}
}  // namespace dvp::cli
