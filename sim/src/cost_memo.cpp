#include "cost_memo.hpp"

#include <algorithm>
#include <bit>

#include "dvp/base/splitmix.hpp"

namespace dvp::sim {
namespace {

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// Bits, not values: a candidate is the same only if every block is (-0.0 is not 0.0).
bool same(const Controls* a, std::span<const Controls> b) {
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (bits(a[i].jerk) != bits(b[i].jerk) || bits(a[i].yaw_accel) != bits(b[i].yaw_accel))
      return false;
  }
  return true;
}

// Twiddle's steps are halved and grown by 1.5 from 1.0, so the controls' low mantissa
// bits are mostly zero: the bits are folded in by rotations and one multiply each, and
// splitmix64's finaliser spreads them over the low bits the mask keeps.
std::uint64_t hash_of(std::span<const Controls> blocks) {
  std::uint64_t h = 0;
  for (const Controls& c : blocks)
    h = (std::rotl(h, 23) ^ bits(c.jerk) ^ std::rotl(bits(c.yaw_accel), 32)) * kGolden;
  return mix64(h);
}

}  // namespace

void CostMemo::clear() {
  keys_.clear();
  costs_.clear();
  bounds_.clear();
  std::fill(slots_.begin(), slots_.end(), 0u);
}

std::size_t CostMemo::slot_of(std::span<const Controls> blocks) const {
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t i = hash_of(blocks) & mask;; i = (i + 1) & mask) {
    const std::uint32_t k = slots_[i];
    if (k == 0 || same(&keys_[(k - 1) * width_], blocks)) return i;
  }
}

CostMemo::Found CostMemo::find(std::span<const Controls> blocks, double bound) {
  if (costs_.empty()) width_ = blocks.size();
  if (2 * (costs_.size() + 1) > slots_.size() &&
      costs_.size() < kMostKept) {  // room for one more first
    slots_.assign(std::max<std::size_t>(1024, 2 * slots_.size()), 0u);
    for (std::size_t k = 0; k < costs_.size(); ++k) {
      slots_[slot_of(std::span(keys_).subspan(k * width_, width_))] =
          static_cast<std::uint32_t>(k + 1);
    }
  }
  if (blocks.size() != width_) return {slots_.size(), nullptr};
  const std::size_t i = slot_of(blocks);
  const std::uint32_t k = slots_[i];
  if (k == 0) return {i, nullptr};
  const double& cost = costs_[k - 1];
  return {i, cost < bounds_[k - 1] || cost >= bound ? &cost : nullptr};
}

void CostMemo::keep(const Found& found, std::span<const Controls> blocks, double cost,
                    double bound) {
  if (found.slot >= slots_.size()) return;  // another width: not kept
  std::uint32_t& k = slots_[found.slot];
  if (k == 0) {
    if (costs_.size() == kMostKept || keys_.size() + width_ > kMostKeptBlocks) return;
    keys_.insert(keys_.end(), blocks.begin(), blocks.end());
    costs_.push_back(cost);
    bounds_.push_back(bound);
    k = static_cast<std::uint32_t>(costs_.size());
    return;
  }
  // Summed again under a bound the kept sum could not decide: the new one tells more.
  costs_[k - 1] = cost;
  bounds_[k - 1] = bound;
}

}  // namespace dvp::sim
