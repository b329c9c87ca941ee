// draw_ahead (draw_ahead.hpp): one drawing thread and a bounded queue of frames, handed
// to the caller in order.
#include "dvp/reports/draw_ahead.hpp"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>

namespace dvp::reports {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// What the two threads share, under `mutex`.
struct Queue {
  std::mutex mutex;
  std::condition_variable changed;  // a frame queued or taken, the drawing ended, or stop
  std::deque<image::Image> frames;
  bool drawn_all = false;    // the drawing thread has ended (error or not)
  bool stop = false;         // the consumer gave up: draw nothing more
  std::exception_ptr error;  // what the drawing threw, for the consumer
};

void draw_frames(Queue& q, int count, int ahead, const std::function<image::Image(int)>& draw,
                 double& draw_s) {
  for (int k = 0; k < count; ++k) {
    {
      std::unique_lock lock(q.mutex);
      q.changed.wait(lock, [&] { return q.stop || static_cast<int>(q.frames.size()) < ahead; });
      if (q.stop) break;
    }
    try {
      const auto t0 = Clock::now();
      image::Image frame = draw(k);
      draw_s += seconds_since(t0);
      std::lock_guard lock(q.mutex);
      q.frames.push_back(std::move(frame));
    } catch (...) {
      std::lock_guard lock(q.mutex);
      q.error = std::current_exception();
      break;
    }
    q.changed.notify_all();
  }
  {
    std::lock_guard lock(q.mutex);
    q.drawn_all = true;
  }
  q.changed.notify_all();
}

// Joins the drawing thread on every way out of draw_ahead, a throwing consumer among
// them: stop first, so a drawing thread that waits for room wakes and ends.
struct DrawingThread {
  Queue& queue;
  std::thread thread;
  ~DrawingThread() {
    {
      std::lock_guard lock(queue.mutex);
      queue.stop = true;
    }
    queue.changed.notify_all();
    thread.join();
  }
};

}  // namespace

DrawAheadTimes draw_ahead(int count, const std::function<image::Image(int)>& draw,
                          const std::function<void(int, const image::Image&)>& consume, int ahead) {
  DrawAheadTimes times;
  if (ahead < 1) {
    for (int k = 0; k < count; ++k) {
      auto t0 = Clock::now();
      const image::Image frame = draw(k);
      times.draw_s += seconds_since(t0);
      t0 = Clock::now();
      consume(k, frame);
      times.consume_s += seconds_since(t0);
    }
    return times;
  }
  Queue q;
  double draw_s = 0.0;  // the drawing thread's; read after the join
  {
    DrawingThread drawing{q, std::thread([&] { draw_frames(q, count, ahead, draw, draw_s); })};
    for (int k = 0; k < count; ++k) {
      image::Image frame;
      {
        const auto t0 = Clock::now();
        std::unique_lock lock(q.mutex);
        q.changed.wait(lock, [&] { return !q.frames.empty() || q.drawn_all; });
        times.wait_s += seconds_since(t0);
        // Every frame drawn before a failure is consumed first, as in turn.
        if (q.frames.empty()) {
          if (!q.error)
            throw std::logic_error("draw_ahead: the drawing ended early without an error");
          std::rethrow_exception(q.error);
        }
        frame = std::move(q.frames.front());
        q.frames.pop_front();
      }
      q.changed.notify_all();
      const auto t0 = Clock::now();
      consume(k, frame);
      times.consume_s += seconds_since(t0);
    }
  }
  times.draw_s = draw_s;
  return times;
}

}  // namespace dvp::reports
