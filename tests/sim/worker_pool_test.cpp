#include "worker_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

namespace dvp::sim {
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

}  // namespace
}  // namespace dvp::sim
