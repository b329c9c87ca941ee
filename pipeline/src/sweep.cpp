#include "dvp/pipeline/sweep.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/digest.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/whole_file.hpp"
#include "dvp/pipeline/batch.hpp"
#include "dvp/pipeline/generate.hpp"
#include "dvp/pipeline/ranks.hpp"
#include "dvp/pipeline/report.hpp"
#include "dvp/record/collision_class.hpp"
#include "dvp/record/criteria.hpp"
#include "dvp/reports/metrics.hpp"
#include "dvp/sim/simulator.hpp"
#include "make_dir.hpp"
#include "run_inputs.hpp"
#include "side_json.hpp"
#include "spec_files.hpp"

namespace dvp::pipeline {
namespace fs = std::filesystem;
using reports::SweepRow;

namespace {

// Version 2: with the digest of the sweep's inputs, which every run file carries too.
constexpr const char* kManifestSchema = "dvpsim.sweep/2";
constexpr std::uint64_t kMaxGenerated = 10000;

std::string value_text(const toml::node& node) {
  if (auto s = node.value_exact<std::string>())
    return *s;  // a bare word: --set takes it as a string
  std::ostringstream os;
  node.visit([&](const auto& v) { os << v; });
  return os.str();
}

// In file order (toml++ keeps a table's keys sorted), so overrides apply as written.
void flatten(const toml::table& table, const std::string& prefix, const fs::path& file,
             std::vector<std::pair<toml::source_position, std::string>>& out) {
  for (const auto& [key, node] : table) {
    const std::string path =
        prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const auto* t = node.as_table()) {
      flatten(*t, path, file, out);
    } else {
      if (node.is_array_of_tables())
        fail_at(file, node, fmt::format("'{}': arrays of tables cannot be set", path));
      out.emplace_back(key.source().begin, path + "=" + value_text(node));
    }
  }
}

nlohmann::json row_json(const SweepRow& r, const std::vector<std::string>& overrides) {
  auto num = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  };
  return {{"index", r.index},
          {"scenario", r.scenario},
          {"variant", r.variant},
          {"overrides", overrides},
          {"mevs", r.mevs},
          {"hdvs", r.hdvs},
          {"collisions", r.collisions},
          {"mev_collisions", r.mev_collisions},
          {"collision_cost", r.collision_cost},
          {"halting_cost", r.halting_cost},
          {"score", r.score},
          {"min_gap_m", num(r.min_gap_m)},
          {"mean_speed_kept",
           r.mean_speed_kept ? nlohmann::json(*r.mean_speed_kept) : nlohmann::json(nullptr)},
          {"lane_changes", r.lane_changes},
          {"wall_s", r.wall_s},
          {"avoidable_collisions", r.avoidable_collisions},
          {"mev_mev_collisions", r.mev_mev_collisions},
          {"other_mev_collisions", r.other_mev_collisions},
          {"max_plan_flips", r.max_plan_flips},
          {"mevs_passed", r.mevs_passed},
          {"lost_messages", r.lost_messages},
          {"criteria_passed", r.criteria_passed},
          {"criteria_failed", r.criteria_failed},
          {"stranded_mevs", r.stranded_mevs},
          {"min_ttc_s", r.min_ttc_s ? nlohmann::json(*r.min_ttc_s) : nlohmann::json(nullptr)},
          {"min_thw_s", r.min_thw_s ? nlohmann::json(*r.min_thw_s) : nlohmann::json(nullptr)},
          {"ttc_below_s", r.ttc_below_s}};
}

SweepRow row_from_json(const nlohmann::json& j) {
  SweepRow r;
  r.index = j.at("index").get<std::size_t>();
  r.scenario = j.at("scenario").get<std::string>();
  r.variant = j.at("variant").get<std::string>();
  r.mevs = j.at("mevs").get<int>();
  r.hdvs = j.at("hdvs").get<int>();
  r.collisions = j.at("collisions").get<int>();
  r.mev_collisions = j.at("mev_collisions").get<int>();
  r.collision_cost = j.at("collision_cost").get<double>();
  r.halting_cost = j.at("halting_cost").get<double>();
  r.score = j.at("score").get<double>();
  r.min_gap_m = j.at("min_gap_m").is_null() ? INFINITY : j.at("min_gap_m").get<double>();
  if (!j.at("mean_speed_kept").is_null()) r.mean_speed_kept = j.at("mean_speed_kept").get<double>();
  r.lane_changes = j.at("lane_changes").get<int>();
  r.wall_s = j.at("wall_s").get<double>();
  r.avoidable_collisions = j.at("avoidable_collisions").get<int>();
  r.mev_mev_collisions = j.at("mev_mev_collisions").get<int>();
  r.other_mev_collisions = j.at("other_mev_collisions").get<int>();
  r.max_plan_flips = j.at("max_plan_flips").get<int>();
  r.mevs_passed = j.at("mevs_passed").get<int>();
  r.lost_messages = j.at("lost_messages").get<long>();
  r.criteria_passed = j.at("criteria_passed").get<int>();
  r.criteria_failed = j.at("criteria_failed").get<int>();
  r.stranded_mevs = j.at("stranded_mevs").get<int>();
  // Rows kept by a sweep from before the criticality measures have none.
  if (j.contains("min_ttc_s") && !j.at("min_ttc_s").is_null())
    r.min_ttc_s = j.at("min_ttc_s").get<double>();
  if (j.contains("min_thw_s") && !j.at("min_thw_s").is_null())
    r.min_thw_s = j.at("min_thw_s").get<double>();
  if (j.contains("ttc_below_s")) r.ttc_below_s = j.at("ttc_below_s").get<double>();
  return r;
}

// A run file: the row and its overrides, the digest of the inputs of the sweep that ran
// it, and a digest of all that, so a file edited since is told from one dvp wrote.
std::string run_file_text(const std::string& row_text, const std::string& inputs) {
  nlohmann::json j = nlohmann::json::parse(row_text);
  j["inputs"] = inputs;
  j["digest"] = digest_hex(j.dump());
  return j.dump() + "\n";
}

using StoredRun = SweepRunFile;

StoredRun read_run_file(const fs::path& file) {
  return parse_sweep_run_file(read_whole_file(file, "sweep run file", kMaxRunFileBytes),
                              file.string());
}

fs::path run_file(const fs::path& dir, std::size_t index) {
  return dir / "runs" / fmt::format("{}.json", index);
}

// A scenario of the sweep: a file the spec names, or one generated into DIR/scenarios
// (its text is in memory on every rank, so ranks on other machines need no shared disk).
struct Source {
  fs::path file;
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

// DIR/runs holds this shard's runs only (merge takes every file there): the files of
// other shards or of runs the sweep does not have go. This shard's own are kept, to be
// resumed or overwritten as their runs finish (through a symbolic link, which stays one);
// until then one of another sweep is told by the inputs digest it carries.
void remove_stale_runs(const fs::path& dir, const std::vector<const PlannedRun*>& mine) {
  std::set<std::string> keep;
  for (const PlannedRun* r : mine) keep.insert(run_file(dir, r->index).filename().string());
  std::vector<fs::path> stale;
  for (const auto& e : fs::directory_iterator(dir / "runs")) {
    const std::string n = e.path().filename().string();
    std::error_code ec;
    if (!e.is_directory(ec) && e.path().extension() == ".json" && !keep.count(n))
      stale.push_back(e.path());
  }
  for (const auto& f : stale) fs::remove(f);
}

// The digest of everything that decides the sweep's runs: the spec, the bytes of every
// scenario file it names, --weights, --max-work, --set and the dvp version (which with
// the spec's count and seed decides the generated scenarios).
std::string inputs_digest(const SweepSpec& spec, const SweepOptions& options) {
  std::string text = spec.text + "\n--\n" + load_options_text(options.load);
  for (const auto& f : spec.scenarios)
    text += "\n--\n" + f.string() + "\n" + read_whole_file(f, "scenario file", kMaxTomlFileBytes);
  return digest_hex(text);
}

// Runs `check` on rank 0 alone (it reads DIR, which the other ranks may not see); an
// InputError from it is thrown on every rank, so all stop with the same line.
void check_on_rank_zero(const std::function<void()>& check) {
  std::string refused;
  if (ranks().primary()) {
    try {
      check();
    } catch (const InputError& e) {
      if (ranks().size == 1) throw;
      refused = e.what();
    }
  }
  if (ranks().size > 1) {
    const std::string first = allgather(refused).front();
    if (!first.empty()) throw InputError(InputError::Relayed{}, first);
  }
}

// --resume continues only a sweep of the same inputs: DIR/sweep.json, if there, must be
// of this dvp and carry their digest.
void check_resumable(const fs::path& dir, const std::string& inputs) {
  const fs::path file = dir / "sweep.json";
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(file, ec))) return;
  nlohmann::json manifest;
  try {
    manifest = read_side_json(file, "sweep manifest");
    (void)manifest.at("schema");
  } catch (const InputError&) {
    throw;
  } catch (const std::exception&) {
    throw InputError(file.string(), "not a sweep manifest (written by dvp sweep)");
  }
  if (manifest["schema"] != kManifestSchema) {
    throw InputError(file.string(),
                     fmt::format("schema {}, not {}: written by another dvp version; use a fresh "
                                 "folder or drop --resume",
                                 manifest["schema"].dump(), kManifestSchema));
  }
  if (!manifest.contains("inputs") || manifest["inputs"] != inputs) {
    throw InputError(file.string(),
                     "the sweep ran with another spec, scenario file, --weights, --set, --max-work "
                     "or dvp version; use a fresh folder or drop --resume");
  }
}

// Run `r`'s row as DIR/runs keeps it, or nothing when the file is missing or holds a run
// of other inputs (it is then run again). InputError for a file dvp did not write so.
std::optional<SweepRow> resumed_row(const fs::path& file, const PlannedRun& r,
                                    const std::string& inputs) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(file, ec))) return std::nullopt;
  const StoredRun stored = read_run_file(file);
  if (stored.inputs != inputs) return std::nullopt;
  const SweepRow& row = stored.row;
  if (row.index != r.index || row.scenario != r.source->name || row.variant != r.variant->name ||
      stored.overrides != r.overrides) {
    throw InputError(
        file.string(),
        fmt::format("holds run {} ({} {}), not run {} ({} {}); delete it to run it again",
                    row.index, row.scenario, row.variant, r.index, r.source->name,
                    r.variant->name));
  }
  return row;
}

SweepRow row_of(const PlannedRun& run, const record::RunRecord& record, double wall_s) {
  const reports::RunMetrics m = reports::compute_metrics(record);
  SweepRow r;
  r.index = run.index;
  r.scenario = run.source->name;
  r.variant = run.variant->name;
  r.mevs = m.mevs;
  r.hdvs = m.hdvs;
  r.collisions = m.collisions;
  for (const auto& c : record::classify_collisions(record)) {
    ++r.mev_collisions;
    switch (c.kind) {
      case record::CollisionClass::kAvoidableByBraking:
        ++r.avoidable_collisions;
        break;
      case record::CollisionClass::kMevMev:
        ++r.mev_mev_collisions;
        break;
      case record::CollisionClass::kOther:
        ++r.other_mev_collisions;
        break;
    }
  }
  r.collision_cost = record.outcome.collision_cost;
  r.halting_cost = record.outcome.halting_cost;
  r.score = record.outcome.score;
  r.min_gap_m = m.min_separation.gap_m;
  double sum = 0.0;
  int n = 0;
  for (const auto& mev : m.mev) {
    if (mev.speed_kept) {
      sum += *mev.speed_kept;
      ++n;
    }
  }
  if (n > 0) r.mean_speed_kept = sum / n;
  r.lane_changes = m.lane_changes;
  r.max_plan_flips = m.max_plan_flips;
  r.mevs_passed = m.mevs_passed;
  r.lost_messages = m.lost_messages;
  for (const auto& c : record::evaluate_criteria(record))
    ++(c.pass ? r.criteria_passed : r.criteria_failed);
  r.stranded_mevs = static_cast<int>(record::stranded_mevs(record).size());
  r.min_ttc_s = m.criticality.min_ttc_s;
  r.min_thw_s = m.criticality.min_thw_s;
  r.ttc_below_s = m.criticality.ttc_below_s;
  r.wall_s = wall_s;
  return r;
}

// What `dvp sweep merge` checks shards against and where it finds each scenario:
// generated ones relative to the sweep folder (each shard has its own copy).
nlohmann::json manifest_json(const SweepSpec& spec, const std::vector<Source>& sources,
                             const std::vector<PlannedRun>& runs, const std::string& inputs) {
  nlohmann::json variants = nlohmann::json::array(), list = nlohmann::json::array();
  nlohmann::json files = nlohmann::json::object();
  for (const auto& v : spec.variants) variants.push_back(v.name);
  for (const auto& r : runs) list.push_back({r.source->name, r.variant->name});
  for (const auto& src : sources) {
    files[src.name] =
        src.generated ? nlohmann::json{{"generated", "scenarios/" + src.file.filename().string()}}
                      : nlohmann::json{{"file", src.file.string()}};
  }
  return {{"schema", kManifestSchema}, {"name", spec.name}, {"variants", variants}, {"runs", list},
          {"sources", files},          {"inputs", inputs}};
}

// The `worst` runs by score, the runs with a collision braking would have avoided, and
// the first `worst` scenarios each pair of variants disagrees on, simulated again and written
// through the report pipeline as use-case pages (video, plots, key frames) beside index.html:
// DIR/run-<index>.html. A run that comes out different from its row (merge given other --weights
// than the shards had) is an error, not a page that contradicts the table.
std::map<std::size_t, std::string> write_worst_pages(
    const fs::path& dir, const std::vector<SweepRow>& rows,
    const std::vector<std::string>& variants, const std::map<std::string, fs::path>& files,
    const std::vector<std::vector<std::string>>& overrides, const SweepOptions& options,
    const SweepProgressFn& progress) {
  std::map<std::size_t, std::string> links;
  // The worst runs, then for each pair of variants the first scenarios they disagree
  // on, each way: both runs, the collision and the one that avoided it.
  std::vector<std::size_t> worst = reports::worst_runs(rows, options.worst);
  // Every run with a collision braking would have avoided gets its page (video),
  // as many as the page lists.
  for (const std::size_t r : reports::avoidable_runs(rows, reports::kListedRuns)) {
    if (std::find(worst.begin(), worst.end(), r) == worst.end()) worst.push_back(r);
  }
  for (std::size_t i = 0; i < variants.size(); ++i) {
    for (std::size_t j = 0; j < variants.size(); ++j) {
      if (i == j) continue;
      const auto list = reports::disagreements(rows, variants[i], variants[j]);
      for (std::size_t k = 0; k < list.size() && k < options.worst; ++k) {
        for (const std::size_t r : {list[k].collided, list[k].avoided}) {
          if (std::find(worst.begin(), worst.end(), r) == worst.end()) worst.push_back(r);
        }
      }
    }
  }
  ReportOptions report;
  report.out_dir = dir;
  report.back_label = "the sweep";
  std::size_t k = 0;
  for (const std::size_t w : worst) {
    const SweepRow& row = rows[w];
    record::LoadOptions load = options.load;
    load.overrides = overrides[w];
    const fs::path& file = files.at(row.scenario);
    const record::RunRecord record = sim::simulate(record::load_scenario(file, load), {1});
    if (!(record.outcome.score == row.score)) {
      throw InputError(
          file.string(),
          fmt::format("run {} ({} {}) scores {} now, {} in the sweep: give the same "
                      "--weights and --max-work as the sweep had",
                      row.index, row.scenario, row.variant, record.outcome.score, row.score));
    }
    const std::string stem = fmt::format("run-{}", row.index);
    report.variant = row.variant;
    if (!overrides[w].empty())
      report.variant += ": " + fmt::format("{}", fmt::join(overrides[w], ", "));
    report_use_case(record, file.string(), stem, report);
    links[row.index] = stem + ".html";
    if (progress)
      progress({"page", ++k, worst.size(), fmt::format("{} {}", row.scenario, row.variant)});
  }
  return links;
}

void write_outputs(const fs::path& dir, const std::string& name,
                   const std::vector<std::string>& variants,
                   const std::map<std::string, fs::path>& files,
                   const std::vector<std::vector<std::string>>& overrides,
                   const SweepOptions& options, SweepResult& result,
                   const SweepProgressFn& progress) {
  result.summary = reports::summarize_sweep(name, variants, result.rows);
  const auto links =
      write_worst_pages(dir, result.rows, variants, files, overrides, options, progress);
  write_file_atomically(dir / "results.csv", reports::sweep_csv(result.rows));
  write_file_atomically(dir / "summary.json", reports::sweep_summary_json(result.summary));
  write_file_atomically(dir / reports::kCollisionRatePlot,
                        reports::collision_rate_svg(result.summary));
  write_file_atomically(dir / reports::kHaltingCostPlot,
                        reports::halting_cost_svg(result.summary, result.rows));
  write_file_atomically(dir / "index.html",
                        reports::sweep_page(result.summary, result.rows, options.worst, links));
}

}  // namespace

SweepRunFile parse_sweep_run_file(const std::string& text, const std::string& where) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
    const std::string digest = j.at("digest").get<std::string>();
    j.erase("digest");
    if (digest != digest_hex(j.dump())) {
      throw InputError(
          where,
          "does not match its digest (edited since dvp wrote it); delete it to run it again");
    }
    return {row_from_json(j), j.at("overrides").get<std::vector<std::string>>(),
            j.at("inputs").get<std::string>()};
  } catch (const InputError&) {
    throw;
  } catch (const std::exception&) {
    throw InputError(where,
                     "not a sweep run file (written by dvp sweep); delete it to run it again");
  }
}

SweepSpec parse_sweep_spec(const std::string& text, const fs::path& file) {
  toml::table root;
  try {
    root = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw InputError(
        fmt::format("{}:{}:{}", file.string(), e.source().begin.line, e.source().begin.column),
        std::string(e.description()));
  }
  SweepSpec spec;
  spec.file = file;
  spec.text = text;
  spec.name = file.stem().string();
  std::vector<fs::path> files;
  bool have_scenarios = false;
  for (const auto& [key, node] : root) {
    const std::string k(key.str());
    if (k == "name") {
      auto s = node.value_exact<std::string>();
      if (!s || s->empty() || has_control_character(*s))
        fail_at(file, node, "'name' must be a non-empty string");
      spec.name = *s;
    } else if (k == "scenarios") {
      const auto* arr = node.as_array();
      if (!arr) fail_at(file, node, "'scenarios' must be an array of file names or globs");
      have_scenarios = true;
      for (const auto& e : *arr) {
        auto s = e.value_exact<std::string>();
        if (!s) fail_at(file, e, "'scenarios' entries must be strings");
        for (auto& f : resolve_scenario_entry(file, e, *s)) files.push_back(std::move(f));
      }
    } else if (k == "generate") {
      const auto* t = node.as_table();
      if (!t) fail_at(file, node, "'generate' must be a table");
      spec.generate_count = 0;
      bool have_count = false;
      for (const auto& [gk, gn] : *t) {
        const std::string g(gk.str());
        auto i = gn.value_exact<std::int64_t>();
        if (g == "count") {
          if (!i || *i < 1 || static_cast<std::uint64_t>(*i) > kMaxGenerated)
            fail_at(file, gn, fmt::format("'count' must be an integer in 1..{}", kMaxGenerated));
          spec.generate_count = static_cast<std::uint64_t>(*i);
          have_count = true;
        } else if (g == "seed") {
          if (!i || *i < 0) fail_at(file, gn, "'seed' must be an integer >= 0");
          spec.generate_seed = static_cast<std::uint64_t>(*i);
        } else if (g == "style") {
          const auto style = record::generator_style_named(gn.value_or(std::string()));
          if (!style) fail_at(file, gn, "'style' must be \"default\" or \"dense\"");
          spec.generate_style = *style;
        } else {
          fail_at(file, gk,
                  fmt::format("unknown key 'generate.{}' (expected count, seed, style)", g));
        }
      }
      if (!have_count) fail_at(file, node, "'generate' needs a count");
    } else if (k == "variants") {
      const auto* t = node.as_table();
      if (!t) fail_at(file, node, "'variants' must be a table of tables");
      // toml++ keeps tables sorted by key; the spec order is the order in the file.
      std::vector<std::pair<toml::source_position, SweepVariant>> ordered;
      for (const auto& [vk, vn] : *t) {
        const auto* vt = vn.as_table();
        const std::string vname(vk.str());
        if (!vt)
          fail_at(file, vn, fmt::format("variant '{}' must be a table of PATH = VALUE", vname));
        if (vname.empty() || has_control_character(vname))
          fail_at(file, vn, "a variant name must be printable");
        SweepVariant v;
        v.name = vname;
        std::vector<std::pair<toml::source_position, std::string>> sets;
        flatten(*vt, "", file, sets);
        std::stable_sort(sets.begin(), sets.end(), [](const auto& a, const auto& b) {
          return a.first.line != b.first.line ? a.first.line < b.first.line
                                              : a.first.column < b.first.column;
        });
        for (auto& [pos, text] : sets) v.overrides.push_back(std::move(text));
        ordered.emplace_back(vk.source().begin, std::move(v));
      }
      std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
        return a.first.line != b.first.line ? a.first.line < b.first.line
                                            : a.first.column < b.first.column;
      });
      for (auto& [pos, v] : ordered) spec.variants.push_back(std::move(v));
    } else {
      fail_at(file, key,
              fmt::format("unknown key '{}' (expected name, scenarios, generate, variants)", k));
    }
  }
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  spec.scenarios = std::move(files);
  if (spec.scenarios.empty() && !spec.generate_count) {
    throw InputError(file.string(), have_scenarios
                                        ? "'scenarios' is empty and nothing is generated"
                                        : "no scenarios (give 'scenarios' or [generate])");
  }
  if (spec.variants.empty())
    throw InputError(file.string(), "no variants (add at least one [variants.NAME] table)");
  // Checked before any scenario is generated or loaded.
  const std::uint64_t scenarios = spec.scenarios.size() + spec.generate_count.value_or(0);
  if (scenarios * spec.variants.size() > kMaxSweepRuns) {
    throw InputError(
        file.string(),
        fmt::format("{} scenarios x {} variants make {} runs, more than the {} a sweep may "
                    "have; split it into several specs",
                    scenarios, spec.variants.size(), scenarios * spec.variants.size(),
                    kMaxSweepRuns));
  }
  return spec;
}

SweepSpec load_sweep_spec(const fs::path& file) {
  return parse_sweep_spec(read_whole_file(file, "sweep spec", kMaxTomlFileBytes), file);
}

std::pair<std::size_t, std::size_t> parse_shard(const std::string& text) {
  std::size_t i = 0, n = 0;
  char slash = 0;
  std::istringstream in(text);
  std::string rest;
  if (text.find_first_not_of("0123456789/") != std::string::npos || !(in >> i >> slash >> n) ||
      slash != '/' || (in >> rest) || n < 1 || i > n || n > 100000) {
    throw InputError("--shard",
                     fmt::format("expected i/n with 1 <= i <= n <= 100000, got '{}'", text));
  }
  // Shards count from 1, as Playwright's, Jest's and Vitest's --shard do.
  if (i == 0)
    throw InputError("--shard",
                     fmt::format("shards count from 1 (1/{} is the first), got '{}'", n, text));
  return {i - 1, n};
}

SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options,
                      const SweepProgressFn& progress) {
  const bool primary = ranks().primary();
  // Bad input (two scenarios of one name, an override a scenario refuses) is found before
  // sweep.json and runs/ are written; a folder this sweep made for its generated
  // scenarios goes with it.
  std::error_code ec;
  const bool existed = fs::exists(options.out_dir, ec);
  // --resume is refused before anything is generated into DIR.
  const std::string inputs = inputs_digest(spec, options);
  if (options.resume) check_on_rank_zero([&] { check_resumable(options.out_dir, inputs); });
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
  std::vector<PlannedRun> runs;
  try {
    for (std::size_t i = 1; i < sources.size(); ++i) {
      if (sources[i].name == sources[i - 1].name) {
        throw InputError(spec.file.string(),
                         fmt::format("two scenarios named '{}': {} and {}", sources[i].name,
                                     sources[i - 1].file.string(), sources[i].file.string()));
      }
    }
    for (const auto& src : sources) {
      for (const auto& v : spec.variants) {
        PlannedRun r{runs.size(), &src, &v, options.load.overrides};
        r.overrides.insert(r.overrides.end(), v.overrides.begin(), v.overrides.end());
        (void)load_run(spec, r, options.load);
        runs.push_back(std::move(r));
      }
    }
  } catch (const InputError&) {
    if (primary && !existed) fs::remove_all(options.out_dir, ec);
    throw;
  }
  SweepResult result;
  result.total = runs.size();
  // This shard's runs. With --resume rank 0 reads back the ones already done, and the
  // other ranks (perhaps on machines without that disk) take its list of what is left,
  // or its refusal, so all run the same batch or stop with the same line.
  std::vector<std::optional<SweepRow>> rows;
  std::vector<const PlannedRun*> mine;
  for (const auto& r : runs) {
    if (r.index % options.shard_count != options.shard_index) continue;
    mine.push_back(&r);
    rows.emplace_back();
  }
  std::vector<std::size_t> todo;  // positions in `mine`
  check_on_rank_zero([&] {
    for (std::size_t m = 0; m < mine.size(); ++m) {
      if (options.resume) {
        rows[m] = resumed_row(run_file(options.out_dir, mine[m]->index), *mine[m], inputs);
        if (rows[m]) continue;
      }
      todo.push_back(m);
    }
    make_dir(options.out_dir);
    make_dir(options.out_dir / "runs");
    write_file_atomically(options.out_dir / "sweep.json",
                          manifest_json(spec, sources, runs, inputs).dump(1) + "\n");
    remove_stale_runs(options.out_dir, mine);
  });
  if (ranks().size > 1) {
    nlohmann::json left = todo;
    todo = nlohmann::json::parse(allgather(left.dump()).front()).get<std::vector<std::size_t>>();
  }
  result.resumed = mine.size() - todo.size();
  // Every scenario x variant to run is loaded first, so a bad override is reported
  // before anything runs (and always the same one, on every rank).
  std::vector<record::Scenario> scenarios;
  scenarios.reserve(todo.size());
  for (const std::size_t m : todo) scenarios.push_back(load_run(spec, *mine[m], options.load));
  if (result.resumed > 0 && progress)
    progress({"resume", result.resumed, mine.size(), options.out_dir.string()});

  // In chunks, so rank 0 has every rank's finished runs on disk (for --resume) after each.
  const std::size_t chunk =
      std::max<std::size_t>(64, 16 * static_cast<std::size_t>(ranks().size) *
                                    static_cast<std::size_t>(worker_count(options.jobs, 1 << 20)));
  std::size_t finished = result.resumed;
  for (std::size_t first = 0; first < todo.size(); first += chunk) {
    const std::size_t n = std::min(chunk, todo.size() - first);
    BatchOptions b;
    b.jobs = options.jobs;
    b.first = first;
    // Rank 0 keeps each finished run on disk: its own as they finish, the others' after
    // the chunk.
    std::vector<bool> written(n, false);
    const auto keep = [&](std::size_t i, const std::string& text) {
      const PlannedRun& r = *mine[todo[first + i]];
      write_file_atomically(run_file(options.out_dir, r.index), run_file_text(text, inputs));
      written[i] = true;
      if (progress)
        progress({"run", ++finished, mine.size(),
                  fmt::format("{} {}", r.source->name, r.variant->name)});
    };
    const std::vector<std::string> texts = run_batch(
        n, b,
        [&](std::size_t i) {
          const PlannedRun& r = *mine[todo[first + i]];
          const auto start = std::chrono::steady_clock::now();
          const record::RunRecord record = sim::simulate(scenarios[first + i], {1});
          const double wall =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          return row_json(row_of(r, record, wall), r.overrides).dump();
        },
        [&](std::size_t i, const std::string& text) {
          if (primary) keep(i, text);
        });
    for (std::size_t i = 0; i < n; ++i) {
      rows[todo[first + i]] = row_from_json(nlohmann::json::parse(texts[i]));
      if (primary && !written[i]) keep(i, texts[i]);
    }
  }
  result.done = todo.size();
  if (!primary) return result;  // its rows of runs rank 0 resumed are not read here
  std::vector<std::vector<std::string>> overrides;
  for (std::size_t m = 0; m < mine.size(); ++m) {
    result.rows.push_back(*rows[m]);
    overrides.push_back(mine[m]->overrides);
  }
  std::vector<std::string> variants;
  for (const auto& v : spec.variants) variants.push_back(v.name);
  std::map<std::string, fs::path> files;
  for (const auto& src : sources) files[src.name] = src.file;
  write_outputs(options.out_dir, spec.name, variants, files, overrides, options, result, progress);
  return result;
}

SweepResult merge_sweeps(const std::vector<fs::path>& dirs, const SweepOptions& options,
                         const SweepProgressFn& progress) {
  if (dirs.empty()) throw InputError("sweep merge", "no folders to merge");
  nlohmann::json first;
  std::map<std::size_t, SweepRow> rows;
  std::map<std::size_t, std::vector<std::string>> overrides;
  for (const auto& dir : dirs) {
    const fs::path manifest_file = dir / "sweep.json";
    nlohmann::json manifest;
    try {
      manifest = read_side_json(manifest_file, "sweep manifest");
      if (manifest.at("schema") != kManifestSchema || !manifest.at("runs").is_array() ||
          !manifest.at("sources").is_object() || !manifest.at("name").is_string() ||
          !manifest.at("variants").is_array() || !manifest.at("inputs").is_string()) {
        throw std::runtime_error("schema");
      }
      for (const auto& [name, source] : manifest["sources"].items()) {
        // A generated one is scenarios/<name>.toml in the folder, nothing else: merge
        // copies it, and a crafted path must not reach outside the output folder.
        const bool file = source.is_object() && source.size() == 1 && source.contains("file") &&
                          source["file"].is_string();
        const bool generated =
            source.is_object() && source.size() == 1 && source.contains("generated") &&
            source["generated"] == "scenarios/" + name + ".toml" &&
            name.find_first_of("/\\") == std::string::npos && name != "." && name != "..";
        if (!file && !generated) throw std::runtime_error("sources");
      }
      for (const auto& run : manifest["runs"]) {
        if (!run.is_array() || run.size() != 2 || !run[0].is_string() || !run[1].is_string() ||
            !manifest["sources"].contains(run[0].get<std::string>())) {
          throw std::runtime_error("runs");
        }
      }
    } catch (const InputError&) {
      throw;
    } catch (const std::exception&) {
      throw InputError(manifest_file.string(), "not a sweep manifest (written by dvp sweep)");
    }
    if (first.is_null()) {
      first = manifest;
    } else if (manifest != first) {
      throw InputError(dir.string(),
                       fmt::format("a different sweep than {}", dirs.front().string()));
    }
    const auto& list = manifest.at("runs");
    for (const auto& e : fs::directory_iterator(dir / "runs")) {
      if (e.path().extension() != ".json") continue;
      const StoredRun stored = read_run_file(e.path());
      const SweepRow& r = stored.row;
      if (stored.inputs != manifest["inputs"] || r.index >= list.size() ||
          list[r.index][0] != r.scenario || list[r.index][1] != r.variant) {
        throw InputError(e.path().string(), "run does not belong to this sweep");
      }
      if (rows.count(r.index)) {
        if (overrides[r.index] != stored.overrides || !(rows[r.index].score == r.score))
          throw InputError(e.path().string(),
                           fmt::format("run {} is also in another folder, different", r.index));
        continue;
      }
      rows[r.index] = r;
      overrides[r.index] = stored.overrides;
    }
  }
  const auto& list = first.at("runs");
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!rows.count(i)) {
      throw InputError("sweep merge",
                       fmt::format("run {} ({} {}) is in none of the folders", i,
                                   list[i][0].get<std::string>(), list[i][1].get<std::string>()));
    }
  }
  const fs::path& out_dir = options.out_dir;
  make_dir(out_dir);
  make_dir(out_dir / "runs");
  // The scenarios: the spec's files where they are, the generated ones copied in.
  std::map<std::string, fs::path> files;
  for (const auto& [name, source] : first.at("sources").items()) {
    if (!source.contains("generated")) {
      files[name] = source["file"].get<std::string>();
      continue;
    }
    const fs::path rel = source["generated"].get<std::string>();
    const fs::path to = out_dir / rel;
    std::error_code ec;
    for (const auto& dir : dirs) {
      if (fs::equivalent(dir / rel, to, ec) || !fs::is_regular_file(dir / rel, ec)) continue;
      make_dir(to.parent_path());
      write_file_atomically(to,
                            read_whole_file(dir / rel, "generated scenario", kMaxTomlFileBytes));
      break;
    }
    if (!fs::is_regular_file(to, ec))
      throw InputError((dirs.front() / rel).string(), "generated scenario missing");
    files[name] = to;
  }
  SweepResult result;
  result.total = list.size();
  std::vector<std::vector<std::string>> row_overrides;
  for (auto& [i, r] : rows) {
    write_file_atomically(run_file(out_dir, i), run_file_text(row_json(r, overrides[i]).dump(),
                                                              first["inputs"].get<std::string>()));
    result.rows.push_back(r);
    row_overrides.push_back(overrides[i]);
  }
  write_file_atomically(out_dir / "sweep.json", first.dump(1) + "\n");
  write_outputs(out_dir, first.at("name").get<std::string>(),
                first.at("variants").get<std::vector<std::string>>(), files, row_overrides, options,
                result, progress);
  return result;
}

}  // namespace dvp::pipeline
