#include "dvp/record/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dvp::record {
namespace {

// The distance from p to the segment a-b.
double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) {
  const double abx = b.x() - a.x(), aby = b.y() - a.y();
  const double len2 = abx * abx + aby * aby;
  double t = len2 > 0.0 ? ((p.x() - a.x()) * abx + (p.y() - a.y()) * aby) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = p.x() - (a.x() + t * abx), dy = p.y() - (a.y() + t * aby);
  return std::sqrt(dx * dx + dy * dy);
}

}  // namespace

std::array<Eigen::Vector2d, 4> corners(const OrientedBox& box) {
  const double c = std::cos(box.heading), s = std::sin(box.heading);
  const double hl = box.half_length, hw = box.half_width;
  const std::array<std::array<double, 2>, 4> local{{{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}}};
  std::array<Eigen::Vector2d, 4> out;
  for (std::size_t i = 0; i < 4; ++i) {
    out[i] = {box.centre.x() + c * local[i][0] - s * local[i][1],
              box.centre.y() + s * local[i][0] + c * local[i][1]};
  }
  return out;
}

double box_gap_m(const OrientedBox& a, const OrientedBox& b) {
  if (boxes_overlap(a, b)) return 0.0;
  // Two disjoint convex polygons: the closest pair has a vertex of one on an edge of
  // the other.
  const auto ca = corners(a), cb = corners(b);
  double best = std::numeric_limits<double>::infinity();
  for (int pass = 0; pass < 2; ++pass) {
    const auto& p = pass == 0 ? ca : cb;
    const auto& q = pass == 0 ? cb : ca;
    for (const auto& v : p) {
      for (std::size_t i = 0; i < 4; ++i)
        best = std::min(best, point_segment_distance(v, q[i], q[(i + 1) % 4]));
    }
  }
  return best;
}

bool boxes_overlap(Eigen::Vector2d d, double ca, double sa, double hla, double hwa, double cb,
                   double sb, double hlb, double hwb) {
  // Bounding circles first: most pairs are far apart.
  const double ra = hla * hla + hwa * hwa;
  const double rb = hlb * hlb + hwb * hwb;
  const double d2 = d.squaredNorm();
  if (d2 >= ra + rb + 2.0 * std::sqrt(ra * rb)) return false;
  return boxes_overlap_on_axes(d, ca, sa, hla, hwa, cb, sb, hlb, hwb);
}

bool boxes_overlap(const OrientedBox& a, const OrientedBox& b) {
  return boxes_overlap(b.centre - a.centre, std::cos(a.heading), std::sin(a.heading), a.half_length,
                       a.half_width, std::cos(b.heading), std::sin(b.heading), b.half_length,
                       b.half_width);
}

}  // namespace dvp::record
