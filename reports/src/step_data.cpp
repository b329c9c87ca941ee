// step_data_json: written by hand (not through a JSON library) to keep the numbers
// short and the bytes fixed: the page is the same for the same run.
#include "dvp/reports/step_data.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>

#include "dvp/render/hud.hpp"

namespace dvp::reports {
namespace {

std::string json_string(const std::string& s) {
  std::string out(1, '"');
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || c == '<' || c == '>' || c == '&') {
      out += fmt::format("\\u{:04x}", u);  // also keeps "</script>" out of the element
    } else {
      out += c;
    }
  }
  out += '"';
  return out;
}

// Fixed decimals, trailing zeros dropped ("8", "8.5", "-0.125"); non-finite as null.
std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "null";
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

std::string cost(const std::optional<record::TrajectoryRecord>& t) {
  if (!t || !std::isfinite(t->cost)) return "null";
  return fmt::format("{:.4g}", t->cost);
}

}  // namespace

std::string step_data_json(const record::RunRecord& run) {
  std::string out = fmt::format("{{\"dt\":{},\"ids\":[", fixed(run.scenario.dt_s, 6));
  const auto* first = run.steps.empty() ? nullptr : &run.steps.front();
  if (first) {
    for (std::size_t i = 0; i < first->vehicles.size(); ++i) {
      const auto& spec = first->vehicles[i].spec;
      if (i > 0) out += ',';
      std::string id = spec.id;
      if (spec.kind == record::VehicleKind::kMev && !spec.cooperating()) id += " nc";
      out += json_string(id);
    }
  }
  out += "],\"mev\":[";
  if (first) {
    for (std::size_t i = 0; i < first->vehicles.size(); ++i) {
      if (i > 0) out += ',';
      out += first->vehicles[i].spec.kind == record::VehicleKind::kMev ? '1' : '0';
    }
  }
  out += "],\"steps\":[";
  for (std::size_t k = 0; k < run.steps.size(); ++k) {
    const auto& s = run.steps[k];
    out += fmt::format("{}[{},[", k ? "," : "", fixed(s.t_s, 3));
    for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
      const auto& v = s.vehicles[i];
      const bool mev = v.spec.kind == record::VehicleKind::kMev;
      out += fmt::format("{}[{},{},{},{},{},{},{},{},{}]", i ? "," : "", fixed(v.state.x, 3),
                         fixed(v.state.y, 3), fixed(v.state.speed, 3), fixed(v.state.accel, 3),
                         cost(v.planned), cost(v.desired), mev ? fixed(v.importance, 3) : "null",
                         mev && render::plan_equals_desire(v) ? 1 : 0, v.collided ? 1 : 0);
    }
    out += "]]";
  }
  return out + "]}";
}

}  // namespace dvp::reports
