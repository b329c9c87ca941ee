#pragma once
// Test functions with known minima, on the unit cube: a sphere and Rastrigin's function
// shifted so that the minimum (0) is at `centre`, and a counting batch objective.
#include <cmath>
#include <numbers>

#include "dvp/tune/search.hpp"

namespace dvp::tune::test {

inline Point centre_point(Eigen::Index n) {
  Point c(n);
  for (Eigen::Index i = 0; i < n; ++i)
    c[i] = 0.3 + 0.4 * static_cast<double>(i) / static_cast<double>(n);
  return c;
}

inline double sphere(const Point& x, const Point& c) { return (x - c).squaredNorm(); }

// Rastrigin on [-5.12, 5.12]^n mapped onto the unit cube around c.
inline double rastrigin(const Point& x, const Point& c) {
  double s = 10.0 * static_cast<double>(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double z = (x[i] - c[i]) * 5.12 * 2.0;
    s += z * z - 10.0 * std::cos(2.0 * std::numbers::pi * z);
  }
  return s;
}

template <class F>
BatchObjective batch_of(F f, std::size_t* evaluations = nullptr) {
  return [f, evaluations](const std::vector<Point>& points, std::size_t) {
    std::vector<double> out;
    for (const auto& p : points) out.push_back(f(p));
    if (evaluations) *evaluations += points.size();
    return out;
  };
}

}  // namespace dvp::tune::test
