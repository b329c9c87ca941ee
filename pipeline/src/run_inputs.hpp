#pragma once
// What decides the runs of a sweep or a tune besides the spec and scenario files: the
// dvp version, the start weights and planner settings (`--weights`), the work limit
// (`--max-work`) and the `--set` overrides. Resumed folders keep a digest of this text
// with their results and refuse to continue under anything else.
#include <fmt/format.h>

#include <string>

#include "dvp/record/parameter_registry.hpp"
#include "dvp/record/record.hpp"
#include "dvp/record/scenario.hpp"

namespace dvp::pipeline {

#ifndef DVP_VERSION
#error "DVP_VERSION is set by pipeline/CMakeLists.txt"
#endif

// As `dvp --version` prints it.
inline std::string dvp_version() {
  return fmt::format("dvp {} (run records {})", DVP_VERSION, record::kRunSchema);
}

// A weights file (weights.toml form) holding every weight and planner setting of `p`.
inline std::string parameters_toml(const record::Parameters& p) {
  std::string out;
  for_each_weight(p.weights, [&](const char* key, const double& v) {
    out += fmt::format("{} = {}\n", key, v);
  });
  out += "\n[planner]\n";
  for_each_planner_setting(
      p.planner, [&](const char* key, const auto& v) { out += fmt::format("{} = {}\n", key, v); });
  return out;
}

inline std::string load_options_text(const record::LoadOptions& load) {
  std::string text = dvp_version() + "\n" + parameters_toml(load.base) +
                     fmt::format("max_work = {}\n", load.max_work);
  for (const auto& o : load.overrides) text += "--set " + o + "\n";
  return text;
}

}  // namespace dvp::pipeline
