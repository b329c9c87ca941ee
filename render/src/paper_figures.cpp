#include "dvp/render/paper_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "dvp/base/error.hpp"

namespace dvp::render {
namespace {

const record::VehicleRecord* find(const record::StepRecord& s, const std::string& id) {
  for (const auto& v : s.vehicles) {
    if (v.spec.id == id) return &v;
  }
  return nullptr;
}

FigurePanel panel(const record::RunRecord& run, int index) {
  const auto& s = run.steps.at(static_cast<std::size_t>(index));
  return {&run, s.step, fmt::format("Step {}   t = {:.2f} s", s.step, s.t_s)};
}

void need_steps(const record::RunRecord& run, int n, int figure) {
  if (static_cast<int>(run.steps.size()) < n) {
    throw InputError(run.scenario.name,
                     fmt::format("Fig. {} needs at least {} steps, the run has {}", figure, n,
                                 run.steps.size()));
  }
}

// Lateral offset of the planned trajectory's last point from the vehicle (m).
double planned_swerve(const record::VehicleRecord& v) {
  if (!v.planned || v.planned->points.empty()) return 0.0;
  return v.planned->points.back().y - v.state.y;
}

// Fig. 4: a vehicle this slow has finished its manoeuvre (braked to a stop).
constexpr double kHalted_mps = 0.5;

}  // namespace

const std::vector<PaperFigure>& paper_figures() {
  static const std::vector<PaperFigure> kFigures{
      {1, "fig1_two_mevs.toml",
       "Figure 1. Desired and planned trajectories resulting in cooperation; circles are planned "
       "trajectory "
       "points, crosses are desired trajectory. X-axis extends right, Y-axis up; X and Y "
       "directions are shown "
       "at equal scale, with a lane spacing of {lane} m and vehicle length of {length} m."},
      {2, "fig2_three_mevs_4_lanes.toml",
       "Figure 2. Spontaneous cooperation amongst three vehicles"},
      {3, "fig3_three_mevs_3_lanes.toml",
       "Figure 3. Safe default behaviour (braking) by M1 if cooperative swerving is not possible"},
      {4, "fig4_five_mevs.toml", "Figure 4. Five MEVs cooperatively avoid obstruction"},
      {5, "fig5_race_symmetric.toml",
       "Figure 5. Unwanted oscillatory behaviour emerging in symmetric situation"},
  };
  return kFigures;
}

const PaperFigure* paper_figure_for(std::string_view scenario_file) {
  for (const auto& f : paper_figures()) {
    if (f.scenario_file == scenario_file) return &f;
  }
  return nullptr;
}

int first_hard_braking_step(const record::RunRecord& run, const std::string& id,
                            double accel_mps2) {
  int strongest = -1;
  double min_accel = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < run.steps.size(); ++i) {
    const auto* v = find(run.steps[i], id);
    if (v == nullptr) continue;
    if (v->state.accel <= accel_mps2) return static_cast<int>(i);
    if (v->state.accel < min_accel) {
      min_accel = v->state.accel;
      strongest = static_cast<int>(i);
    }
  }
  return strongest;
}

namespace {

// Fig. 1: the first four steps; the caption gets the lane width and M1's length.
void fig1_panels(const record::RunRecord& run, FigureSpec& spec) {
  need_steps(run, 4, 1);
  for (int k = 0; k < 4; ++k) spec.panels.push_back(panel(run, k));
  double length = 4.0;
  if (const auto* m1 = find(run.steps[0], "M1")) length = m1->spec.length_m;
  const std::string lane = fmt::format("{:.1f}", run.scenario.road.lane_width_m);
  const std::string len = fmt::format("{:.1f}", length);
  auto replace = [&](const std::string& key, const std::string& value) {
    const auto at = spec.caption.find(key);
    if (at != std::string::npos) spec.caption.replace(at, key.size(), value);
  };
  replace("{lane}", lane);
  replace("{length}", len);
}

// Fig. 3: the step M1 brakes hard (else brakes hardest), its braking in the header.
void fig3_panels(const record::RunRecord& run, FigureSpec& spec) {
  const int k = first_hard_braking_step(run);
  if (k < 0) throw InputError(run.scenario.name, "Fig. 3 needs a vehicle M1");
  spec.panels.push_back(panel(run, k));
  if (const auto* m1 = find(run.steps[static_cast<std::size_t>(k)], "M1")) {
    spec.panels.back().header +=
        fmt::format("   M1 braking: a = {:.1f} m/s\u00b2", m1->state.accel);
  }
}

// Fig. 4: four steps evenly from the start to when every MEV is past the obstacle or
// halted.
void fig4_panels(const record::RunRecord& run, FigureSpec& spec) {
  need_steps(run, 4, 4);
  // The obstacle: the first stationary HDV at step 0.
  double obstacle_x = std::numeric_limits<double>::infinity();
  for (const auto& v : run.steps[0].vehicles) {
    if (v.spec.kind == record::VehicleKind::kHdv && std::abs(v.state.speed) < 0.01) {
      obstacle_x = std::min(obstacle_x, v.state.x);
    }
  }
  int end = static_cast<int>(run.steps.size()) - 1;
  for (std::size_t i = 0; i < run.steps.size(); ++i) {
    bool all_past = true;
    for (const auto& v : run.steps[i].vehicles) {
      const bool past = v.state.x - v.spec.length_m / 2.0 > obstacle_x;
      const bool halted = std::abs(v.state.speed) < kHalted_mps;
      if (v.spec.kind == record::VehicleKind::kMev && !past && !halted) all_past = false;
    }
    if (all_past) {
      end = static_cast<int>(i);
      break;
    }
  }
  end = std::max(end, 3);
  for (int k = 0; k < 4; ++k)
    spec.panels.push_back(panel(run, static_cast<int>(std::lround(end * k / 3.0))));
}

// Fig. 5: the four steps whose planned swerves flip direction most often.
void fig5_panels(const record::RunRecord& run, FigureSpec& spec) {
  need_steps(run, 4, 5);
  std::vector<double> d;
  for (const auto& s : run.steps) {
    const auto* m1 = find(s, "M1");
    if (m1 == nullptr) throw InputError(run.scenario.name, "Fig. 5 needs a vehicle M1");
    d.push_back(planned_swerve(*m1));
  }
  int best = 0, best_flips = -1;
  for (std::size_t k = 0; k + 3 < d.size(); ++k) {
    int flips = 0;
    for (std::size_t j = k; j + 2 <= k + 3; ++j) {
      const double a = d[j + 1] - d[j], b = d[j + 2] - d[j + 1];
      if (a * b < 0.0 && std::abs(a) > 0.05 && std::abs(b) > 0.05) ++flips;
    }
    if (flips > best_flips) {
      best_flips = flips;
      best = static_cast<int>(k);
    }
  }
  for (int k = 0; k < 4; ++k) spec.panels.push_back(panel(run, best + k));
}

}  // namespace

FigureSpec paper_figure_spec(int number, const record::RunRecord& run) {
  const auto& figs = paper_figures();
  if (number < 1 || number > static_cast<int>(figs.size())) {
    throw InputError("figure", fmt::format("no Fig. {} in the paper (1..5)", number));
  }
  FigureSpec spec;
  spec.caption = figs[static_cast<std::size_t>(number - 1)].caption;
  spec.view = run.scenario.view;  // the scenario's [view], else fitted to the panels
  switch (number) {
    case 1:
      fig1_panels(run, spec);
      break;
    case 2:
      need_steps(run, 7, 2);
      spec.panels.push_back(panel(run, 6));
      break;
    case 3:
      fig3_panels(run, spec);
      break;
    case 4:
      fig4_panels(run, spec);
      break;
    case 5:
      fig5_panels(run, spec);
      break;
    default:
      break;
  }
  return spec;
}

}  // namespace dvp::render
