#include "worker_pool.hpp"

#include <algorithm>
#include <exception>

namespace dvp::sim {

WorkerPool::WorkerPool(int workers) : workers_(std::max(workers, 1)) {
  for (int w = 1; w < workers_; ++w) threads_.emplace_back([this, w] { serve(w); });
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : threads_) t.join();
}

void WorkerPool::take_items(int worker) {
  for (std::size_t i = next_.fetch_add(1); i < n_; i = next_.fetch_add(1)) (*job_)(worker, i);
}

void WorkerPool::run(std::size_t n, const std::function<void(int, std::size_t)>& job) {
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

void WorkerPool::serve(int worker) {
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

}  // namespace dvp::sim
