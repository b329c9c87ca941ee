#pragma once
// Work on many threads: a WorkerPool keeps its threads for as long as it lives (the
// simulator plans every step on one: starting threads at every step would cost a dense
// road more than it gains), and parallel_for runs one loop on a pool of its own (the
// batches of sweeps and tuners, the use-cases of a report). Items are handed out by an
// atomic index, so the workers share the load however unevenly it falls (an MEV near an
// obstacle takes longer to plan, II.B; a long use-case takes longer than a short one).
// Which worker runs which item varies from run to run; callers make results independent
// of it (each item writes only its own slots, a worker's scratch holds nothing a result
// depends on), so they are the same for any thread count.
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace dvp {

class WorkerPool {
 public:
  // The calling thread is worker 0; `workers` - 1 threads are started.
  explicit WorkerPool(int workers) : workers_(std::max(workers, 1)) {
    for (int w = 1; w < workers_; ++w) threads_.emplace_back([this, w] { serve(w); });
  }
  ~WorkerPool() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : threads_) t.join();
  }
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int workers() const { return workers_; }

  // Runs job(worker, item) for every item in [0, n) and returns once all are done. An
  // exception from the calling thread's items is rethrown after the others finish; one
  // from a started thread ends the program, as from any std::thread.
  void run(std::size_t n, const std::function<void(int, std::size_t)>& job) {
    if (threads_.empty() || n <= 1) {
      for (std::size_t i = 0; i < n; ++i) job(0, i);
      return;
    }
    {
      const std::lock_guard lock(mutex_);
      job_ = &job;
      n_ = n;
      next_.store(0);
      busy_ = static_cast<int>(threads_.size());
      ++generation_;
    }
    wake_.notify_all();
    // A job that throws here stops the handing out, and the threads are waited for
    // before the exception leaves: they must not run `job` once it is gone.
    std::exception_ptr failed;
    try {
      take_items(0);
    } catch (...) {
      failed = std::current_exception();
      next_.store(n);
    }
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return busy_ == 0; });
    job_ = nullptr;
    if (failed) std::rethrow_exception(failed);
  }

 private:
  void serve(int worker) {
    std::uint64_t seen = 0;
    for (;;) {
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
        if (stop_) return;
        seen = generation_;
      }
      take_items(worker);
      const std::lock_guard lock(mutex_);
      if (--busy_ == 0) done_.notify_one();
    }
  }
  void take_items(int worker) {
    for (std::size_t i = next_.fetch_add(1); i < n_; i = next_.fetch_add(1)) (*job_)(worker, i);
  }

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

// job(worker, item) for every item in [0, n) on at most `workers` threads, the calling
// thread among them, as WorkerPool::run; a job that must not end the program catches
// what it throws (and may then skip the items left, see a flag of its own).
inline void parallel_for(std::size_t n, int workers,
                         const std::function<void(int, std::size_t)>& job) {
  WorkerPool pool(
      static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(workers, 1)), n)));
  pool.run(n, job);
}

}  // namespace dvp
