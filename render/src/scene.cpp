#include "dvp/render/scene.hpp"

#include <cmath>

namespace dvp::render {

std::vector<std::vector<Vec2>> dash_polyline(const std::vector<Vec2>& points, bool closed,
                                             const std::vector<double>& dash_px) {
  std::vector<Vec2> path = points;
  if (closed && path.size() > 1) path.push_back(path.front());
  double total = 0.0;
  for (const double d : dash_px) total += d;
  if (dash_px.empty() || !(total > 0.0) || path.size() < 2) return {path};

  std::vector<std::vector<Vec2>> dashes;
  std::size_t dash = 0;      // index into dash_px
  double left = dash_px[0];  // length left in the current dash entry
  bool on = true;
  std::vector<Vec2> current{path[0]};
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    Vec2 a = path[i];
    const Vec2 b = path[i + 1];
    double seg = std::hypot(b.x - a.x, b.y - a.y);
    while (seg > left) {
      const double t = left / seg;
      const Vec2 cut{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
      if (on) {
        current.push_back(cut);
        dashes.push_back(std::move(current));
      }
      current = {cut};
      seg -= left;
      a = cut;
      on = !on;
      dash = (dash + 1) % dash_px.size();
      left = dash_px[dash];
    }
    left -= seg;
    if (on) current.push_back(b);
  }
  if (on && current.size() > 1) dashes.push_back(std::move(current));
  return dashes;
}

}  // namespace dvp::render
