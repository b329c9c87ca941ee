// The V2V link's faults (I.B, II.E): latency, loss and the timeout after which a receiver
// perceives a silent sender as an HDV, checked on Simulation's phases step by step
// against an independent account of what each receiver should hold.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "dvp/sim/simulator.hpp"
#include "simulation.hpp"

namespace dvp::sim {
namespace {

// Three cooperating MEVs in three lanes and an obstacle: everyone hears everyone.
Scenario three_mevs(const V2v& link, double duration_s = 2.0) {
  Scenario sc;
  sc.duration_s = duration_s;
  sc.seed = 5;
  sc.v2v = link;
  for (int i = 0; i < 3; ++i) {
    sc.vehicles.push_back({{fmt::format("M{}", i + 1), VehicleKind::kMev, 4.0, 1.8},
                           {-6.0 * i, 1.25 + 2.5 * i, 0, 12, 0, 0}});
  }
  sc.vehicles.push_back({{"H1", VehicleKind::kHdv, 4.0, 1.8}, {30, 3.75, 0, 0, 0, 0}});
  return sc;
}

// Runs the phases, calling check(sim, step) after each prepare().
template <typename F>
RunRecord drive(const Scenario& sc, F&& check) {
  RunRecord r;
  r.scenario = sc;
  Simulation sim(r.scenario);
  for (int k = 0; k <= sc.steps(); ++k) {
    sim.prepare();
    check(sim, k);
    sim.plan(1);
    r.steps.push_back(sim.record());
    if (k < sc.steps()) sim.commit(r.collisions);
  }
  return r;
}

TEST(V2v, LatencyKShiftsWhatAReceiverSeesByKSteps) {
  for (const int k : {1, 2, 5}) {
    int checked = 0;
    drive(three_mevs({k, 0.0, 10}), [&](const Simulation& sim, int step) {
      for (std::size_t m = 0; m < 3; ++m) {
        for (std::size_t j = 0; j < 3; ++j) {
          if (j == m) continue;
          const auto heard = sim.heard_from(m, j);
          if (step == 0 || step < k) {
            EXPECT_FALSE(heard) << "latency " << k << " step " << step;  // nothing has arrived yet
          } else {
            ASSERT_TRUE(heard) << "latency " << k << " step " << step;
            EXPECT_EQ(*heard, step - k);
            ++checked;
          }
        }
        EXPECT_FALSE(sim.heard_from(m, 3));  // the HDV broadcasts nothing
      }
    });
    EXPECT_GT(checked, 0);
  }
}

TEST(V2v, ALostMessageIsNotUsedAndAnOldOneTimesOut) {
  const V2v link{2, 0.6, 4};
  const Scenario sc = three_mevs(link, 4.0);
  int aged = 0, fallback = 0;
  // Independently: the newest message sent at or before step - latency that was not
  // lost on the way to this receiver, used while at most timeout_steps old.
  const RunRecord r = drive(sc, [&](const Simulation& sim, int step) {
    for (std::size_t m = 0; m < 3; ++m) {
      for (std::size_t j = 0; j < 3; ++j) {
        if (j == m) continue;
        std::optional<int> newest;
        for (int sent = step - link.latency_steps; sent >= 0 && !newest; --sent) {
          if (!v2v_lost(link, sc.seed, sent, j, m)) newest = sent;
        }
        if (step == 0 || (newest && step - *newest > link.timeout_steps)) newest.reset();
        EXPECT_EQ(sim.heard_from(m, j), newest)
            << "receiver " << m << " sender " << j << " step " << step;
        if (newest && step - *newest > link.latency_steps) ++aged;
        if (!newest && step > link.latency_steps) ++fallback;
      }
    }
  });
  EXPECT_GT(aged, 0);      // the test met messages older than the latency
  EXPECT_GT(fallback, 0);  // and senders perceived as HDVs after the timeout
  // What was lost is recorded with the step it was sent at, by receiver.
  for (const auto& st : r.steps) {
    for (std::size_t j = 0; j < 3; ++j) {
      std::vector<std::string> expected;
      for (std::size_t m = 0; m < 3; ++m) {
        if (m != j && v2v_lost(link, sc.seed, st.step, j, m))
          expected.push_back(sc.vehicles[m].spec.id);
      }
      EXPECT_EQ(st.vehicles[j].lost_by, expected) << "step " << st.step;
    }
  }
}

TEST(V2v, LossDrawsAreSeededAndNearTheirRate) {
  int lost = 0;
  const V2v link{1, 0.3, 10};
  for (int s = 0; s < 2000; ++s) lost += v2v_lost(link, 9, s, 0, 1);
  EXPECT_NEAR(lost / 2000.0, 0.3, 0.04);
  EXPECT_FALSE(v2v_lost({1, 0.0, 10}, 9, 3, 0, 1));
  EXPECT_TRUE(v2v_lost({1, 1.0, 10}, 9, 3, 0, 1));
  EXPECT_EQ(v2v_lost(link, 9, 3, 0, 1), v2v_lost(link, 9, 3, 0, 1));
}

// Loss makes each receiver's view its own; the record must still not depend on threads.
TEST(V2v, LossyRecordIsTheSameAtEveryThreadCount) {
  const Scenario sc = three_mevs({3, 0.3, 6});
  const RunRecord one = simulate(sc, {1});
  EXPECT_TRUE(simulate(sc, {2}) == one);
  EXPECT_TRUE(simulate(sc, {3}) == one);
}

}  // namespace
}  // namespace dvp::sim
