#include "cells.hpp"

namespace dvp::sim::cost {

void sort_into_cells(std::span<const Bounds> boxes, Cells& out) {
  const std::size_t m = boxes.size();
  auto finite = [](const Bounds& b) { return std::isfinite(b.x_min) && std::isfinite(b.x_max); };
  double x_lo = Bounds::kInf, x_hi = -Bounds::kInf, extent = 0.0;
  out.entries = m;
  out.everywhere.clear();
  for (std::size_t e = 0; e < m; ++e) {
    const Bounds& b = boxes[e];
    if (!finite(b)) {
      out.everywhere.push_back(static_cast<int>(e));
      continue;
    }
    x_lo = std::min(x_lo, b.x_min);
    x_hi = std::max(x_hi, b.x_max);
    extent += b.x_max - b.x_min;
  }
  // About one track per cell, each track in a few cells.
  const std::size_t bounded = m - out.everywhere.size();
  std::size_t cells = 1;
  out.x0 = bounded > 0 ? x_lo : 0.0;
  double cell_m = 1.0;
  if (bounded > 0 && x_hi > x_lo) {
    cell_m = std::max({(x_hi - x_lo) / static_cast<double>(std::min<std::size_t>(bounded, 4096)),
                       extent / static_cast<double>(bounded), 1e-3});
    cells = static_cast<std::size_t>((x_hi - x_lo) / cell_m) + 1;
  }
  out.per_cell = 1.0 / cell_m;
  out.start.assign(cells + 1, 0);
  auto span_of = [&](std::size_t e, auto&& f) {
    if (!finite(boxes[e])) return;
    for (std::size_t k = cell_of(out, boxes[e].x_min), last = cell_of(out, boxes[e].x_max);
         k <= last; ++k)
      f(k);
  };
  for (std::size_t e = 0; e < m; ++e) span_of(e, [&](std::size_t k) { ++out.start[k + 1]; });
  for (std::size_t k = 0; k < cells; ++k) out.start[k + 1] += out.start[k];
  out.items.resize(static_cast<std::size_t>(out.start[cells]));
  out.cursor.assign(out.start.begin(), out.start.end() - 1);
  for (std::size_t e = 0; e < m; ++e) {
    span_of(e, [&](std::size_t k) {
      out.items[static_cast<std::size_t>(out.cursor[k]++)] = static_cast<int>(e);
    });
  }
}

}  // namespace dvp::sim::cost
