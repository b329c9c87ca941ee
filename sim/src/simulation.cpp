#include "simulation.hpp"

#include <algorithm>
#include <cmath>

#include "dvp/sim/geometry.hpp"

namespace dvp::sim {
namespace {

OrientedBox box_of(const VehicleSpec& spec, const VehicleState& s) {
  return {{s.x, s.y}, s.heading, spec.length_m / 2, spec.width_m / 2};
}

std::vector<VehicleState> broadcast_states(const VehicleState& start, const std::vector<TrajectoryPoint>& points) {
  std::vector<VehicleState> s;
  s.reserve(points.size() + 1);
  s.push_back(start);
  for (const auto& p : points) s.push_back(p.state);
  return s;
}

TrajectoryRecord record_of(const std::vector<VehicleState>& states, double cost) {
  TrajectoryRecord t;
  t.cost = cost;
  for (std::size_t j = 1; j < states.size(); ++j) t.points.push_back({states[j].x, states[j].y});
  return t;
}

}  // namespace

Simulation::Simulation(const Scenario& scenario) : sc_(scenario) {
  for (std::size_t i = 0; i < sc_.vehicles.size(); ++i) {
    actors_.push_back({sc_.vehicles[i].spec, sc_.vehicles[i].initial, false});
    radius_.push_back(std::hypot(sc_.vehicles[i].spec.length_m, sc_.vehicles[i].spec.width_m) / 2);
    if (sc_.vehicles[i].spec.kind == VehicleKind::kMev) mev_index_.push_back(i);
    if (sc_.vehicles[i].spec.kind == VehicleKind::kMev && !sc_.vehicles[i].spec.cooperating())
      any_non_cooperative_ = true;
  }
  const std::size_t n = actors_.size(), m = mev_index_.size();
  inbox_.resize(n);
  hdv_track_.resize(n);
  planned_track_.resize(n);
  desired_track_.resize(n);
  warm_planned_.resize(m);
  warm_desired_.resize(m);
  workers_.resize(1);
  results_.resize(m);
}

void Simulation::prepare() {
  const Prediction& pred = sc_.prediction;
  // Control periods are fixed on the clock (Prediction::block_of): when one has passed,
  // last step's solutions lose their first block, so each plan carries on where the
  // previous one left off.
  const double t = step_ * sc_.dt_s;
  phase_s_ = t - static_cast<double>(pred.period_of(t)) * pred.block_s();
  const auto blocks = static_cast<std::size_t>(pred.blocks_touched(phase_s_));
  const long passed = step_ == 0 ? 0 : pred.period_of(t) - pred.period_of((step_ - 1) * sc_.dt_s);
  for (auto* warm : {&warm_planned_, &warm_desired_}) {
    for (auto& w_m : *warm) {
      w_m.erase(w_m.begin(), w_m.begin() + std::min<long>(passed, static_cast<long>(w_m.size())));
      w_m.resize(blocks);
    }
  }
  // Tracks of the previous step, made once for every receiver (they share time grids).
  const bool have_previous = !sensed_.empty();
  for (std::size_t j = 0; j < actors_.size() && have_previous; ++j) {
    const auto& a = actors_[j];
    for (Track* t_j : {&hdv_track_[j], &planned_track_[j], &desired_track_[j]}) {
      t_j->half_length_m = a.spec.length_m / 2;
      t_j->half_width_m = a.spec.width_m / 2;
    }
    // II.F sensing: every vehicle's forecast from its state one step old, for whoever
    // perceives it as non-cooperating (HDVs by all; any vehicle by a non-cooperative MEV;
    // a non-cooperative MEV by all, IV.A).
    if (a.spec.kind == VehicleKind::kHdv || !a.spec.cooperating() || any_non_cooperative_) {
      predict_hdv(sensed_[j], sc_.dt_s, pred, hdv_track_[j]);
    }
    if (inbox_[j]) {
      resample_broadcast(inbox_[j]->planned, sc_.dt_s, pred, planned_track_[j]);
      resample_broadcast(inbox_[j]->desired, sc_.dt_s, pred, desired_track_[j]);
    }
  }
  // Nothing is known at step 0 (no sensing or message yet), so nobody is avoided.
  seen_.clear();
  seen_alone_.clear();
  for (std::size_t j = 0; j < actors_.size() && have_previous; ++j) {
    const auto& spec = actors_[j].spec;
    const auto as_hdv = cost::Seen{VehicleKind::kHdv, &hdv_track_[j], nullptr, nullptr, std::nullopt};
    seen_.push_back(spec.cooperating() ? cost::Seen{VehicleKind::kMev, &hdv_track_[j], &planned_track_[j],
                                                    &desired_track_[j],
                                                    inbox_[j] ? std::optional<double>(inbox_[j]->importance)
                                                              : std::nullopt}
                                       : as_hdv);
    seen_alone_.push_back(as_hdv);
  }
}

void Simulation::plan_one(std::size_t m, int worker) {
  const auto& a = actors_[mev_index_[m]];
  auto& res = results_[m];
  const std::size_t blocks = warm_planned_[m].size();
  if (a.collided) {  // halted for good: broadcasts standing still, asks for nothing
    res = PlanResult{{std::vector<Controls>(blocks), 0.0}, {std::vector<Controls>(blocks), 0.0}, 0.0, 0};
    return;
  }
  Worker& w = workers_[static_cast<std::size_t>(worker)];
  cost::opponents_for(a.spec.cooperating() ? seen_ : seen_alone_, mev_index_[m], sc_.weights, w.planned_opp,
                      w.desired_opp);
  const PlanInput in{a.spec,           a.state,          phase_s_,         sc_.prediction,
                     sc_.road,         sc_.weights,      w.planned_opp,    w.desired_opp,
                     warm_planned_[m], warm_desired_[m], !a.spec.cooperating()};
  res = plan_update(in, sc_.planner, w.scratch);
}

void Simulation::plan(int threads) {
  // Each m writes only its own result slot and no result depends on what a scratch held
  // before (planner.hpp), so neither the thread count nor which worker takes which MEV
  // can change results.
  const std::size_t n = mev_index_.size();
  threads = std::clamp(threads, 1, std::max(static_cast<int>(n), 1));
  if (!pool_ || pool_->workers() != threads) {
    pool_.reset();
    pool_ = std::make_unique<WorkerPool>(threads);
    workers_.resize(static_cast<std::size_t>(threads));
  }
  pool_->run(n, [this](int worker, std::size_t m) { plan_one(m, worker); });
}

StepRecord Simulation::record() {
  StepRecord st{step_, step_ * sc_.dt_s, {}};
  for (std::size_t j = 0; j < actors_.size(); ++j) {
    const auto& a = actors_[j];
    st.vehicles.push_back({a.spec, a.state, a.collided, {}, {}, 0.0, std::nullopt});
    if (a.spec.kind == VehicleKind::kHdv && !sensed_.empty()) {
      auto& forecast = st.vehicles.back().forecast.emplace();
      for (const auto& p : hdv_track_[j].points) forecast.push_back({p.x, p.y});
    }
  }
  std::vector<std::optional<Message>> outbox(actors_.size());
  std::vector<TrajectoryPoint> pts;
  for (std::size_t m = 0; m < mev_index_.size(); ++m) {
    const std::size_t j = mev_index_[m];
    const auto& res = results_[m];
    warm_planned_[m] = res.planned.controls;
    warm_desired_[m] = res.desired.controls;
    if (!actors_[j].spec.cooperating()) {  // IV.A: records its plan, broadcasts nothing
      predict(actors_[j].state, res.planned.controls, sc_.prediction, phase_s_, pts);
      const auto planned = broadcast_states(actors_[j].state, pts);
      st.vehicles[j].planned = record_of(planned, res.planned.cost);
      st.vehicles[j].desired = st.vehicles[j].planned;
      continue;
    }
    Message msg;
    predict(actors_[j].state, res.planned.controls, sc_.prediction, phase_s_, pts);
    msg.planned = broadcast_states(actors_[j].state, pts);
    predict(actors_[j].state, res.desired.controls, sc_.prediction, phase_s_, pts);
    msg.desired = broadcast_states(actors_[j].state, pts);
    msg.importance = res.importance;
    st.vehicles[j].planned = record_of(msg.planned, res.planned.cost);
    st.vehicles[j].desired = record_of(msg.desired, res.desired.cost);
    st.vehicles[j].importance = res.importance;
    outbox[j] = std::move(msg);
  }
  // Delivered now, first read by prepare() at the next step (II.E one-step delay).
  inbox_ = std::move(outbox);
  return st;
}

void Simulation::commit(std::vector<CollisionRecord>& collisions) {
  const Weights& w = sc_.weights;
  sensed_.clear();
  for (const auto& a : actors_) sensed_.push_back(a.state);
  for (std::size_t m = 0; m < mev_index_.size(); ++m) {
    auto& a = actors_[mev_index_[m]];
    if (a.collided) continue;
    a.state = advance(a.state, results_[m].planned.controls.front(), sc_.dt_s);
  }
  for (auto& a : actors_) {
    if (a.spec.kind == VehicleKind::kHdv && !a.collided) a.state = advance(a.state, {}, sc_.dt_s);
  }
  ++step_;
  // II.B.1: un-inflated rectangles that overlap stop both vehicles at once; each pair
  // is recorded once. A pair whose centres are farther apart along x than their bounding
  // circles reach (plus a margin far above the rounding of boxes_overlap's own circle
  // test) cannot overlap, so it skips the box test: exact, and cheap on a dense road
  // (issue 14). A non-finite x fails the comparison and gets the full test.
  constexpr double kMarginM = 1e-6;
  for (std::size_t i = 0; i < actors_.size(); ++i) {
    for (std::size_t j = i + 1; j < actors_.size(); ++j) {
      auto& a = actors_[i];
      auto& b = actors_[j];
      if (std::abs(a.state.x - b.state.x) > radius_[i] + radius_[j] + kMarginM) continue;
      if (!boxes_overlap(box_of(a.spec, a.state), box_of(b.spec, b.state))) continue;
      const bool seen = std::any_of(collisions.begin(), collisions.end(), [&](const CollisionRecord& c) {
        return c.a == a.spec.id && c.b == b.spec.id;
      });
      if (seen) continue;
      const bool mev_pair = a.spec.kind == VehicleKind::kMev && b.spec.kind == VehicleKind::kMev;
      const auto ta = track_point(a.state), tb = track_point(b.state);
      const double severity = cost::collision_severity(ta.vx, ta.vy, tb.vx, tb.vy);
      collisions.push_back({step_, a.spec.id, b.spec.id, (mev_pair ? w.collision_mev : w.collision_hdv) * severity});
      for (auto* v : {&a, &b}) {
        v->collided = true;
        v->state.speed = v->state.accel = v->state.yaw_rate = 0.0;
      }
    }
  }
}

}  // namespace dvp::sim
