#pragma once
// Picking items out of a composed scene, for the tests of the drawing layer.
#include <variant>
#include <vector>

#include "dvp/render/scene.hpp"

namespace dvp::render::testing {

// The items of type T (Box, Circle, Polyline, ...) drawn in `role`, in drawing order.
template <class T>
std::vector<T> of(const Scene& s, Role role) {
  std::vector<T> out;
  for (const auto& item : s.items) {
    if (const auto* p = std::get_if<T>(&item); p != nullptr && p->role == role) out.push_back(*p);
  }
  return out;
}

}  // namespace dvp::render::testing
