// A sweep run's row from its record, as JSON and as its run file (sweep_rows.hpp).
#include "sweep_rows.hpp"

#include <fmt/format.h>

#include <cmath>
#include <exception>
#include <optional>
#include <utility>

#include "dvp/base/digest.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/whole_file.hpp"
#include "dvp/record/collision_class.hpp"
#include "dvp/record/criteria.hpp"
#include "dvp/reports/metrics.hpp"

namespace dvp::pipeline {
namespace fs = std::filesystem;
using reports::SweepRow;

namespace sweep_internal {
namespace {

// The row's counts and amounts by their key in a run file: the one list that row_json
// writes and row_from_json reads.
constexpr std::pair<const char*, int SweepRow::*> kCounts[] = {
    {"mevs", &SweepRow::mevs},
    {"hdvs", &SweepRow::hdvs},
    {"collisions", &SweepRow::collisions},
    {"mev_collisions", &SweepRow::mev_collisions},
    {"lane_changes", &SweepRow::lane_changes},
    {"avoidable_collisions", &SweepRow::avoidable_collisions},
    {"mev_mev_collisions", &SweepRow::mev_mev_collisions},
    {"other_mev_collisions", &SweepRow::other_mev_collisions},
    {"max_plan_flips", &SweepRow::max_plan_flips},
    {"mevs_passed", &SweepRow::mevs_passed},
    {"criteria_passed", &SweepRow::criteria_passed},
    {"criteria_failed", &SweepRow::criteria_failed},
    {"stranded_mevs", &SweepRow::stranded_mevs}};
constexpr std::pair<const char*, double SweepRow::*> kAmounts[] = {
    {"collision_cost", &SweepRow::collision_cost},
    {"halting_cost", &SweepRow::halting_cost},
    {"score", &SweepRow::score},
    {"wall_s", &SweepRow::wall_s}};

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// null, or absent in rows kept by a sweep from before the criticality measures: none.
std::optional<double> optional_at(const nlohmann::json& j, const char* key) {
  if (j.contains(key) && !j.at(key).is_null()) return j.at(key).get<double>();
  return std::nullopt;
}

void count_collisions(const record::RunRecord& record, SweepRow& r) {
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
}

std::optional<double> mean_speed_kept(const reports::RunMetrics& m) {
  double sum = 0.0;
  int n = 0;
  for (const auto& mev : m.mev) {
    if (mev.speed_kept) {
      sum += *mev.speed_kept;
      ++n;
    }
  }
  if (n > 0) return sum / n;
  return std::nullopt;
}

}  // namespace

SweepRow row_of(std::size_t index, const std::string& scenario, const std::string& variant,
                const record::RunRecord& record, double wall_s) {
  const reports::RunMetrics m = reports::compute_metrics(record);
  SweepRow r;
  r.index = index;
  r.scenario = scenario;
  r.variant = variant;
  r.mevs = m.mevs;
  r.hdvs = m.hdvs;
  r.collisions = m.collisions;
  count_collisions(record, r);
  r.collision_cost = record.outcome.collision_cost;
  r.halting_cost = record.outcome.halting_cost;
  r.score = record.outcome.score;
  r.min_gap_m = m.min_separation.gap_m;
  r.mean_speed_kept = mean_speed_kept(m);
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

nlohmann::json row_json(const SweepRow& r, const std::vector<std::string>& overrides) {
  nlohmann::json j = {{"index", r.index},
                      {"scenario", r.scenario},
                      {"variant", r.variant},
                      {"overrides", overrides},
                      {"min_gap_m", std::isfinite(r.min_gap_m) ? nlohmann::json(r.min_gap_m)
                                                               : nlohmann::json(nullptr)},
                      {"mean_speed_kept", optional_json(r.mean_speed_kept)},
                      {"lost_messages", r.lost_messages},
                      {"min_ttc_s", optional_json(r.min_ttc_s)},
                      {"min_thw_s", optional_json(r.min_thw_s)},
                      {"ttc_below_s", r.ttc_below_s}};
  for (const auto& [key, member] : kCounts) j[key] = r.*member;
  for (const auto& [key, member] : kAmounts) j[key] = r.*member;
  return j;
}

SweepRow row_from_json(const nlohmann::json& j) {
  SweepRow r;
  r.index = j.at("index").get<std::size_t>();
  r.scenario = j.at("scenario").get<std::string>();
  r.variant = j.at("variant").get<std::string>();
  for (const auto& [key, member] : kCounts) r.*member = j.at(key).get<int>();
  for (const auto& [key, member] : kAmounts) r.*member = j.at(key).get<double>();
  r.min_gap_m = j.at("min_gap_m").is_null() ? INFINITY : j.at("min_gap_m").get<double>();
  if (!j.at("mean_speed_kept").is_null()) r.mean_speed_kept = j.at("mean_speed_kept").get<double>();
  r.lost_messages = j.at("lost_messages").get<long>();
  r.min_ttc_s = optional_at(j, "min_ttc_s");
  r.min_thw_s = optional_at(j, "min_thw_s");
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

SweepRunFile read_run_file(const fs::path& file) {
  return parse_sweep_run_file(read_whole_file(file, "sweep run file", kMaxRunFileBytes),
                              file.string());
}

fs::path run_file(const fs::path& dir, std::size_t index) {
  return dir / "runs" / fmt::format("{}.json", index);
}

}  // namespace sweep_internal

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
    return {sweep_internal::row_from_json(j), j.at("overrides").get<std::vector<std::string>>(),
            j.at("inputs").get<std::string>()};
  } catch (const InputError&) {
    throw;
  } catch (const std::exception&) {
    throw InputError(where,
                     "not a sweep run file (written by dvp sweep); delete it to run it again");
  }
}

}  // namespace dvp::pipeline
