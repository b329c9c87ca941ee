#pragma once
// Outcome metrics of one run, computed from its RunRecord alone: what a
// reviewer reads in the report's index row and what `make report` prints per use-case.
#include <optional>
#include <string>
#include <vector>

#include "dvp/record/record.hpp"
#include "dvp/reports/criticality.hpp"

namespace dvp::reports {

// Gap between two vehicles' footprints: the smallest Euclidean distance between their
// rotated rectangles (length along the heading, width across it, centred on x, y), in
// metres; 0 when they touch or overlap.
double rectangle_gap_m(const record::VehicleRecord& a, const record::VehicleRecord& b);

struct Separation {
  double gap_m = 0.0;  // rectangle_gap_m; +inf when no pair exists
  int step = -1;
  std::string a;
  std::string b;
};

// Minimum rectangle gap over the pairs of vehicles with at least one MEV (gaps between
// two HDVs are not the planner's doing), at one step and over the whole run.
Separation min_separation_at(const record::StepRecord& step);
Separation min_separation(const record::RunRecord& run);
// min_separation_at(step).gap_m for every step (the report's plot).
std::vector<double> min_separation_series(const record::RunRecord& run);

struct MevOutcome {
  std::string id;
  double initial_speed = 0.0;
  double final_speed = 0.0;
  // final / initial speed; empty when the MEV started at rest.
  std::optional<double> speed_kept;
  int start_lane = 0;
  int end_lane = 0;
  bool collided = false;
  // IV.C.2's oscillation: how often its broadcast plan switched between
  // changing lane (the planned trajectory ends in another lane than the vehicle is in)
  // and keeping it (braking or carrying on), over consecutive steps.
  int plan_flips = 0;
  // It ends ahead of every HDV that started ahead of it (it got past what was in its way).
  bool passed = false;
  Criticality criticality{};  // TTC and THW to the vehicle ahead in its lane (criticality.hpp)
  bool changed_lane() const { return start_lane != end_lane; }
};

struct RunMetrics {
  int mevs = 0;
  int hdvs = 0;
  int steps = 0;
  int collisions = 0;           // recorded collision events
  double collision_cost = 0.0;  // outcome.collision_cost (IV.B.2)
  double halting_cost = 0.0;    // eq. (7)
  double score = 0.0;
  Separation min_separation;
  std::vector<MevOutcome> mev;  // scenario order
  int lane_changes = 0;         // MEVs whose lane at the end differs from the start
  int max_plan_flips = 0;       // over MEVs
  int mevs_passed = 0;
  // V2V loss: broadcasts sent to a cooperating receiver, and those lost.
  long messages = 0;
  long lost_messages = 0;
  Criticality criticality{};  // over the MEVs (run_criticality)
};

// Per step, whether `mev`'s planned trajectory ends in another lane than it is in (0 for
// a step without a plan); and the number of changes between consecutive steps.
std::vector<bool> lane_change_plans(const record::RunRecord& run, std::size_t mev);
int plan_flips(const std::vector<bool>& plans);

// Throws InputError if the record has no steps or vehicles change between steps.
RunMetrics compute_metrics(const record::RunRecord& run);

// "fig1: 0 collisions, speed kept M1 0.93 M2 1.00, 1 lane change, min gap 1.42 m, score 4.10"
std::string outcome_line(const std::string& name, const RunMetrics& metrics);

}  // namespace dvp::reports
