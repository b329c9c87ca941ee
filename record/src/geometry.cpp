#include "dvp/record/geometry.hpp"

#include <cmath>

namespace dvp::record {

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
