#include "dvp/pipeline/sweep.hpp"

#include <fmt/format.h>
#include <fnmatch.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>
#include <toml++/toml.h>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/whole_file.hpp"
#include "dvp/pipeline/generate.hpp"
#include "dvp/reports/metrics.hpp"
#include "dvp/sim/simulator.hpp"

namespace dvp::pipeline {
namespace fs = std::filesystem;
using reports::SweepRow;

namespace {

constexpr const char* kManifestSchema = "dvpsim.sweep/1";
constexpr std::uint64_t kMaxGenerated = 10000;

template <class Located>  // a toml::node or a toml::key
[[noreturn]] void fail_at(const fs::path& file, const Located& node, const std::string& what) {
  const auto& src = node.source();
  throw InputError(fmt::format("{}:{}:{}", file.string(), src.begin.line, src.begin.column), what);
}

std::string value_text(const toml::node& node) {
  if (auto s = node.value_exact<std::string>()) return *s;  // a bare word: --set takes it as a string
  std::ostringstream os;
  node.visit([&](const auto& v) { os << v; });
  return os.str();
}

// In file order (toml++ keeps a table's keys sorted), so overrides apply as written.
void flatten(const toml::table& table, const std::string& prefix, const fs::path& file,
             std::vector<std::pair<toml::source_position, std::string>>& out) {
  for (const auto& [key, node] : table) {
    const std::string path = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const auto* t = node.as_table()) {
      flatten(*t, path, file, out);
    } else {
      if (node.is_array_of_tables()) fail_at(file, node, fmt::format("'{}': arrays of tables cannot be set", path));
      out.emplace_back(key.source().begin, path + "=" + value_text(node));
    }
  }
}

std::vector<fs::path> resolve_entry(const fs::path& spec_file, const toml::node& node, const std::string& entry) {
  const fs::path base = spec_file.parent_path().empty() ? fs::path(".") : spec_file.parent_path();
  const fs::path pattern = fs::path(entry).is_absolute() ? fs::path(entry) : base / entry;
  const std::string name = pattern.filename().string();
  std::vector<fs::path> out;
  std::error_code ec;
  if (name.find_first_of("*?[") == std::string::npos) {
    if (!fs::is_regular_file(pattern, ec)) fail_at(spec_file, node, fmt::format("no scenario file '{}'", entry));
    out.push_back(pattern);
    return out;
  }
  const fs::path dir = pattern.parent_path();
  if (!fs::is_directory(dir, ec)) fail_at(spec_file, node, fmt::format("'{}': no folder '{}'", entry, dir.string()));
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file()) continue;
    if (::fnmatch(name.c_str(), e.path().filename().c_str(), FNM_PERIOD) == 0) out.push_back(e.path());
  }
  if (out.empty()) fail_at(spec_file, node, fmt::format("'{}' matches no file", entry));
  return out;
}

nlohmann::json row_json(const SweepRow& r, const std::vector<std::string>& overrides) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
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
          {"mean_speed_kept", r.mean_speed_kept ? nlohmann::json(*r.mean_speed_kept) : nlohmann::json(nullptr)},
          {"lane_changes", r.lane_changes},
          {"wall_s", r.wall_s}};
}

// The stored row, or empty if the file is missing or unreadable.
std::optional<std::pair<SweepRow, std::vector<std::string>>> read_row(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  try {
    std::ifstream in(file);
    const nlohmann::json j = nlohmann::json::parse(in);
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
    return std::make_pair(r, j.at("overrides").get<std::vector<std::string>>());
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

struct PlannedRun {
  std::size_t index = 0;
  fs::path file;
  std::string scenario;
  const SweepVariant* variant = nullptr;
  std::vector<std::string> overrides;
};

SweepRow row_of(const PlannedRun& run, const sim::RunRecord& record, double wall_s) {
  const reports::RunMetrics m = reports::compute_metrics(record);
  SweepRow r;
  r.index = run.index;
  r.scenario = run.scenario;
  r.variant = run.variant->name;
  r.mevs = m.mevs;
  r.hdvs = m.hdvs;
  r.collisions = m.collisions;
  std::set<std::string> mev_ids;
  for (const auto& mev : m.mev) mev_ids.insert(mev.id);
  for (const auto& c : record.collisions) {
    if (mev_ids.count(c.a) || mev_ids.count(c.b)) ++r.mev_collisions;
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
  r.wall_s = wall_s;
  return r;
}

nlohmann::json manifest_json(const SweepSpec& spec, const std::vector<PlannedRun>& runs) {
  nlohmann::json variants = nlohmann::json::array(), list = nlohmann::json::array();
  for (const auto& v : spec.variants) variants.push_back(v.name);
  for (const auto& r : runs) list.push_back({r.scenario, r.variant->name});
  return {{"schema", kManifestSchema}, {"name", spec.name}, {"variants", variants}, {"runs", list}};
}

void write_outputs(const fs::path& dir, const std::string& name, const std::vector<std::string>& variants,
                   SweepResult& result) {
  result.summary = reports::summarize_sweep(name, variants, result.rows);
  write_file_atomically(dir / "results.csv", reports::sweep_csv(result.rows));
  write_file_atomically(dir / "summary.json", reports::sweep_summary_json(result.summary));
  write_file_atomically(dir / "index.html", reports::sweep_page(result.summary, result.rows));
}

void make_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string(), "cannot create the output folder");
}

}  // namespace

SweepSpec parse_sweep_spec(const std::string& text, const fs::path& file) {
  toml::table root;
  try {
    root = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}", file.string(), e.source().begin.line, e.source().begin.column),
                     std::string(e.description()));
  }
  SweepSpec spec;
  spec.file = file;
  spec.name = file.stem().string();
  std::vector<fs::path> files;
  bool have_scenarios = false;
  for (const auto& [key, node] : root) {
    const std::string k(key.str());
    if (k == "name") {
      auto s = node.value_exact<std::string>();
      if (!s || s->empty() || has_control_character(*s)) fail_at(file, node, "'name' must be a non-empty string");
      spec.name = *s;
    } else if (k == "scenarios") {
      const auto* arr = node.as_array();
      if (!arr) fail_at(file, node, "'scenarios' must be an array of file names or globs");
      have_scenarios = true;
      for (const auto& e : *arr) {
        auto s = e.value_exact<std::string>();
        if (!s) fail_at(file, e, "'scenarios' entries must be strings");
        for (auto& f : resolve_entry(file, e, *s)) files.push_back(std::move(f));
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
        } else {
          fail_at(file, gk, fmt::format("unknown key 'generate.{}' (expected count, seed)", g));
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
        if (!vt) fail_at(file, vn, fmt::format("variant '{}' must be a table of PATH = VALUE", vname));
        if (vname.empty() || has_control_character(vname)) fail_at(file, vn, "a variant name must be printable");
        SweepVariant v;
        v.name = vname;
        std::vector<std::pair<toml::source_position, std::string>> sets;
        flatten(*vt, "", file, sets);
        std::stable_sort(sets.begin(), sets.end(), [](const auto& a, const auto& b) {
          return a.first.line != b.first.line ? a.first.line < b.first.line : a.first.column < b.first.column;
        });
        for (auto& [pos, text] : sets) v.overrides.push_back(std::move(text));
        ordered.emplace_back(vk.source().begin, std::move(v));
      }
      std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
        return a.first.line != b.first.line ? a.first.line < b.first.line : a.first.column < b.first.column;
      });
      for (auto& [pos, v] : ordered) spec.variants.push_back(std::move(v));
    } else {
      fail_at(file, key, fmt::format("unknown key '{}' (expected name, scenarios, generate, variants)", k));
    }
  }
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  spec.scenarios = std::move(files);
  if (spec.scenarios.empty() && !spec.generate_count) {
    throw InputError(file.string(), have_scenarios ? "'scenarios' is empty and nothing is generated"
                                                   : "no scenarios (give 'scenarios' or [generate])");
  }
  if (spec.variants.empty()) throw InputError(file.string(), "no variants (add at least one [variants.NAME] table)");
  return spec;
}

SweepSpec load_sweep_spec(const fs::path& file) { return parse_sweep_spec(read_whole_file(file, "sweep spec"), file); }

std::pair<std::size_t, std::size_t> parse_shard(const std::string& text) {
  std::size_t i = 0, n = 0;
  char slash = 0;
  std::istringstream in(text);
  std::string rest;
  if (text.find_first_not_of("0123456789/") != std::string::npos || !(in >> i >> slash >> n) || slash != '/' ||
      (in >> rest) || n < 1 || i >= n || n > 100000) {
    throw InputError("--shard", fmt::format("expected i/n with 0 <= i < n <= 100000, got '{}'", text));
  }
  return {i, n};
}

SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options,
                      const std::function<void(const std::string&)>& progress) {
  make_dir(options.out_dir);
  make_dir(options.out_dir / "runs");
  std::vector<fs::path> files = spec.scenarios;
  if (spec.generate_count) {
    GenerateOptions g;
    g.count = *spec.generate_count;
    g.seed = spec.generate_seed;
    g.out_dir = options.out_dir / "scenarios";
    generate_scenarios(g, [&](const GeneratedFile& f) { files.push_back(f.file); });
  }
  // Sorted by the scenario's name (its file stem), which is what the rows carry.
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    return a.stem() != b.stem() ? a.stem() < b.stem() : a < b;
  });
  for (std::size_t i = 1; i < files.size(); ++i) {
    if (files[i].stem() == files[i - 1].stem()) {
      throw InputError(spec.file.string(), fmt::format("two scenarios named '{}': {} and {}", files[i].stem().string(),
                                                       files[i - 1].string(), files[i].string()));
    }
  }
  std::vector<PlannedRun> runs;
  for (const auto& f : files) {
    for (const auto& v : spec.variants) {
      PlannedRun r{runs.size(), f, f.stem().string(), &v, options.load.overrides};
      r.overrides.insert(r.overrides.end(), v.overrides.begin(), v.overrides.end());
      runs.push_back(std::move(r));
    }
  }
  SweepResult result;
  result.total = runs.size();
  write_file_atomically(options.out_dir / "sweep.json", manifest_json(spec, runs).dump(1) + "\n");

  // This shard's runs; the ones already done (with --resume) are read back.
  std::vector<std::optional<SweepRow>> rows;
  std::vector<std::size_t> todo;  // positions in `mine`
  std::vector<const PlannedRun*> mine;
  for (const auto& r : runs) {
    if (r.index % options.shard_count != options.shard_index) continue;
    mine.push_back(&r);
    rows.emplace_back();
    if (options.resume) {
      if (auto stored = read_row(options.out_dir / "runs" / fmt::format("{}.json", r.index))) {
        if (stored->first.index == r.index && stored->first.scenario == r.scenario &&
            stored->first.variant == r.variant->name && stored->second == r.overrides) {
          rows.back() = stored->first;
          ++result.resumed;
          continue;
        }
      }
    }
    todo.push_back(mine.size() - 1);
  }
  // DIR/runs holds this shard's runs only (merge takes every file there): without
  // --resume every old one goes, with it those of other shards or sweeps.
  {
    std::set<std::string> keep;
    if (options.resume) {
      for (std::size_t m = 0; m < mine.size(); ++m) {
        if (rows[m]) keep.insert(fmt::format("{}.json", mine[m]->index));
      }
    }
    std::vector<fs::path> stale;
    for (const auto& e : fs::directory_iterator(options.out_dir / "runs")) {
      const std::string n = e.path().filename().string();
      if (e.is_regular_file() && e.path().extension() == ".json" && !keep.count(n)) stale.push_back(e.path());
    }
    for (const auto& f : stale) fs::remove(f);
  }
  // Every scenario x variant to run is loaded first, so a bad override is reported
  // before anything runs (and always the same one).
  std::vector<sim::Scenario> scenarios(todo.size());
  for (std::size_t t = 0; t < todo.size(); ++t) {
    const PlannedRun& r = *mine[todo[t]];
    sim::LoadOptions load = options.load;
    load.overrides = r.overrides;
    try {
      scenarios[t] = sim::load_scenario(r.file, load);
    } catch (const InputError& e) {
      // Name the variant whose overrides were applied (the message names the override).
      throw InputError(fmt::format("{} [variants.{}]", spec.file.string(), r.variant->name), e.what());
    }
  }
  if (result.resumed > 0 && progress) {
    progress(fmt::format("sweep: {} of {} runs already done in {}", result.resumed, mine.size(),
                         options.out_dir.string()));
  }

  int jobs = options.jobs > 0 ? options.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  jobs = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(jobs), std::max<std::size_t>(1, todo.size())));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::exception_ptr error;
  std::size_t finished = 0;
  auto worker = [&] {
    while (!stop) {
      const std::size_t t = next++;
      if (t >= todo.size()) return;
      const PlannedRun& r = *mine[todo[t]];
      try {
        const auto start = std::chrono::steady_clock::now();
        const sim::RunRecord record = sim::simulate(scenarios[t], {1});
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        SweepRow row = row_of(r, record, wall);
        write_file_atomically(options.out_dir / "runs" / fmt::format("{}.json", r.index),
                              row_json(row, r.overrides).dump() + "\n");
        std::lock_guard lock(mutex);
        rows[todo[t]] = row;
        ++finished;
        if (progress) {
          progress(fmt::format("sweep: [{}/{}] {} {}: score {}", finished, todo.size(), row.scenario, row.variant,
                               row.score));
        }
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int i = 1; i < jobs; ++i) threads.emplace_back(worker);
  worker();
  for (auto& th : threads) th.join();
  if (error) std::rethrow_exception(error);
  result.done = finished;
  for (auto& r : rows) result.rows.push_back(*r);
  std::vector<std::string> variants;
  for (const auto& v : spec.variants) variants.push_back(v.name);
  write_outputs(options.out_dir, spec.name, variants, result);
  return result;
}

SweepResult merge_sweeps(const std::vector<fs::path>& dirs, const fs::path& out_dir) {
  if (dirs.empty()) throw InputError("sweep merge", "no folders to merge");
  nlohmann::json first;
  std::map<std::size_t, SweepRow> rows;
  std::map<std::size_t, std::vector<std::string>> overrides;
  for (const auto& dir : dirs) {
    const fs::path manifest_file = dir / "sweep.json";
    nlohmann::json manifest;
    try {
      manifest = nlohmann::json::parse(read_whole_file(manifest_file, "sweep manifest"));
      if (manifest.at("schema") != kManifestSchema) throw std::runtime_error("schema");
    } catch (const InputError&) {
      throw;
    } catch (const std::exception&) {
      throw InputError(manifest_file.string(), "not a sweep manifest (written by dvp sweep)");
    }
    if (first.is_null()) {
      first = manifest;
    } else if (manifest != first) {
      throw InputError(dir.string(), fmt::format("a different sweep than {}", dirs.front().string()));
    }
    const auto& list = manifest.at("runs");
    for (const auto& e : fs::directory_iterator(dir / "runs")) {
      if (e.path().extension() != ".json") continue;
      auto stored = read_row(e.path());
      if (!stored) throw InputError(e.path().string(), "not a sweep run file");
      const SweepRow& r = stored->first;
      if (r.index >= list.size() || list[r.index][0] != r.scenario || list[r.index][1] != r.variant) {
        throw InputError(e.path().string(), "run does not belong to this sweep");
      }
      if (rows.count(r.index)) {
        if (overrides[r.index] != stored->second || !(rows[r.index].score == r.score))
          throw InputError(e.path().string(), fmt::format("run {} is also in another folder, different", r.index));
        continue;
      }
      rows[r.index] = r;
      overrides[r.index] = stored->second;
    }
  }
  const auto& list = first.at("runs");
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!rows.count(i)) {
      throw InputError("sweep merge", fmt::format("run {} ({} {}) is in none of the folders", i,
                                                  list[i][0].get<std::string>(), list[i][1].get<std::string>()));
    }
  }
  make_dir(out_dir);
  make_dir(out_dir / "runs");
  SweepResult result;
  result.total = list.size();
  for (auto& [i, r] : rows) {
    write_file_atomically(out_dir / "runs" / fmt::format("{}.json", i), row_json(r, overrides[i]).dump() + "\n");
    result.rows.push_back(r);
  }
  write_file_atomically(out_dir / "sweep.json", first.dump(1) + "\n");
  write_outputs(out_dir, first.at("name").get<std::string>(), first.at("variants").get<std::vector<std::string>>(),
                result);
  return result;
}

}  // namespace dvp::pipeline
