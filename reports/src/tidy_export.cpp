#include "dvp/reports/tidy_export.hpp"

#include <fmt/format.h>

#include "dvp/base/csv.hpp"

namespace dvp::reports {
namespace {

std::string num(double v) { return fmt::format("{}", v); }

}  // namespace

std::string vehicle_steps_csv(const record::RunRecord& run) {
  std::string out = std::string(kVehicleStepsCsvHeader) + "\n";
  for (const auto& st : run.steps) {
    for (const auto& v : st.vehicles) {
      const bool mev = v.spec.kind == record::VehicleKind::kMev;
      const auto& s = v.state;
      out += fmt::format(
          "{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", st.step, num(st.t_s), csv_field(v.spec.id),
          record::to_string(v.spec.kind), mev ? record::to_string(v.spec.mode) : "", num(s.x),
          num(s.y), num(s.heading), num(s.speed), num(s.accel),
          mev ? num(v.importance) : std::string(), v.planned ? num(v.planned->cost) : std::string(),
          v.desired ? num(v.desired->cost) : std::string(), v.collided ? "true" : "false");
    }
  }
  return out;
}

std::string predicted_points_csv(const record::RunRecord& run) {
  std::string out = std::string(kPredictedPointsCsvHeader) + "\n";
  const double dt = run.scenario.prediction.dt_s;
  for (const auto& st : run.steps) {
    for (const auto& v : st.vehicles) {
      const std::string id = csv_field(v.spec.id);
      for (const auto& [name, trajectory] :
           {std::pair{"planned", &v.planned}, std::pair{"desired", &v.desired}}) {
        if (!*trajectory) continue;
        const auto& points = (*trajectory)->points;
        for (std::size_t k = 0; k < points.size(); ++k) {
          out += fmt::format("{},{},{},{},{},{},{}\n", st.step, id, name, k,
                             num(st.t_s + static_cast<double>(k + 1) * dt), num(points[k].x),
                             num(points[k].y));
        }
      }
    }
  }
  return out;
}

}  // namespace dvp::reports
