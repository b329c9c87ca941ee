#pragma once
// A sweep's folder (pipeline/sweep.hpp): DIR/sweep.json, the manifest that --resume and
// `dvp sweep merge` check a folder against, and DIR/runs, one file a finished run.
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dvp/pipeline/sweep.hpp"
#include "dvp/reports/sweep.hpp"
#include "sweep_plan.hpp"

namespace dvp::pipeline::sweep_internal {

// Version 2: with the digest of the sweep's inputs, which every run file carries too.
inline constexpr const char* kManifestSchema = "dvpsim.sweep/2";

// The digest of everything that decides the sweep's runs: the spec, the bytes of every
// scenario file it names, --weights, --max-work, --set and the dvp version (which with
// the spec's count and seed decides the generated scenarios).
std::string inputs_digest(const SweepSpec& spec, const SweepOptions& options);

// Runs `check` on rank 0 alone (it reads DIR, which the other ranks may not see); an
// InputError from it is thrown on every rank, so all stop with the same line.
void check_on_rank_zero(const std::function<void()>& check);

// --resume continues only a sweep of the same inputs: DIR/sweep.json, if there, must be
// of this dvp and carry their digest.
void check_resumable(const std::filesystem::path& dir, const std::string& inputs);

// Run `r`'s row as DIR/runs keeps it, or nothing when the file is missing or holds a run
// of other inputs (it is then run again). InputError for a file dvp did not write so.
std::optional<reports::SweepRow> resumed_row(const std::filesystem::path& file, const PlannedRun& r,
                                             const std::string& inputs);

// DIR/runs holds this shard's runs only (merge takes every file there): the files of
// other shards or of runs the sweep does not have go. This shard's own are kept, to be
// resumed or overwritten as their runs finish (through a symbolic link, which stays one);
// until then one of another sweep is told by the inputs digest it carries.
void remove_stale_runs(const std::filesystem::path& dir,
                       const std::vector<const PlannedRun*>& mine);

// What `dvp sweep merge` checks shards against and where it finds each scenario:
// generated ones relative to the sweep folder (each shard has its own copy).
nlohmann::json manifest_json(const SweepSpec& spec, const std::vector<Source>& sources,
                             const std::vector<PlannedRun>& runs, const std::string& inputs);

}  // namespace dvp::pipeline::sweep_internal
