#pragma once
// `dvp sweep` outputs from the rows it is handed (values in, text out): results.csv,
// summary.json and index.html. The pipeline runs the scenarios; this only tabulates.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dvp::reports {

// One finished run of a sweep: scenario x variant.
struct SweepRow {
  std::size_t index = 0;  // position in the sweep's fixed order
  std::string scenario;   // the scenario file's stem
  std::string variant;
  int mevs = 0;
  int hdvs = 0;
  int collisions = 0;
  int mev_collisions = 0;  // collisions an MEV is in (with an HDV or another MEV), IV.B.2
  // mev_collisions by class (sim/collision_class.hpp); they sum to it.
  int avoidable_collisions = 0;  // some MEV of it could have braked straight
  int mev_mev_collisions = 0;
  int other_mev_collisions = 0;
  double collision_cost = 0.0;
  double halting_cost = 0.0;
  double score = 0.0;
  double min_gap_m = 0.0;                 // metrics min separation (+inf: no pair)
  std::optional<double> mean_speed_kept;  // mean over MEVs of final / initial speed
  int lane_changes = 0;
  // The most plan flips of any MEV (metrics.hpp), the MEVs that got past the
  // HDVs ahead of them, and the broadcasts the V2V link lost.
  int max_plan_flips = 0;
  int mevs_passed = 0;
  long lost_messages = 0;
  // The scenario's acceptance criteria ([[expect]]; none for generated scenarios) that
  // held and that failed on this run, and its stranded MEVs (sim/criteria.hpp).
  int criteria_passed = 0;
  int criteria_failed = 0;
  int stranded_mevs = 0;
  // Criticality over the MEVs (criticality.hpp): the smallest TTC and THW to the vehicle
  // ahead in the same lane (empty: none was measured), and the time with TTC below
  // kTtcThresholdS, summed over the MEVs.
  std::optional<double> min_ttc_s;
  std::optional<double> min_thw_s;
  double ttc_below_s = 0.0;
  double wall_s = 0.0;
  bool mev_collided() const { return mev_collisions > 0; }
  friend bool operator==(const SweepRow&, const SweepRow&) = default;
};

struct Interval {
  double low = 0.0;
  double high = 0.0;
};

// The Wilson score interval for k successes in n trials at normal quantile z (1.96:
// 95 %): (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n), p = k/n. [0, 1] for
// n = 0.
Interval wilson_interval(std::size_t k, std::size_t n, double z = 1.959963984540054);

struct VariantSummary {
  std::string variant;
  std::size_t runs = 0;
  std::size_t mev_collision_runs = 0;  // runs in which an MEV collided
  double collision_rate = 0.0;         // mev_collision_runs / runs (0 with no runs)
  Interval collision_interval;         // Wilson, 95 %
  std::size_t avoidable_runs = 0;      // runs with a collision braking straight would have avoided
  Interval avoidable_interval;         // Wilson, 95 %, of avoidable_runs / runs
  int avoidable_collisions = 0, mev_mev_collisions = 0,
      other_mev_collisions = 0;                                     // summed over runs
  int criteria_passed = 0, criteria_failed = 0, stranded_mevs = 0;  // summed over runs
  double halting_cost_mean = 0.0;
  double halting_cost_median = 0.0;
};

// Paired over the scenarios run under both variants.
struct PairSummary {
  std::string a;
  std::string b;
  std::size_t a_only = 0;  // A has an MEV collision, B does not
  std::size_t b_only = 0;
  std::size_t both = 0;
  std::size_t neither = 0;
};

struct SweepSummary {
  std::string name;
  std::size_t runs = 0;
  std::vector<VariantSummary> variants;  // in the order given
  std::vector<PairSummary> pairs;        // (v_i, v_j) for i < j
};

// `variants` gives the order; rows of other variants are ignored.
SweepSummary summarize_sweep(const std::string& name, const std::vector<std::string>& variants,
                             const std::vector<SweepRow>& rows);

inline constexpr const char* kSweepCsvHeader =
    "scenario,variant,mevs,hdvs,collisions,mev_collisions,collision_cost,halting_cost,score,min_"
    "gap_m,"
    "mean_speed_kept,lane_changes,avoidable_collisions,mev_mev_collisions,other_mev_collisions,max_"
    "plan_flips,"
    "mevs_passed,lost_messages,criteria_passed,criteria_failed,stranded_mevs,min_ttc_s,min_thw_s,"
    "ttc_below_s,wall_s";

// Header and one line per row, in the order given; numbers shortest round-trip.
std::string sweep_csv(const std::vector<SweepRow>& rows);
std::string sweep_summary_json(const SweepSummary& summary);
// Positions in `rows` of the runs with a collision braking straight would have avoided,
// in row order, at most `count`.
std::vector<std::size_t> avoidable_runs(const std::vector<SweepRow>& rows, std::size_t count);
// Positions in `rows` of the `count` worst runs: highest score first, ties by index.
std::vector<std::size_t> worst_runs(const std::vector<SweepRow>& rows, std::size_t count);

// A scenario on which two variants disagree: run `collided` (of variant A) had an MEV
// collide, run `avoided` (variant B) did not. Positions in the rows.
struct Disagreement {
  std::string scenario;
  std::size_t collided = 0;
  std::size_t avoided = 0;
};

// The scenarios where variant `a` collides and `b` does not, in row order.
std::vector<Disagreement> disagreements(const std::vector<SweepRow>& rows, const std::string& a,
                                        const std::string& b);

// The most runs any table of the sweep page lists (the rest are in results.csv); also
// how many runs with an avoidable collision get a page of their own.
inline constexpr std::size_t kListedRuns = 50;

// The summary as tables and SVG plots (collision rate with its interval, the
// distribution of halting cost per variant), the scenarios each pair of variants
// disagrees on (up to kListedRuns each way), the runs with a collision braking would have
// avoided (up to kListedRuns), the `worst` runs by score and every run (up to
// kListedAllRuns), with links to the files beside it; a run is linked to
// its use-case page where `links` (row index -> page) has one.
std::string sweep_page(const SweepSummary& summary, const std::vector<SweepRow>& rows,
                       std::size_t worst = 10,
                       const std::map<std::size_t, std::string>& links = {});

// The plots of the page, as SVG text, which it shows from these files beside it.
inline constexpr const char* kCollisionRatePlot = "collision_rate.svg";
// The page's table of every run lists at most this many (results.csv has them all).
inline constexpr std::size_t kListedAllRuns = 500;
inline constexpr const char* kHaltingCostPlot = "halting_cost.svg";
std::string collision_rate_svg(const SweepSummary& summary);
std::string halting_cost_svg(const SweepSummary& summary, const std::vector<SweepRow>& rows);

// "n/a", "0.2366" style: the interval printed for people.
std::string format_rate(const VariantSummary& v);

}  // namespace dvp::reports
