#include "simulation.hpp"

#include <algorithm>
#include <cmath>

#include "dvp/base/splitmix.hpp"
#include "dvp/record/geometry.hpp"
#include "record_names.hpp"

namespace dvp::sim {
namespace {

// The states a plan reaches, from where it starts (what a message holds).
void broadcast_states(const VehicleState& start, const std::vector<TrajectoryPoint>& points,
                      std::vector<VehicleState>& out) {
  out.clear();
  out.push_back(start);
  for (const auto& p : points) out.push_back(p.state);
}

TrajectoryRecord record_of(const std::vector<VehicleState>& states, double cost) {
  TrajectoryRecord t;
  t.cost = cost;
  t.points.reserve(states.size());
  for (std::size_t j = 1; j < states.size(); ++j) t.points.push_back({states[j].x, states[j].y});
  return t;
}

// A track of `spec`'s vehicle: its rectangle's half sizes (III.B).
void size_for(Track& t, const VehicleSpec& spec) {
  t.half_length_m = spec.length_m / 2;
  t.half_width_m = spec.width_m / 2;
}

// Purposes of the seeded draws (splitmix.hpp's keys), so noise and loss never share one.
constexpr std::uint64_t kNoiseDraw = 1, kLossDraw = 2;

}  // namespace

bool v2v_lost(const V2v& link, std::uint64_t seed, int sent, std::size_t sender,
              std::size_t receiver) {
  return link.loss > 0.0 && keyed_unit(seed, {kLossDraw, static_cast<std::uint64_t>(sent), sender,
                                              receiver}) < link.loss;
}

Simulation::Simulation(const Scenario& scenario) : sc_(scenario) {
  for (std::size_t i = 0; i < sc_.vehicles.size(); ++i) {
    actors_.push_back({sc_.vehicles[i].spec, sc_.vehicles[i].initial, false});
    radius_.push_back(std::hypot(sc_.vehicles[i].spec.length_m, sc_.vehicles[i].spec.width_m) / 2);
    if (sc_.vehicles[i].spec.kind == VehicleKind::kMev) mev_index_.push_back(i);
    if (sc_.vehicles[i].spec.kind == VehicleKind::kMev && !sc_.vehicles[i].spec.cooperating())
      any_non_cooperative_ = true;
  }
  const std::size_t n = actors_.size(), m = mev_index_.size();
  history_.assign(static_cast<std::size_t>(sc_.v2v.timeout_steps) + 1,
                  std::vector<std::optional<Message>>(n));
  if (sc_.v2v.loss > 0.0) {
    received_.assign(m, std::vector<int>(n, -1));
    heard_.resize(n);
  }
  own_last_.resize(m);
  own_planned_track_.resize(m);
  own_desired_track_.resize(m);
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
  if (sensed_
          .empty()) {  // step 0: nothing is known (no sensing or message yet), so nobody is avoided
    seen_.clear();
    seen_alone_.clear();
    return;
  }
  const V2v& link = sc_.v2v;
  for (std::size_t j = 0; j < actors_.size(); ++j) {
    const auto& a = actors_[j];
    for (Track* t_j : {&hdv_track_[j], &planned_track_[j], &desired_track_[j]})
      size_for(*t_j, a.spec);
    // II.F sensing: every vehicle's forecast from its state one step old, for whoever
    // perceives it as non-cooperating (HDVs by all; any vehicle by a non-cooperative MEV;
    // a non-cooperative MEV by all, IV.A; an MEV whose messages do not arrive, [v2v]).
    const bool link_may_fail = link.loss > 0.0 || step_ < link.latency_steps;
    if (a.spec.kind == VehicleKind::kHdv || !a.spec.cooperating() || any_non_cooperative_ ||
        link_may_fail) {
      predict_hdv(sensed_[j], sc_.dt_s, pred, hdv_track_[j]);
    }
  }
  // Stickiness (IV.C.2): each MEV's own plans of the previous step on this step's grid;
  // its own memory, not a message, so the link's faults do not touch it.
  for (std::size_t m = 0; m < mev_index_.size() && sc_.planner.stickiness > 0.0; ++m) {
    for (Track* t : {&own_planned_track_[m], &own_desired_track_[m]})
      size_for(*t, actors_[mev_index_[m]].spec);
    resample_broadcast(own_last_[m].planned, sc_.dt_s, pred, own_planned_track_[m]);
    resample_broadcast(own_last_[m].desired, sc_.dt_s, pred, own_desired_track_[m]);
  }
  // II.E: the broadcasts made latency_steps ago arrive now (one step in the paper).
  const int sent = step_ - link.latency_steps;
  if (link.loss > 0.0) {
    prepare_lossy_view(sent);
  } else {
    prepare_shared_view(sent);
  }
  seen_alone_.clear();
  for (std::size_t j = 0; j < actors_.size(); ++j) {
    seen_alone_.push_back(cost::Seen{VehicleKind::kHdv, &hdv_track_[j], nullptr, nullptr,
                                     std::nullopt, sensed_lane(j)});
  }
  if (link.loss == 0.0) sort_into_cells(seen_, cells_);
  if (any_non_cooperative_) sort_into_cells(seen_alone_, cells_alone_);
}

void Simulation::sort_into_cells(const std::vector<cost::Seen>& seen, cost::Cells& out) {
  // Each actor's entry covers every track its opponents use (cost::opponents_for).
  boxes_.clear();
  out.widest_half_length_m = out.widest_half_width_m = 0.0;
  for (std::size_t j = 0; j < seen.size(); ++j) {
    const cost::Seen& s = seen[j];
    Bounds b{Bounds::kInf, -Bounds::kInf, Bounds::kInf, -Bounds::kInf};  // no opponents
    for (const Track* t :
         {s.kind == VehicleKind::kHdv ? s.hdv : nullptr, s.importance ? s.planned : nullptr,
          s.importance ? s.desired : nullptr}) {
      if (!t) continue;
      b = {std::min(b.x_min, t->bounds.x_min), std::max(b.x_max, t->bounds.x_max),
           std::min(b.y_min, t->bounds.y_min), std::max(b.y_max, t->bounds.y_max)};
      out.widest_half_length_m = std::max(out.widest_half_length_m, t->half_length_m);
      out.widest_half_width_m = std::max(out.widest_half_width_m, t->half_width_m);
    }
    boxes_.push_back(b);
  }
  cost::sort_into_cells(boxes_, out);
}

int Simulation::sensed_lane(std::size_t j) const { return sc_.road.lane_at(sensed_[j].y); }

const Simulation::Message* Simulation::message(std::size_t sender, int sent) const {
  if (sent < 0) return nullptr;
  const auto& slot = history_[static_cast<std::size_t>(sent) % history_.size()][sender];
  return slot && slot->sent_step == sent ? &*slot : nullptr;
}

std::optional<int> Simulation::heard_from(std::size_t m, std::size_t actor) const {
  if (sensed_.empty()) return std::nullopt;
  const int sent = received_.empty() ? step_ - sc_.v2v.latency_steps : received_[m][actor];
  if (sent < 0 || step_ - sent > sc_.v2v.timeout_steps || !message(actor, sent))
    return std::nullopt;
  return sent;
}

void Simulation::prepare_shared_view(int sent) {
  // Every receiver holds the same messages: tracks made once for all (they share time grids).
  const Prediction& pred = sc_.prediction;
  const double age_s = static_cast<double>(step_ - sent) * sc_.dt_s;
  seen_.clear();
  for (std::size_t j = 0; j < actors_.size(); ++j) {
    const auto& spec = actors_[j].spec;
    const Message* msg = spec.cooperating() ? message(j, sent) : nullptr;
    if (msg) {
      resample_broadcast(msg->planned, age_s, pred, planned_track_[j]);
      resample_broadcast(msg->desired, age_s, pred, desired_track_[j]);
      seen_.push_back({VehicleKind::kMev, &hdv_track_[j], &planned_track_[j], &desired_track_[j],
                       msg->importance, sensed_lane(j)});
    } else {
      seen_.push_back(
          {VehicleKind::kHdv, &hdv_track_[j], nullptr, nullptr, std::nullopt, sensed_lane(j)});
    }
  }
}

void Simulation::prepare_lossy_view(int sent) {
  const Prediction& pred = sc_.prediction;
  for (std::size_t m = 0; m < mev_index_.size(); ++m) {
    if (!actors_[mev_index_[m]].spec.cooperating()) continue;
    for (std::size_t j = 0; j < actors_.size(); ++j) {
      if (j != mev_index_[m] && message(j, sent) &&
          !v2v_lost(sc_.v2v, sc_.seed, sent, j, mev_index_[m]))
        received_[m][j] = sent;
    }
  }
  // The tracks of every message some receiver still uses, once per (sender, step).
  for (std::size_t j = 0; j < actors_.size(); ++j) {
    auto& heard = heard_[j];
    std::size_t used = 0;
    for (std::size_t m = 0; m < mev_index_.size(); ++m) {
      const auto h_m = heard_from(m, j);
      if (!h_m) continue;
      const int r = *h_m;
      if (std::any_of(heard.begin(), heard.begin() + static_cast<long>(used),
                      [&](const Heard& h) { return h.sent_step == r; }))
        continue;
      if (used == heard.size()) heard.emplace_back();
      Heard& h = heard[used++];
      h.sent_step = r;
      const double age_s = static_cast<double>(step_ - r) * sc_.dt_s;
      for (Track* t : {&h.planned, &h.desired}) size_for(*t, actors_[j].spec);
      resample_broadcast(message(j, r)->planned, age_s, pred, h.planned);
      resample_broadcast(message(j, r)->desired, age_s, pred, h.desired);
    }
    heard.resize(used);
  }
}

void Simulation::seen_by(std::size_t m, std::vector<cost::Seen>& out) const {
  out.clear();
  for (std::size_t j = 0; j < actors_.size(); ++j) {
    const auto r = heard_from(m, j);
    const auto it = std::find_if(heard_[j].begin(), heard_[j].end(),
                                 [&](const Heard& h) { return r && h.sent_step == *r; });
    if (it != heard_[j].end()) {
      out.push_back({VehicleKind::kMev, &hdv_track_[j], &it->planned, &it->desired,
                     message(j, *r)->importance, sensed_lane(j)});
    } else {  // no message, or too old: perceived as an HDV (II.F)
      out.push_back(
          {VehicleKind::kHdv, &hdv_track_[j], nullptr, nullptr, std::nullopt, sensed_lane(j)});
    }
  }
}

void Simulation::plan_one(std::size_t m, int worker) {
  const auto& a = actors_[mev_index_[m]];
  auto& res = results_[m];
  if (a.collided) {  // halted for good: broadcasts standing still, asks for nothing
    const std::size_t blocks = warm_planned_[m].size();
    res = PlanResult{
        {std::vector<Controls>(blocks), 0.0}, {std::vector<Controls>(blocks), 0.0}, 0.0, 0};
    return;
  }
  res = plan_update(plan_input(m, worker), sc_.planner,
                    workers_[static_cast<std::size_t>(worker)].scratch);
}

PlanInput Simulation::plan_input(std::size_t m, int worker) {
  const auto& a = actors_[mev_index_[m]];
  Worker& w = workers_[static_cast<std::size_t>(worker)];
  const bool per_receiver = !received_.empty() && a.spec.cooperating() && !sensed_.empty();
  if (per_receiver) seen_by(m, w.seen);
  const bool shared =
      !per_receiver && (a.spec.cooperating() ? received_.empty() : any_non_cooperative_);
  cost::opponents_for(per_receiver           ? w.seen
                      : a.spec.cooperating() ? seen_
                                             : seen_alone_,
                      mev_index_[m], sc_.weights, sc_.planner.lane_priority, w.planned_opp,
                      w.desired_opp, &w.first_planned, &w.first_desired);
  PlanInput in{a.spec,
               a.state,
               phase_s_,
               sc_.prediction,
               sc_.road,
               sc_.weights,
               w.planned_opp,
               w.desired_opp,
               warm_planned_[m],
               warm_desired_[m],
               !a.spec.cooperating()};
  in.cruise_mps = sc_.vehicles[mev_index_[m]].initial.speed;
  if (sc_.planner.stickiness > 0.0 && !sensed_.empty()) {
    in.previous_planned = &own_planned_track_[m];
    in.previous_desired = &own_desired_track_[m];
  }
  if (shared && !sensed_.empty()) {
    in.cells = a.spec.cooperating() ? &cells_ : &cells_alone_;
    in.first_planned = w.first_planned;
    in.first_desired = w.first_desired;
  }
  if (sc_.planner.noise > 0.0) {
    in.noise_key =
        keyed_bits(sc_.seed, {kNoiseDraw, static_cast<std::uint64_t>(step_), mev_index_[m]});
  }
  return in;
}

void Simulation::make_message(std::size_t m, int worker) {
  const auto& a = actors_[mev_index_[m]];
  const PlanResult& res = results_[m];
  std::vector<TrajectoryPoint>& points = workers_[static_cast<std::size_t>(worker)].points;
  Made& made = made_[m];
  Message& msg = made.message;
  msg.sent_step = step_;
  predict(a.state, res.planned.controls, sc_.prediction, phase_s_, points);
  broadcast_states(a.state, points, msg.planned);
  made.planned = record_of(msg.planned, res.planned.cost);
  if (a.spec.cooperating()) {
    predict(a.state, res.desired.controls, sc_.prediction, phase_s_, points);
    broadcast_states(a.state, points, msg.desired);
    made.desired = record_of(msg.desired, res.desired.cost);
  } else {  // IV.A: it desires what it plans (plan_update)
    msg.desired = msg.planned;
    made.desired = made.planned;
  }
  msg.importance = res.importance;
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
  made_.resize(n);
  pool_->run(n, [this](int worker, std::size_t m) {
    plan_one(m, worker);
    make_message(m, worker);
  });
}

StepRecord Simulation::record() {
  StepRecord st{step_, step_ * sc_.dt_s, {}};
  st.vehicles.reserve(actors_.size());
  for (std::size_t j = 0; j < actors_.size(); ++j) {
    const auto& a = actors_[j];
    st.vehicles.push_back({a.spec, a.state, a.collided, {}, {}, 0.0, std::nullopt, {}});
    if (a.spec.kind == VehicleKind::kHdv && !sensed_.empty()) {
      auto& forecast = st.vehicles.back().forecast.emplace();
      for (const auto& p : hdv_track_[j].points) forecast.push_back({p.x, p.y});
    }
  }
  auto& outbox = history_[static_cast<std::size_t>(step_) % history_.size()];
  for (std::size_t m = 0; m < mev_index_.size(); ++m) {
    const std::size_t j = mev_index_[m];
    const auto& res = results_[m];
    warm_planned_[m] = res.planned.controls;
    warm_desired_[m] = res.desired.controls;
    Message& msg = made_[m].message;
    st.vehicles[j].planned = std::move(made_[m].planned);
    st.vehicles[j].desired = std::move(made_[m].desired);
    if (sc_.planner.stickiness > 0.0) own_last_[m] = msg;
    if (!actors_[j].spec.cooperating()) {  // IV.A: records its plan, broadcasts nothing
      outbox[j].reset();
      continue;
    }
    st.vehicles[j].importance = res.importance;
    for (const std::size_t r : mev_index_) {
      if (r != j && actors_[r].spec.cooperating() && v2v_lost(sc_.v2v, sc_.seed, step_, j, r))
        st.vehicles[j].lost_by.push_back(actors_[r].spec.id);
    }
    // The slot's message of timeout_steps + 1 steps ago goes back to made_, whose
    // vectors make_message() then refills without allocating.
    if (!outbox[j]) outbox[j].emplace();
    std::swap(*outbox[j], msg);
  }
  // Kept, first read by prepare() latency_steps later (II.E: one step in the paper).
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
  // II.F: an HDV keeps its speed and heading, unless it replays a recorded track; a
  // replayed HDV is placed where its recording has it at the next step's time (never
  // integrated, so it meets every sample exactly). A collision halts either for good.
  const double next_t = (step_ + 1) * sc_.dt_s;
  for (std::size_t j = 0; j < actors_.size(); ++j) {
    auto& a = actors_[j];
    if (a.spec.kind != VehicleKind::kHdv || a.collided) continue;
    const VehicleSetup& setup = sc_.vehicles[j];
    a.state = setup.follows_track() ? state_on_track(*setup.track, next_t)
                                    : advance(a.state, {}, sc_.dt_s);
  }
  ++step_;
  // II.B.1: un-inflated rectangles that overlap stop both vehicles at once; each pair
  // is recorded once. A pair whose centres are farther apart along x than their bounding
  // circles reach (plus a margin far above the rounding of boxes_overlap's own circle
  // test) cannot overlap, so it skips the box test: exact, and cheap on a dense road
  // too. A non-finite x fails the comparison and gets the full test.
  constexpr double kMarginM = 1e-6;
  for (std::size_t i = 0; i < actors_.size(); ++i) {
    for (std::size_t j = i + 1; j < actors_.size(); ++j) {
      auto& a = actors_[i];
      auto& b = actors_[j];
      if (std::abs(a.state.x - b.state.x) > radius_[i] + radius_[j] + kMarginM) continue;
      if (!boxes_overlap(vehicle_box(a.spec, a.state), vehicle_box(b.spec, b.state))) continue;
      const bool seen = std::any_of(
          collisions.begin(), collisions.end(),
          [&](const CollisionRecord& c) { return c.a == a.spec.id && c.b == b.spec.id; });
      if (seen) continue;
      const bool mev_pair = a.spec.kind == VehicleKind::kMev && b.spec.kind == VehicleKind::kMev;
      const auto ta = track_point(a.state), tb = track_point(b.state);
      const double severity = cost::collision_severity(ta.vx, ta.vy, tb.vx, tb.vy);
      collisions.push_back(
          {step_, a.spec.id, b.spec.id, (mev_pair ? w.collision_mev : w.collision_hdv) * severity});
      for (auto* v : {&a, &b}) {
        v->collided = true;
        v->state.speed = v->state.accel = v->state.yaw_rate = 0.0;
      }
    }
  }
}

}  // namespace dvp::sim
