// The closed loop (II.E): a two-phase step, as RVO2's doStep. Phase 1: every MEV plans
// from the frozen snapshot of the previous step (sensed HDV states and the messages
// broadcast then), in parallel; phase 2: all commands apply at once, then collisions.
#include "dvp/sim/simulator.hpp"

#include <algorithm>
#include <thread>

#include "dvp/sim/geometry.hpp"
#include "outcome.hpp"
#include "planner.hpp"

namespace dvp::sim {
namespace {

// What an MEV broadcast at one step: its states at t_b + j dt, j = 0..n (j = 0 its state
// when planning), for both trajectories, and K.
struct Message {
  std::vector<VehicleState> planned;
  std::vector<VehicleState> desired;
  double importance = 0.0;
};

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

OrientedBox box_of(const VehicleSpec& spec, const VehicleState& s) {
  return {{s.x, s.y}, s.heading, spec.length_m / 2, spec.width_m / 2};
}

// Runs body(i) for i in [0, n) on `threads` threads with a fixed interleaved split;
// each i writes only its own slots, so the split cannot change results.
template <typename F>
void parallel_for(int n, int threads, F&& body) {
  threads = std::clamp(threads, 1, std::max(n, 1));
  if (threads == 1) {
    for (int i = 0; i < n; ++i) body(i);
    return;
  }
  std::vector<std::jthread> pool;
  for (int t = 1; t < threads; ++t) {
    pool.emplace_back([&, t] {
      for (int i = t; i < n; i += threads) body(i);
    });
  }
  for (int i = 0; i < n; i += threads) body(i);
}

struct Actor {
  VehicleSpec spec;
  VehicleState state;
  bool collided = false;
};

}  // namespace

RunRecord simulate(const Scenario& sc, const SimulatorOptions& options) {
  const int threads = options.threads > 0 ? options.threads
                                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const Weights& w = sc.weights;
  const Prediction& pred = sc.prediction;
  const std::size_t n = sc.vehicles.size();
  const std::size_t blocks = static_cast<std::size_t>(pred.control_blocks());

  std::vector<Actor> actors;
  std::vector<int> mev_index;  // actor index of each MEV
  for (std::size_t i = 0; i < n; ++i) {
    actors.push_back({sc.vehicles[i].spec, sc.vehicles[i].initial, false});
    if (sc.vehicles[i].spec.kind == VehicleKind::kMev) mev_index.push_back(static_cast<int>(i));
  }
  const std::size_t mevs = mev_index.size();

  // The previous step as the planners see it (empty at step 0: nothing sensed yet).
  std::vector<VehicleState> sensed;          // per actor
  std::vector<std::optional<Message>> inbox(n);  // per actor (MEVs only)

  std::vector<PlannerScratch> scratch(mevs);
  std::vector<std::vector<Controls>> warm_planned(mevs, std::vector<Controls>(blocks));
  std::vector<std::vector<Controls>> warm_desired(mevs, std::vector<Controls>(blocks));
  std::vector<PlanResult> results(mevs);
  std::vector<std::vector<cost::Opponent>> planned_opp(mevs), desired_opp(mevs);
  std::vector<Track> hdv_track(n), planned_track(n), desired_track(n);
  const PlannerOptions planner_options;

  RunRecord record;
  record.scenario = sc;
  const int steps = sc.steps();
  for (int k = 0; k <= steps; ++k) {
    // Shared views of the previous step, computed once per step for every receiver.
    const bool have_previous = !sensed.empty();
    for (std::size_t j = 0; j < n && have_previous; ++j) {
      const auto& a = actors[j];
      auto size = [&](Track& t) {
        t.half_length_m = a.spec.length_m / 2;
        t.half_width_m = a.spec.width_m / 2;
      };
      if (a.spec.kind == VehicleKind::kHdv) {
        predict_hdv(sensed[j], sc.dt_s, pred, hdv_track[j]);
        size(hdv_track[j]);
      } else if (inbox[j]) {
        resample_broadcast(inbox[j]->planned, sc.dt_s, pred, planned_track[j]);
        resample_broadcast(inbox[j]->desired, sc.dt_s, pred, desired_track[j]);
        size(planned_track[j]);
        size(desired_track[j]);
      }
    }
    for (std::size_t m = 0; m < mevs; ++m) {
      planned_opp[m].clear();
      desired_opp[m].clear();
      for (std::size_t j = 0; j < n && have_previous; ++j) {
        if (static_cast<int>(j) == mev_index[m]) continue;
        if (actors[j].spec.kind == VehicleKind::kHdv) {
          const cost::Opponent o{&hdv_track[j], w.overlap_hdv, w.collision_hdv};
          planned_opp[m].push_back(o);
          desired_opp[m].push_back(o);
        } else if (inbox[j]) {
          const double k_imp = inbox[j]->importance;
          const cost::Opponent des{&desired_track[j], w.overlap_desired * k_imp, w.collision_desired * k_imp};
          planned_opp[m].push_back({&planned_track[j], w.overlap_planned, w.collision_mev});
          planned_opp[m].push_back(des);
          desired_opp[m].push_back(des);
        }
      }
    }

    // Phase 1: plan, in parallel, from the frozen snapshot.
    parallel_for(static_cast<int>(mevs), threads, [&](int m) {
      const auto& a = actors[static_cast<std::size_t>(mev_index[static_cast<std::size_t>(m)])];
      auto& res = results[static_cast<std::size_t>(m)];
      if (a.collided) {  // halted for good: broadcasts standing still, asks for nothing
        res = PlanResult{{std::vector<Controls>(blocks), 0.0}, {std::vector<Controls>(blocks), 0.0}, 0.0, 0};
        return;
      }
      const PlanInput in{a.spec, a.state, pred, sc.road, w, planned_opp[static_cast<std::size_t>(m)],
                         desired_opp[static_cast<std::size_t>(m)], warm_planned[static_cast<std::size_t>(m)],
                         warm_desired[static_cast<std::size_t>(m)]};
      res = plan_update(in, planner_options, scratch[static_cast<std::size_t>(m)]);
    });

    // Record step k and build the messages broadcast at k.
    StepRecord st{k, k * sc.dt_s, {}};
    std::vector<std::optional<Message>> outbox(n);
    for (std::size_t j = 0; j < n; ++j) st.vehicles.push_back({actors[j].spec, actors[j].state, actors[j].collided, {}, {}, 0.0});
    for (std::size_t m = 0; m < mevs; ++m) {
      const auto j = static_cast<std::size_t>(mev_index[m]);
      const auto& res = results[m];
      std::vector<TrajectoryPoint> pts;
      Message msg;
      predict(actors[j].state, res.planned.controls, pred, pts);
      msg.planned = broadcast_states(actors[j].state, pts);
      predict(actors[j].state, res.desired.controls, pred, pts);
      msg.desired = broadcast_states(actors[j].state, pts);
      msg.importance = res.importance;
      st.vehicles[j].planned = record_of(msg.planned, res.planned.cost);
      st.vehicles[j].desired = record_of(msg.desired, res.desired.cost);
      st.vehicles[j].importance = res.importance;
      outbox[j] = std::move(msg);
      warm_planned[m] = res.planned.controls;
      warm_desired[m] = res.desired.controls;
    }
    record.steps.push_back(std::move(st));
    if (k == steps) break;

    // Phase 2: deliver (seen from step k+1 on), sense, apply every command at once.
    inbox = std::move(outbox);
    sensed.clear();
    for (const auto& a : actors) sensed.push_back(a.state);
    for (std::size_t m = 0; m < mevs; ++m) {
      auto& a = actors[static_cast<std::size_t>(mev_index[m])];
      if (a.collided) continue;
      a.state = advance(a.state, results[m].planned.controls.front(), sc.dt_s);
      if (a.state.speed < 0.0) {  // brakes hold at standstill; the model never reverses
        a.state.speed = 0.0;
        a.state.accel = std::max(a.state.accel, 0.0);
      }
    }
    for (auto& a : actors) {
      if (a.spec.kind == VehicleKind::kHdv && !a.collided) a.state = advance(a.state, {}, sc.dt_s);
    }
    // II.B.1: un-inflated rectangles that overlap stop both vehicles at once.
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        auto& a = actors[i];
        auto& b = actors[j];
        if (!boxes_overlap(box_of(a.spec, a.state), box_of(b.spec, b.state))) continue;
        const bool seen = std::any_of(record.collisions.begin(), record.collisions.end(), [&](const CollisionRecord& c) {
          return c.a == a.spec.id && c.b == b.spec.id;
        });
        if (seen) continue;
        const bool mev_pair = a.spec.kind == VehicleKind::kMev && b.spec.kind == VehicleKind::kMev;
        const auto ta = track_point(a.state), tb = track_point(b.state);
        const double severity = cost::collision_severity(ta.vx, ta.vy, tb.vx, tb.vy);
        record.collisions.push_back({k + 1, a.spec.id, b.spec.id, (mev_pair ? w.collision_mev : w.collision_hdv) * severity});
        for (auto* v : {&a, &b}) {
          v->collided = true;
          v->state.speed = v->state.accel = v->state.yaw_rate = 0.0;
        }
      }
    }
  }
  record.outcome = score(record);
  return record;
}

}  // namespace dvp::sim
