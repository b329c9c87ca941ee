// draw_ahead: frames reach the consumer in order, at most `ahead` drawn in advance;
// an exception on either side reaches the caller as thrown, and neither side is left
// waiting (a hang fails the test after a timeout instead of stalling ctest).
#include "dvp/reports/draw_ahead.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <future>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "dvp/base/error.hpp"
#include "dvp/reports/video_writer.hpp"

using dvp::InputError;
using dvp::image::Image;
using dvp::reports::draw_ahead;

namespace {

// A 1x1 frame whose red channel is k: the consumer can tell which frame it got.
Image frame_number(int k) {
  Image image(1, 1);
  image.rgba[0] = static_cast<std::uint8_t>(k);
  return image;
}

// Runs `f` on a thread of its own and fails (leaving that thread behind) if it does not
// end within `limit`, so a deadlock is a failure, not a stalled test run.
template <class F>
void finishes_within(std::chrono::seconds limit, F f) {
  std::packaged_task<void()> task(std::move(f));
  std::future<void> done = task.get_future();
  std::thread thread(std::move(task));
  if (done.wait_for(limit) != std::future_status::ready) {
    thread.detach();
    FAIL() << "draw_ahead did not return within " << limit.count() << " s (deadlock?)";
  }
  thread.join();
  done.get();  // rethrows a failed expectation's exception, if any
}

}  // namespace

TEST(DrawAhead, FramesArriveInOrderAtEveryDepth) {
  for (const int ahead : {0, 1, 2, 5}) {
    std::vector<int> got;
    draw_ahead(
        40, frame_number,
        [&](int k, const Image& image) {
          EXPECT_EQ(image.rgba[0], k);
          got.push_back(k);
        },
        ahead);
    ASSERT_EQ(got.size(), 40u) << ahead;
    for (int k = 0; k < 40; ++k) EXPECT_EQ(got[static_cast<std::size_t>(k)], k) << ahead;
  }
}

// While frame k is consumed, at most `ahead` frames wait in the queue and one more is
// being drawn: draws started <= k + ahead + 2. Ahead 0 draws on the calling thread.
TEST(DrawAhead, DrawsAtMostAheadFramesInAdvance) {
  for (const int ahead : {0, 1, 3}) {
    std::atomic<int> started{0};
    const auto caller = std::this_thread::get_id();
    draw_ahead(
        20,
        [&](int k) {
          ++started;
          EXPECT_EQ(std::this_thread::get_id() == caller, ahead == 0);
          return frame_number(k);
        },
        [&](int k, const Image&) {
          std::this_thread::sleep_for(std::chrono::milliseconds(1));  // a slow encoder
          EXPECT_LE(started.load(), k + (ahead == 0 ? 1 : ahead + 2)) << "ahead " << ahead;
        },
        ahead);
    EXPECT_EQ(started.load(), 20);
  }
}

// A frame that fails to draw fails in turn: every earlier frame consumed, no later one,
// the caller gets the exception as thrown (an InputError stays one, with its text).
TEST(DrawAhead, DrawingErrorReachesTheCallerAfterEarlierFrames) {
  for (const int ahead : {0, 1, 3}) {
    std::vector<int> got;
    std::atomic<int> drawn_past{0};
    try {
      draw_ahead(
          30,
          [&](int k) {
            if (k > 7) ++drawn_past;
            if (k == 7) throw InputError("run.json", "step 7: a bad frame");
            return frame_number(k);
          },
          [&](int k, const Image&) {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));  // the drawing runs ahead
            got.push_back(k);
          },
          ahead);
      FAIL() << "no exception, ahead " << ahead;
    } catch (const InputError& e) {
      EXPECT_STREQ(e.what(), InputError("run.json", "step 7: a bad frame").what());
    }
    EXPECT_EQ(got, (std::vector<int>{0, 1, 2, 3, 4, 5, 6})) << "ahead " << ahead;
    EXPECT_EQ(drawn_past.load(), 0) << "ahead " << ahead;
  }
}

// The encoder throws while the drawing thread waits for room in a full queue: the call
// must return with the encoder's exception, not wait for a consumer that has gone.
TEST(DrawAhead, ConsumerErrorStopsTheDrawingWithoutHanging) {
  for (const int ahead : {1, 2}) {
    std::atomic<int> started{0};
    finishes_within(std::chrono::seconds(20), [&] {
      EXPECT_THROW(draw_ahead(
                       1000,
                       [&](int k) {
                         ++started;
                         return frame_number(k);
                       },
                       [&](int k, const Image&) {
                         // Let the drawing fill the queue and block on it first.
                         std::this_thread::sleep_for(std::chrono::milliseconds(20));
                         if (k == 2) throw std::runtime_error("encoder failed");
                       },
                       ahead),
                   std::runtime_error);
    });
    // The drawing stopped near the failure, not at the end of the run.
    EXPECT_LE(started.load(), 3 + ahead + 1) << "ahead " << ahead;
  }
}

// The same with a real encoder: a frame of the wrong size makes VideoWriter::push throw
// while frames keep coming; the call returns with that error and the video's temporary
// file is gone once the writer is.
TEST(DrawAhead, EncoderErrorReturnsAndLeavesNoFile) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("dvp-draw-ahead-test-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  finishes_within(std::chrono::seconds(60), [&] {
    dvp::reports::VideoOptions options;
    options.preset = "ultrafast";
    std::optional<dvp::reports::VideoWriter> writer(std::in_place, dir / "run.mp4", 64, 48,
                                                    options);
    EXPECT_THROW(draw_ahead(
                     500, [](int k) { return k == 3 ? Image(32, 48) : Image(64, 48); },
                     [&](int, const Image& frame) { writer->push(frame); }),
                 std::invalid_argument);
    writer.reset();
  });
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(DrawAhead, NoFramesCallsNeither) {
  int calls = 0;
  const auto times = draw_ahead(
      0,
      [&](int k) {
        ++calls;
        return frame_number(k);
      },
      [&](int, const Image&) { ++calls; });
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(times.draw_s, 0.0);
}
