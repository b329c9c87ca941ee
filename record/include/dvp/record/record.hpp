#pragma once
// The run record (run.json, schema "dvpsim.run/1", docs/run-record.md): the contract between
// sim and everything downstream. Fields are only ever added.
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "dvp/record/scenario.hpp"

namespace dvp::record {

inline constexpr const char* kRunSchema = "dvpsim.run/1";

struct Point {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Point&, const Point&) = default;
};

// A broadcast trajectory (II.E): the prediction points (first at t + dt) and the total
// cost the optimiser reached for it.
struct TrajectoryRecord {
  std::vector<Point> points;
  double cost = 0.0;
  friend bool operator==(const TrajectoryRecord&, const TrajectoryRecord&) = default;
};

struct VehicleRecord {
  VehicleSpec spec;
  VehicleState state;
  bool collided = false;
  // MEVs only: what the vehicle broadcast at this step, and its importance K (III.C).
  std::optional<TrajectoryRecord> planned;
  std::optional<TrajectoryRecord> desired;
  double importance = 0.0;
  // HDVs only, from step 1: where every MEV's planner predicted it this step (II.F, from
  // its state sensed one step earlier), so a picture shows what the planners used.
  std::optional<std::vector<Point>> forecast;
  // MEVs, under V2V loss: the receivers that lost this step's broadcast, in
  // scenario order (written only when some did).
  std::vector<std::string> lost_by;
  friend bool operator==(const VehicleRecord&, const VehicleRecord&) = default;
};

struct StepRecord {
  int step = 0;
  double t_s = 0.0;
  std::vector<VehicleRecord> vehicles;  // scenario order
  friend bool operator==(const StepRecord&, const StepRecord&) = default;
};

struct CollisionRecord {
  int step = 0;
  std::string a;
  std::string b;
  double cost = 0.0;  // eq. (2) with un-inflated sizes
  friend bool operator==(const CollisionRecord&, const CollisionRecord&) = default;
};

// IV.B.2: first collision per MEV plus halting cost eq. (7).
struct Outcome {
  double collision_cost = 0.0;
  double halting_cost = 0.0;
  double score = 0.0;
  friend bool operator==(const Outcome&, const Outcome&) = default;
};

struct RunRecord {
  Scenario scenario;  // fully resolved, weights included
  std::vector<StepRecord> steps;
  std::vector<CollisionRecord> collisions;
  Outcome outcome;
  friend bool operator==(const RunRecord&, const RunRecord&) = default;
};

// Serialises with a fixed key order and shortest round-trip number formatting, so the
// same record always gives the same bytes.
std::string to_json_text(const RunRecord& record);
// The same text into `out`, a step at a time (no tree of the whole record is built); the
// steps' text is made on `threads` threads (0: every core), the same bytes for any count.
void write_json(const RunRecord& record, std::ostream& out, int threads = 1);
// The most bytes the record of a run of `sc` can take (every number at its longest,
// every optional trajectory there, every pair of vehicles collided). The loader refuses a
// scenario whose bound is above the input limit (kMaxInputFileBytes, 1 GiB), whatever
// --max-work says, so every record dvp writes it can read back.
std::uint64_t record_bytes_bound(const Scenario& sc);
// Writes atomically (temporary name, then rename); `threads` as write_json's.
void write_run(const RunRecord& record, const std::filesystem::path& file, int threads = 1);
// Reads and validates; throws InputError naming the file and the offending field for a
// missing file, bad JSON, a wrong schema, missing or non-finite fields.
RunRecord read_run(const std::filesystem::path& file);
RunRecord parse_run(const std::string& json_text, const std::string& where);

}  // namespace dvp::record
