#include "dvp/base/worker_pool.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <vector>

namespace dvp {
namespace {

// Every item exactly once per run, by a worker in range, run after run (the pool is
// kept for a whole simulation).
TEST(WorkerPool, RunsEveryItemOnceByAWorkerInRange) {
  for (const int workers : {1, 2, 3, 5}) {
    WorkerPool pool(workers);
    for (std::size_t n : {0u, 1u, 2u, 3u, 7u, 64u, 1000u}) {
      for (int again = 0; again < 3; ++again) {
        std::vector<std::atomic<int>> runs(n);
        std::atomic<bool> in_range{true};
        pool.run(n, [&](int w, std::size_t i) {
          if (w < 0 || w >= workers) in_range = false;
          ++runs[i];
        });
        EXPECT_TRUE(in_range);
        for (std::size_t i = 0; i < n; ++i)
          ASSERT_EQ(runs[i].load(), 1) << workers << " workers, item " << i;
      }
    }
  }
}

// parallel_for: every item once, on no more workers than asked for or than items, and
// the same results in the items' slots for any worker count.
TEST(ParallelFor, EveryItemOnceAndTheSameResultsForAnyWorkerCount) {
  std::vector<std::uint64_t> first;
  for (const int workers : {0, 1, 2, 3, 8}) {
    for (std::size_t n : {0u, 1u, 2u, 5u, 100u}) {
      std::vector<std::uint64_t> out(n, 0);
      std::atomic<bool> in_range{true};
      parallel_for(n, workers, [&](int w, std::size_t i) {
        if (w < 0 || w >= std::max(workers, 1) || static_cast<std::size_t>(w) >= n)
          in_range = false;
        out[i] += i * i + 1;
      });
      EXPECT_TRUE(in_range);
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(out[i], i * i + 1) << workers << " workers";
    }
  }
}

}  // namespace
}  // namespace dvp
