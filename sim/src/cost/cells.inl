#pragma once
#include <algorithm>
#include <bit>
#include <cmath>
#include <utility>

namespace dvp::sim::cost {

// Any rule that never decreases along x serves, if cells are filled and looked up by it.
inline std::size_t cell_of(const Cells& c, double x) {
  const double k = std::floor((x - c.x0) * c.per_cell);
  const double last = static_cast<double>(c.start.size() - 2);
  return static_cast<std::size_t>(std::clamp(k, 0.0, last));
}

template <typename F>
void for_each_near(const Cells& cells, double x_lo, double x_hi, double reach,
                   std::vector<std::uint64_t>& marks, F&& f) {
  marks.assign((cells.entries + 63) / 64, 0);
  auto mark = [&](int e) {
    marks[static_cast<std::size_t>(e) / 64] |= std::uint64_t{1} << (e % 64);
  };
  if (!cells.items.empty()) {
    for (std::size_t k = cell_of(cells, x_lo - reach), e = cell_of(cells, x_hi + reach); k <= e;
         ++k) {
      for (int j = cells.start[k]; j < cells.start[k + 1]; ++j)
        mark(cells.items[static_cast<std::size_t>(j)]);
    }
  }
  for (const int e : cells.everywhere) mark(e);
  for (std::size_t word = 0; word < marks.size(); ++word) {
    for (std::uint64_t bits = std::exchange(marks[word], 0); bits != 0; bits &= bits - 1) {
      f(word * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
    }
  }
}

}  // namespace dvp::sim::cost
