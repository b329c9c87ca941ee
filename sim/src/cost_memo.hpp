#pragma once
// The costs one optimisation has already summed, by its candidates' bits.
// Twiddle comes back to candidates it has tried (II.B): its second run, steering the
// other way, starts where the first did and tries the same first step; a step undone
// and tried again from the same place is the same candidate. 8-25 % of the candidates
// of the shipped use-cases, of random scenarios and of a dense road are such repeats.
// A sum is a function of the candidate's control blocks and the bound it was summed
// under, so one kept is given again wherever it decides as a new sum would.
#include <cstdint>
#include <span>
#include <vector>

#include "dvp/record/vehicle.hpp"
#include "record_names.hpp"

namespace dvp::sim {

class CostMemo {
 public:
  // Candidates past this many in one optimisation, or past this many blocks in all, are
  // summed and not kept: a Twiddle budget far above the default (4000 evaluations per
  // run) or a horizon of many blocks keeps the memo within about 3 MB (2 MB of blocks).
  static constexpr std::size_t kMostKept = std::size_t{1} << 15;
  static constexpr std::size_t kMostKeptBlocks = std::size_t{1} << 17;
  // Forgets every cost: the next optimisation's context is another.
  void clear();
  // Where `blocks` are kept or would be, and their kept cost if a sum under `bound` may
  // be replaced by it (else nullptr). A sum below its bound is the full cost
  // (cost::total), given whatever the new bound; a sum stopped at its bound only tells
  // that the cost is at least that, which still decides a bound it reaches. Twiddle
  // keeps a candidate only below the bound, so either way it keeps the same ones.
  struct Found {
    std::size_t slot;
    const double* cost;
  };
  Found find(std::span<const Controls> blocks, double bound);
  // Keeps `cost`, summed for `blocks` under `bound`, where find() found them.
  void keep(const Found& found, std::span<const Controls> blocks, double cost, double bound);

 private:
  std::size_t slot_of(
      std::span<const Controls> blocks) const;  // its slot or the empty one it would take
  std::size_t width_ = 0;               // blocks per candidate (the same in one optimisation)
  std::vector<Controls> keys_;          // candidate k's blocks at k * width_
  std::vector<double> costs_, bounds_;  // per candidate
  // Open addressing: candidate + 1 per slot, 0 empty; a power of two, at most half full.
  std::vector<std::uint32_t> slots_;
};

}  // namespace dvp::sim
