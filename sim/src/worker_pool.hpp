#pragma once
// Threads kept for the whole run: starting them at every step would cost a dense road
// more than it gains. run() hands out the items by an atomic index, so the workers
// share the load however unevenly it falls (an MEV near an obstacle takes longer to plan,
// II.B). Which worker runs which item varies from run to run; callers make results
// independent of it (each item writes only its own slots, a worker's scratch holds
// nothing a result depends on).
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace dvp::sim {

class WorkerPool {
 public:
  // The calling thread is worker 0; `workers` - 1 threads are started.
  explicit WorkerPool(int workers);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int workers() const { return workers_; }
  // Runs job(worker, item) for every item in [0, n) and returns once all are done. An
  // exception from the calling thread's items is rethrown after the others finish; one
  // from a started thread ends the program, as from any std::thread.
  void run(std::size_t n, const std::function<void(int, std::size_t)>& job);

 private:
  void serve(int worker);
  void take_items(int worker);

  int workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::uint64_t generation_ = 0;  // one per run(), so a worker takes part once
  bool stop_ = false;
  int busy_ = 0;  // started threads still in this run()
  std::size_t n_ = 0;
  const std::function<void(int, std::size_t)>* job_ = nullptr;
  std::atomic<std::size_t> next_{0};
  std::vector<std::thread> threads_;
};

}  // namespace dvp::sim
