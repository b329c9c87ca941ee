// The scenarios and runs of a sweep, in its fixed order (sweep_plan.hpp).
#include "sweep_plan.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "dvp/base/error.hpp"
#include "dvp/pipeline/generate.hpp"

namespace dvp::pipeline::sweep_internal {

std::vector<Source> sweep_sources(const SweepSpec& spec, const SweepOptions& options,
                                  const SweepProgressFn& progress) {
  std::vector<Source> sources;
  for (const auto& f : spec.scenarios) sources.push_back({f, f.stem().string(), {}, false});
  if (spec.generate_count) {
    GenerateOptions g;
    g.count = *spec.generate_count;
    g.seed = spec.generate_seed;
    g.style = spec.generate_style;
    g.out_dir = options.out_dir / "scenarios";
    g.jobs = options.jobs;
    std::size_t kept = 0;
    generate_scenarios(g, [&](const GeneratedFile& f) {
      sources.push_back({f.file, f.file.stem().string(), f.toml_text, true});
      if (progress) progress({"generate", ++kept, *spec.generate_count, f.file.stem().string()});
    });
  }
  // Sorted by the scenario's name (its file stem), which is what the rows carry.
  std::sort(sources.begin(), sources.end(), [](const Source& a, const Source& b) {
    return a.name != b.name ? a.name < b.name : a.file < b.file;
  });
  return sources;
}

std::vector<PlannedRun> plan_runs(const SweepSpec& spec, const std::vector<Source>& sources,
                                  const SweepOptions& options) {
  for (std::size_t i = 1; i < sources.size(); ++i) {
    if (sources[i].name == sources[i - 1].name) {
      throw InputError(spec.file.string(),
                       fmt::format("two scenarios named '{}': {} and {}", sources[i].name,
                                   sources[i - 1].file.string(), sources[i].file.string()));
    }
  }
  std::vector<PlannedRun> runs;
  for (const auto& src : sources) {
    for (const auto& v : spec.variants) {
      PlannedRun r{runs.size(), &src, &v, options.load.overrides};
      r.overrides.insert(r.overrides.end(), v.overrides.begin(), v.overrides.end());
      (void)load_run(spec, r, options.load);
      runs.push_back(std::move(r));
    }
  }
  return runs;
}

record::Scenario load_run(const SweepSpec& spec, const PlannedRun& r, record::LoadOptions load) {
  load.overrides = r.overrides;
  try {
    return r.source->generated
               ? record::parse_scenario_text(r.source->text, r.source->file.string(), load)
               : record::load_scenario(r.source->file, load);
  } catch (const InputError& e) {
    // Name the variant whose overrides were applied (the message names the override).
    throw InputError(fmt::format("{} [variants.{}]", spec.file.string(), r.variant->name),
                     e.what());
  }
}

}  // namespace dvp::pipeline::sweep_internal
