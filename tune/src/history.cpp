#include <algorithm>

#include "dvp/tune/search.hpp"

namespace dvp::tune {

Point clamp_unit(Point p) { return p.cwiseMax(0.0).cwiseMin(1.0); }

std::vector<double> History::evaluate(const std::vector<Point>& points, std::size_t sample,
                                      bool report_now) {
  std::vector<Point> batch;
  for (std::size_t i = 0; i < points.size() && i < left(); ++i)
    batch.push_back(clamp_unit(points[i]));
  if (batch.empty()) return {};
  std::vector<double> values = objective_(batch, sample);
  values.resize(batch.size());
  result_.evaluations += batch.size();
  if (sample == 0) {
    for (std::size_t i = 0; i < batch.size(); ++i) {
      if (!have_best_ || values[i] < result_.best_value) {
        have_best_ = true;
        result_.best = batch[i];
        result_.best_value = values[i];
      }
    }
  }
  last_ = {result_.batches, result_.evaluations, sample, values, result_.best, result_.best_value};
  ++result_.batches;
  if (report_now && options_.observer) options_.observer(last_);
  return values;
}

void History::report(const Point& best, double best_value) {
  last_.best = best;
  last_.best_value = best_value;
  if (options_.observer) options_.observer(last_);
}

}  // namespace dvp::tune
