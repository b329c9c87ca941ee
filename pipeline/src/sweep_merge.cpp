// `dvp sweep merge` (pipeline/sweep.hpp): shard folders of one sweep checked against
// each other and combined into one folder, with its tables and pages.
#include <fmt/format.h>

#include <exception>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/whole_file.hpp"
#include "dvp/pipeline/sweep.hpp"
#include "make_dir.hpp"
#include "side_json.hpp"
#include "sweep_folder.hpp"
#include "sweep_outputs.hpp"
#include "sweep_rows.hpp"

namespace dvp::pipeline {
namespace fs = std::filesystem;
using reports::SweepRow;

namespace {

using namespace sweep_internal;

// The runs of the shards, by index, and their overrides.
struct MergedRuns {
  std::map<std::size_t, SweepRow> rows;
  std::map<std::size_t, std::vector<std::string>> overrides;
};

// A generated one is scenarios/<name>.toml in the folder, nothing else: merge copies
// it, and a crafted path must not reach outside the output folder.
bool valid_source(const std::string& name, const nlohmann::json& source) {
  const bool file = source.is_object() && source.size() == 1 && source.contains("file") &&
                    source["file"].is_string();
  const bool generated = source.is_object() && source.size() == 1 && source.contains("generated") &&
                         source["generated"] == "scenarios/" + name + ".toml" &&
                         name.find_first_of("/\\") == std::string::npos && name != "." &&
                         name != "..";
  return file || generated;
}

// DIR/sweep.json of a shard; InputError unless it is a manifest dvp sweep wrote.
nlohmann::json read_manifest(const fs::path& dir) {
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
      if (!valid_source(name, source)) throw std::runtime_error("sources");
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
  return manifest;
}

// The run files of shard folder `dir` into `merged`: each must belong to the sweep of
// `manifest`, and one already there from another folder must be the same.
void read_shard_runs(const fs::path& dir, const nlohmann::json& manifest, MergedRuns& merged) {
  const auto& list = manifest.at("runs");
  for (const auto& e : fs::directory_iterator(dir / "runs")) {
    if (e.path().extension() != ".json") continue;
    const SweepRunFile stored = read_run_file(e.path());
    const SweepRow& r = stored.row;
    if (stored.inputs != manifest["inputs"] || r.index >= list.size() ||
        list[r.index][0] != r.scenario || list[r.index][1] != r.variant) {
      throw InputError(e.path().string(), "run does not belong to this sweep");
    }
    if (merged.rows.count(r.index)) {
      if (merged.overrides[r.index] != stored.overrides || !(merged.rows[r.index].score == r.score))
        throw InputError(e.path().string(),
                         fmt::format("run {} is also in another folder, different", r.index));
      continue;
    }
    merged.rows[r.index] = r;
    merged.overrides[r.index] = stored.overrides;
  }
}

// The scenarios: the spec's files where they are, the generated ones copied in.
std::map<std::string, fs::path> scenario_files(const nlohmann::json& manifest,
                                               const std::vector<fs::path>& dirs,
                                               const fs::path& out_dir) {
  std::map<std::string, fs::path> files;
  for (const auto& [name, source] : manifest.at("sources").items()) {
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
  return files;
}

}  // namespace

SweepResult merge_sweeps(const std::vector<fs::path>& dirs, const SweepOptions& options,
                         const SweepProgressFn& progress) {
  if (dirs.empty()) throw InputError("sweep merge", "no folders to merge");
  nlohmann::json first;
  MergedRuns merged;
  for (const auto& dir : dirs) {
    const nlohmann::json manifest = read_manifest(dir);
    if (first.is_null()) {
      first = manifest;
    } else if (manifest != first) {
      throw InputError(dir.string(),
                       fmt::format("a different sweep than {}", dirs.front().string()));
    }
    read_shard_runs(dir, manifest, merged);
  }
  const auto& list = first.at("runs");
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!merged.rows.count(i)) {
      throw InputError("sweep merge",
                       fmt::format("run {} ({} {}) is in none of the folders", i,
                                   list[i][0].get<std::string>(), list[i][1].get<std::string>()));
    }
  }
  const fs::path& out_dir = options.out_dir;
  make_dir(out_dir);
  make_dir(out_dir / "runs");
  const std::map<std::string, fs::path> files = scenario_files(first, dirs, out_dir);
  SweepResult result;
  result.total = list.size();
  std::vector<std::vector<std::string>> row_overrides;
  for (auto& [i, r] : merged.rows) {
    write_file_atomically(
        run_file(out_dir, i),
        run_file_text(row_json(r, merged.overrides[i]).dump(), first["inputs"].get<std::string>()));
    result.rows.push_back(r);
    row_overrides.push_back(merged.overrides[i]);
  }
  write_file_atomically(out_dir / "sweep.json", first.dump(1) + "\n");
  write_outputs(out_dir, first.at("name").get<std::string>(),
                first.at("variants").get<std::vector<std::string>>(), files, row_overrides, options,
                result, progress);
  return result;
}

}  // namespace dvp::pipeline
