#pragma once
// Numbers and strings as scenario files write them, for the converters that write one
// (`dvp import csv`, `dvp import commonroad`, `dvp generate`).
#include <fmt/format.h>

#include <string>

#include "dvp/record/recorded_track.hpp"

namespace dvp::record::detail {

// A TOML float: shortest round-trip form, with ".0" when it would read as an integer.
inline std::string toml_float(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

// A TOML basic string.
inline std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// A vehicle's `[vehicles.track]` table, one array per column (docs/scenarios.md).
inline std::string track_toml(const RecordedTrack& track) {
  std::string t = "[vehicles.track]\n";
  const auto column = [&](const char* key, auto get) {
    t += fmt::format("{} = [", key);
    for (std::size_t i = 0; i < track.samples.size(); ++i)
      t += (i ? ", " : "") + toml_float(get(track.samples[i]));
    t += "]\n";
  };
  column("t_s", [](const TrackSample& p) { return p.t_s; });
  column("x", [](const TrackSample& p) { return p.x; });
  column("y", [](const TrackSample& p) { return p.y; });
  column("heading", [](const TrackSample& p) { return p.heading; });
  column("speed", [](const TrackSample& p) { return p.speed; });
  return t;
}

}  // namespace dvp::record::detail
