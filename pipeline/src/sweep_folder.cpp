// A sweep folder's manifest and run files, and the checks of --resume (sweep_folder.hpp).
#include "sweep_folder.hpp"

#include <fmt/format.h>

#include <exception>
#include <set>

#include "dvp/base/digest.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/whole_file.hpp"
#include "dvp/pipeline/ranks.hpp"
#include "run_inputs.hpp"
#include "side_json.hpp"
#include "sweep_rows.hpp"

namespace dvp::pipeline::sweep_internal {
namespace fs = std::filesystem;
using reports::SweepRow;

std::string inputs_digest(const SweepSpec& spec, const SweepOptions& options) {
  std::string text = spec.text + "\n--\n" + load_options_text(options.load);
  for (const auto& f : spec.scenarios)
    text += "\n--\n" + f.string() + "\n" + read_whole_file(f, "scenario file", kMaxTomlFileBytes);
  return digest_hex(text);
}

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

std::optional<SweepRow> resumed_row(const fs::path& file, const PlannedRun& r,
                                    const std::string& inputs) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(file, ec))) return std::nullopt;
  const SweepRunFile stored = read_run_file(file);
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

}  // namespace dvp::pipeline::sweep_internal
