#pragma once
// The runs of a sweep (pipeline/sweep.hpp): its scenarios, from the spec's files and
// generated, and every scenario x variant in the sweep's fixed order.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "dvp/pipeline/sweep.hpp"
#include "dvp/record/scenario.hpp"

namespace dvp::pipeline::sweep_internal {

// A scenario of the sweep: a file the spec names, or one generated into DIR/scenarios
// (its text is in memory on every rank, so ranks on other machines need no shared disk).
struct Source {
  std::filesystem::path file;
  std::string name;  // the file's stem: what rows carry
  std::string text;
  bool generated = false;
};

struct PlannedRun {
  std::size_t index = 0;
  const Source* source = nullptr;
  const SweepVariant* variant = nullptr;
  std::vector<std::string> overrides;
};

// The spec's files and its generated scenarios (generated into DIR/scenarios now),
// sorted by name.
std::vector<Source> sweep_sources(const SweepSpec& spec, const SweepOptions& options,
                                  const SweepProgressFn& progress);

// Every source x variant, each loaded once with its overrides to check them; InputError
// for two sources of one name or an override a scenario refuses.
std::vector<PlannedRun> plan_runs(const SweepSpec& spec, const std::vector<Source>& sources,
                                  const SweepOptions& options);

// Run `r`'s scenario with its overrides; an InputError names the variant.
record::Scenario load_run(const SweepSpec& spec, const PlannedRun& r, record::LoadOptions load);

}  // namespace dvp::pipeline::sweep_internal
