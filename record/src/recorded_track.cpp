#include "dvp/record/recorded_track.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <numbers>
#include <system_error>

#include "dvp/base/csv.hpp"
#include "dvp/base/error.hpp"
#include "dvp/record/limits.hpp"

namespace dvp::record {
namespace {

namespace lim = limits;

// b - a turned the short way round, in (-pi, pi].
double angle_between(double a, double b) {
  double d = std::remainder(b - a, 2 * std::numbers::pi);
  if (d <= -std::numbers::pi) d += 2 * std::numbers::pi;
  return d;
}

// Sample times closer than this count as the same time, so a run's clock (steps of
// dt_s, summed in floating point) lands on a sample exactly.
constexpr double kSameTimeS = 1e-9;

// What is wrong with sample i, given the samples before it.
std::string sample_problem(const std::vector<TrackSample>& s, std::size_t i) {
  const TrackSample& p = s[i];
  const std::array<std::pair<const char*, double>, 5> values{
      {{"t_s", p.t_s}, {"x", p.x}, {"y", p.y}, {"heading", p.heading}, {"speed", p.speed}}};
  for (const auto& [key, v] : values) {
    if (!std::isfinite(v)) return fmt::format("sample {}: '{}' must be finite, got {}", i, key, v);
  }
  const auto out_of = [&](const char* key, double v, lim::Range r, const char* unit) {
    return fmt::format("sample {}: '{}' must be in {}..{}{}, got {}", i, key, r.min, r.max, unit,
                       v);
  };
  if (!lim::kTrackTimeS.contains(p.t_s)) return out_of("t_s", p.t_s, lim::kTrackTimeS, " s");
  if (!lim::kPositionXM.contains(p.x)) return out_of("x", p.x, lim::kPositionXM, " m");
  if (!lim::kPositionXM.contains(p.y)) return out_of("y", p.y, lim::kPositionXM, " m");
  if (!lim::kHeadingRad.contains(p.heading))
    return out_of("heading", p.heading, lim::kHeadingRad, " rad");
  if (!lim::kSpeedMps.contains(p.speed)) return out_of("speed", p.speed, lim::kSpeedMps, " m/s");
  if (i == 0 && p.t_s != 0.0)
    return fmt::format("the first sample must be at t_s = 0, got {}", p.t_s);
  if (i > 0 && !(p.t_s > s[i - 1].t_s + kSameTimeS))
    return fmt::format("sample {}: times must increase, got t_s = {} after {}", i, p.t_s,
                       s[i - 1].t_s);
  return {};
}

[[noreturn]] void fail_line(const std::string& where, std::size_t line, const std::string& what) {
  throw InputError(fmt::format("{}:{}", where, line), what);
}

}  // namespace

VehicleState state_on_track(const RecordedTrack& track, double t_s) {
  const auto& s = track.samples;
  VehicleState out;
  if (s.empty()) return out;
  // The first sample after t (less the tolerance): the vehicle is on the segment before it.
  const auto after = std::upper_bound(s.begin(), s.end(), t_s + kSameTimeS,
                                      [](double t, const TrackSample& p) { return t < p.t_s; });
  if (after == s.begin()) {  // before the track: at its start
    out = {s.front().x, s.front().y, s.front().heading, s.front().speed, 0.0, 0.0};
    return out;
  }
  const TrackSample& a = *(after - 1);
  if (after == s.end()) {  // at or after the last sample: its speed and heading held
    const double dt = std::max(t_s - a.t_s, 0.0);
    out = {a.x + a.speed * std::cos(a.heading) * dt,
           a.y + a.speed * std::sin(a.heading) * dt,
           a.heading,
           a.speed,
           0.0,
           0.0};
    if (dt <= kSameTimeS) out.x = a.x, out.y = a.y;
    return out;
  }
  const TrackSample& b = *after;
  const double span = b.t_s - a.t_s;
  const double dh = angle_between(a.heading, b.heading);
  out.accel = (b.speed - a.speed) / span;
  out.yaw_rate = dh / span;
  if (t_s - a.t_s <= kSameTimeS) {
    out.x = a.x, out.y = a.y, out.heading = a.heading, out.speed = a.speed;
    return out;
  }
  const double f = (t_s - a.t_s) / span;
  out.x = a.x + f * (b.x - a.x);
  out.y = a.y + f * (b.y - a.y);
  out.heading = a.heading + f * dh;
  out.speed = a.speed + f * (b.speed - a.speed);
  return out;
}

std::string track_problem(const RecordedTrack& track, std::size_t& sample) {
  const auto& s = track.samples;
  sample = 0;
  if (s.empty()) return "a track needs at least one sample";
  if (static_cast<double>(s.size()) > lim::kTrackSamples.max)
    return fmt::format("{} samples, more than the limit of {}", s.size(), lim::kTrackSamples.max);
  for (std::size_t i = 0; i < s.size(); ++i) {
    sample = i;
    if (auto problem = sample_problem(s, i); !problem.empty()) return problem;
  }
  return {};
}

RecordedTrack parse_track_csv(const std::string& text, const std::string& where) {
  constexpr std::array<const char*, 5> kColumns{"t_s", "x", "y", "heading", "speed"};
  RecordedTrack track;
  std::map<std::string, std::size_t> index;
  std::size_t columns = 0, line_no = 0;
  const auto fail = [&](const std::string& what) { fail_line(where, line_no, what); };
  for_each_csv_row(
      text, line_no,
      [&](std::vector<std::string>& row) {
        const auto* fields = &row;
        if (columns == 0) {
          for (std::size_t i = 0; i < fields->size(); ++i) {
            const auto& name = (*fields)[i];
            if (std::find(kColumns.begin(), kColumns.end(), name) == kColumns.end())
              fail(fmt::format("unknown column '{}' (expected t_s, x, y, heading, speed)", name));
            if (!index.emplace(name, i).second)
              fail(fmt::format("column '{}' appears twice", name));
          }
          for (const char* c : kColumns)
            if (!index.count(c)) fail(fmt::format("missing column '{}'", c));
          columns = fields->size();
          return;
        }
        if (fields->size() != columns)
          fail(fmt::format("expected {} fields (as the header), got {}", columns, fields->size()));
        if (static_cast<double>(track.samples.size()) >= lim::kTrackSamples.max)
          fail(fmt::format("more than the limit of {} samples", lim::kTrackSamples.max));
        const auto number = [&](const char* name) {
          const std::string& t = (*fields)[index.at(name)];
          double v = 0.0;
          const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
          if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v))
            fail(fmt::format("{}: '{}' is not a finite number", name, t));
          return v;
        };
        track.samples.push_back(
            {number("t_s"), number("x"), number("y"), number("heading"), number("speed")});
        if (auto problem = sample_problem(track.samples, track.samples.size() - 1);
            !problem.empty())
          fail(problem);
      },
      fail);
  if (columns == 0)
    throw InputError(where, "no header line (expected columns t_s, x, y, heading, speed)");
  if (track.samples.empty()) throw InputError(where, "no samples after the header");
  return track;
}

}  // namespace dvp::record
