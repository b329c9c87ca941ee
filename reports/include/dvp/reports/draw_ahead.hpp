#pragma once
// Frames drawn ahead of the encoder. x264's frame threads make the thread that pushes a
// frame wait while they are all busy; a frame drawn on that thread (a few milliseconds
// with Cairo, docs/benchmarks.md#figures-the-code-relies-on) is time the encoder waits
// for while the cores idle.
// Here one thread of its own draws frames in order, at most `ahead` frames ahead, while
// the calling thread hands them, still in order, to the encoder: the same frames in the
// same order, so the same bytes as drawing and encoding in turn.
//
// Errors: an exception of either side is rethrown by draw_ahead() on the calling thread,
// as it was thrown, once both sides stopped. A frame that fails to draw fails where it
// would have in turn: after every earlier frame was consumed, before any later one. A
// consumer that throws stops the drawing, even while it waits for room in the queue,
// and its exception is the one rethrown (the drawing thread's, if any, is dropped).
#include <functional>

#include "dvp/image/image.hpp"

namespace dvp::reports {

// Frames drawn and not yet consumed, at most. One frame ahead lets drawing overlap the
// encoder's wait; more covers the jitter of both (Fig. 4, 1280x480, 2 cores, preset
// medium: docs/benchmarks.md#results, bench/report_video.cpp --ahead N).
inline constexpr int kFramesAhead = 2;

struct DrawAheadTimes {
  double draw_s = 0.0;     // the drawing thread's time in `draw`
  double consume_s = 0.0;  // the calling thread's time in `consume` (not waiting for frames)
  double wait_s = 0.0;     // the calling thread's time waiting for a frame to be drawn
};

// Calls draw(0) .. draw(count - 1) on a thread of its own and consume(k, frame) for each,
// in order, on the calling thread. `ahead` < 1 draws on the calling thread, in turn (the
// serial order the drawing-ahead path must match).
DrawAheadTimes draw_ahead(int count, const std::function<image::Image(int)>& draw,
                          const std::function<void(int, const image::Image&)>& consume,
                          int ahead = kFramesAhead);

}  // namespace dvp::reports
