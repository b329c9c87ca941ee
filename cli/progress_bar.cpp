#include "progress_bar.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "dvp/base/printable.hpp"

namespace dvp::cli {

namespace {

bool stderr_is_terminal() {
  const char* term = std::getenv("TERM");
  return ::isatty(STDERR_FILENO) == 1 && !(term && std::strcmp(term, "dumb") == 0);
}

}  // namespace

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

std::string bar_cells(double fraction, int width) {
  const int filled = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * width);
  return fmt::format("[{}{}]", std::string(static_cast<std::size_t>(filled), '#'),
                     std::string(static_cast<std::size_t>(width - filled), '.'));
}

ProgressBar::ProgressBar(std::string command)
    : command_(std::move(command)), terminal_(stderr_is_terminal()) {}

ProgressBar::~ProgressBar() { finish_line(); }

void ProgressBar::finish_line() {
  if (open_) std::fputc('\n', stderr);
  open_ = false;
}

void ProgressBar::redraw(const std::string& line) {
  // \r back to the start, \033[K clears what a longer previous line left.
  fmt::print(stderr, "\r{}\033[K", line);
  std::fflush(stderr);
  open_ = true;
}

void ProgressBar::print_line(const std::string& line) {
  fmt::print(stderr, "{}: {}\n", command_, line);
  std::fflush(stderr);
}

void ProgressBar::update(const std::string& stage, std::size_t done, std::size_t total,
                         const std::string& item) {
  const auto now = std::chrono::steady_clock::now();
  if (stage != stage_) {
    finish_line();
    stage_ = stage;
    stage_start_ = now;
    stage_first_ = done > 0 ? done - 1 : 0;
    last_draw_ = {};
  }
  const std::string what = escape_control(item);
  if (!terminal_) {
    print_line(fmt::format("{} [{}/{}] {}", stage, done, total, what));
    return;
  }
  const bool last = done >= total;
  if (!last && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - stage_start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(done - stage_first_) / elapsed : 0.0;
  const double fraction = total ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
  std::string line = fmt::format("{:<8} {} {}/{}", stage, bar_cells(fraction, 30), done, total);
  if (rate > 0.0) {
    line += fmt::format("  {:.1f}/s", rate);
    if (!last) line += "  ETA " + format_duration(static_cast<double>(total - done) / rate);
  }
  line += "  " + what.substr(0, 40);
  redraw(line);
  if (last) finish_line();
}

}  // namespace dvp::cli
