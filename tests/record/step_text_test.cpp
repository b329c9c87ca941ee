// The steps are written as text without a tree (record/src/step_text.cpp): the bytes
// must be those nlohmann's dump(1) prints for the document, whatever the values hold.
#include "step_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dvp/base/splitmix.hpp"
#include "dvp/record/record.hpp"
#include "dvp/sim/simulator.hpp"

namespace dvp::record {
namespace {

// The document as nlohmann prints it: parsed into an ordered tree and printed again.
std::string as_nlohmann_prints(const std::string& text) {
  return nlohmann::ordered_json::parse(text).dump(1) + "\n";
}

RunRecord simulated() {
  Scenario sc;
  sc.name = "step-text";
  sc.duration_s = 0.2;
  sc.weights = default_weights();
  sc.vehicles.push_back({{"M1", VehicleKind::kMev, 4.0, 1.8}, {0, 1.25, 0, 15, 0, 0}});
  sc.vehicles.push_back({{"M\"2\\ é", VehicleKind::kMev, 4.5, 1.9, Mode::kNonCooperative},
                         {-9, 4.5, 0.01, 12, 0, 0}});
  sc.vehicles.push_back({{"H1", VehicleKind::kHdv, 4.0, 1.8}, {22, 1.25, 0, 0, 0, 0}});
  return sim::simulate(sc, {1});
}

TEST(StepText, SimulatedStepsAreTheTreesBytes) {
  RunRecord r = simulated();
  ASSERT_GE(r.steps.size(), 2u);
  r.steps[1].vehicles[0].lost_by = {"M\"2\\ é", "M3"};  // receivers that lost a broadcast
  const std::string text = to_json_text(r);
  EXPECT_EQ(text, as_nlohmann_prints(text));
}

// Numbers of every magnitude, signed zeros, integers as doubles, and what JSON cannot
// hold (NaN and infinities print as null, as nlohmann prints them).
TEST(StepText, NumbersAndEdgeValuesAreTheTreesBytes) {
  RunRecord r = simulated();
  SplitMix64 rng(7);
  const double specials[] = {0.0,
                             -0.0,
                             1.0,
                             -1.0,
                             1e-300,
                             5e-324,
                             1.7976931348623157e308,
                             1e21,
                             1e-7,
                             0.1,
                             123456789.0,
                             std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity()};
  std::size_t k = 0;
  auto next = [&] {
    if (k < std::size(specials)) return specials[k++];
    const std::uint64_t bits = rng.next();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  };
  for (auto& st : r.steps) {
    for (auto& v : st.vehicles) {
      v.state.x = next();
      v.state.yaw_rate = next();
      v.importance = next();
      if (v.planned) {
        v.planned->cost = next();
        for (auto& p : v.planned->points) p = {next(), next()};
      }
      if (v.forecast) v.forecast->clear();  // an empty list
    }
  }
  const std::string text = to_json_text(r);
  EXPECT_EQ(text, nlohmann::ordered_json::parse(text).dump(1) + "\n");
  std::string number;
  detail::append_number(number, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(number, "null");
}

TEST(StepText, NoStepsAndNoVehicles) {
  RunRecord r = simulated();
  for (auto& st : r.steps) st.vehicles.clear();
  std::string text = to_json_text(r);
  EXPECT_EQ(text, as_nlohmann_prints(text));
  r.steps.clear();
  text = to_json_text(r);
  EXPECT_EQ(text, as_nlohmann_prints(text));
}

}  // namespace
}  // namespace dvp::record

namespace dvp::record {
namespace {

// Steps made on several threads in chunks of about a megabyte: the same bytes as on one,
// for a record of many chunks and for one of fewer steps than threads.
TEST(StepText, SameBytesOnAnyThreadCount) {
  RunRecord r = simulated();
  const std::vector<StepRecord> few = r.steps;
  while (r.steps.size() < 6000) r.steps.insert(r.steps.end(), few.begin(), few.end());
  const std::string one = [&] {
    std::ostringstream out;
    write_json(r, out, 1);
    return out.str();
  }();
  ASSERT_GT(one.size(), std::size_t{4} << 20);
  EXPECT_EQ(one, to_json_text(r));
  for (const int threads : {2, 3, 0}) {
    std::ostringstream out;
    write_json(r, out, threads);
    EXPECT_EQ(out.str(), one) << threads << " threads";
  }
  r.steps.resize(1);
  std::ostringstream a, b;
  write_json(r, a, 1);
  write_json(r, b, 4);
  EXPECT_EQ(a.str(), b.str());
}

}  // namespace
}  // namespace dvp::record
