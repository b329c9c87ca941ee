#pragma once
// Progress of a long command on stderr, the one printer every command uses: on a
// terminal one line redrawn in place ("run [#######.....] 120/2012  14.2/s  ETA 2m13s
// gen_7_00012 dvp"), at most ten times a second; otherwise (a pipe, a CI log, TERM=dumb)
// one plain line per step. A command that counts its progress otherwise (dvp report's
// fractions of use-cases) draws its own lines through redraw() and print_line().
#include <chrono>
#include <cstddef>
#include <string>

namespace dvp::cli {

class ProgressBar {
 public:
  // `command` starts each plain line ("sweep: run [3/20] ...").
  explicit ProgressBar(std::string command = "sweep");
  ~ProgressBar();  // ends a bar left on the line
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // `done` of `total` in `stage`; a new stage starts a new bar (and its own rate).
  void update(const std::string& stage, std::size_t done, std::size_t total,
              const std::string& item);

  // Whether stderr is a terminal that redraws.
  bool terminal() const { return terminal_; }
  // On a terminal: `line` in place of the one drawn last.
  void redraw(const std::string& line);
  // `line` on a line of its own, after "<command>: ".
  void print_line(const std::string& line);
  // Ends a line left open by redraw().
  void finish_line();

 private:
  std::string command_;
  bool terminal_ = false;
  bool open_ = false;  // a bar is drawn without its newline
  std::string stage_;
  std::chrono::steady_clock::time_point stage_start_;
  std::chrono::steady_clock::time_point last_draw_;
  std::size_t stage_first_ = 0;  // `done` when the stage was first seen (resumed work)
};

// "1h02m", "2m13s", "9s".
std::string format_duration(double seconds);

// "[#######.......]": `fraction` (clamped to 0..1) of `width` cells filled.
std::string bar_cells(double fraction, int width);

}  // namespace dvp::cli
