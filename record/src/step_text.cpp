#include "step_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <thread>

#include "dvp/base/worker_pool.hpp"

namespace dvp::record::detail {
namespace {

void newline(std::string& out, int depth) {
  out += '\n';
  out.append(static_cast<std::size_t>(depth), ' ');
}

void append_integer(std::string& out, long long v) {
  char buffer[24];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, static_cast<std::size_t>(r.ptr - buffer));
}

// Strings through nlohmann itself: its escaping, and its refusal of invalid UTF-8.
void append_string(std::string& out, const std::string& s) { out += nlohmann::json(s).dump(); }

// `"key": ` on a new line at `depth`, after a comma unless it is the object's first.
void key(std::string& out, const char* name, int depth, bool first = false) {
  if (!first) out += ',';
  newline(out, depth);
  out += '"';
  out += name;
  out += "\": ";
}

// [[x, y], ...] with the brackets of the list at `depth`.
void append_points(std::string& out, const std::vector<Point>& points, int depth) {
  if (points.empty()) {
    out += "[]";
    return;
  }
  out += '[';
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) out += ',';
    newline(out, depth + 1);
    out += '[';
    newline(out, depth + 2);
    append_number(out, points[i].x);
    out += ',';
    newline(out, depth + 2);
    append_number(out, points[i].y);
    newline(out, depth + 1);
    out += ']';
  }
  newline(out, depth);
  out += ']';
}

void append_trajectory(std::string& out, const TrajectoryRecord& t, int depth) {
  out += '{';
  key(out, "points", depth + 1, true);
  append_points(out, t.points, depth + 1);
  key(out, "cost", depth + 1);
  append_number(out, t.cost);
  newline(out, depth);
  out += '}';
}

// The spec's members (record_json.cpp's spec_fields) at `depth`, the first without a comma.
std::string spec_text(const VehicleSpec& v, int depth) {
  std::string t;
  key(t, "id", depth, true);
  append_string(t, v.id);
  key(t, "kind", depth);
  append_string(t, std::string(to_string(v.kind)));
  key(t, "length_m", depth);
  append_number(t, v.length_m);
  key(t, "width_m", depth);
  append_number(t, v.width_m);
  if (v.kind == VehicleKind::kMev) {
    key(t, "mode", depth);
    append_string(t, std::string(to_string(v.mode)));
  }
  return t;
}

// One vehicle of a step, its members in record_json.cpp's order.
void append_vehicle(std::string& out, const VehicleRecord& v, const std::string& spec, int depth) {
  const int in = depth + 1;
  out += '{';
  out += spec;
  const VehicleState& s = v.state;
  const std::pair<const char*, double> state[] = {
      {"x", s.x},         {"y", s.y},         {"heading", s.heading},
      {"speed", s.speed}, {"accel", s.accel}, {"yaw_rate", s.yaw_rate}};
  for (const auto& [name, value] : state) {
    key(out, name, in);
    append_number(out, value);
  }
  key(out, "collided", in);
  out += v.collided ? "true" : "false";
  if (v.planned) {
    key(out, "planned", in);
    append_trajectory(out, *v.planned, in);
  }
  if (v.desired) {
    key(out, "desired", in);
    append_trajectory(out, *v.desired, in);
  }
  if (v.spec.kind == VehicleKind::kMev) {
    key(out, "importance", in);
    append_number(out, v.importance);
  }
  if (v.forecast) {
    key(out, "forecast", in);
    append_points(out, *v.forecast, in);
  }
  if (!v.lost_by.empty()) {
    key(out, "lost_by", in);
    out += '[';
    for (std::size_t i = 0; i < v.lost_by.size(); ++i) {
      if (i > 0) out += ',';
      newline(out, in + 1);
      append_string(out, v.lost_by[i]);
    }
    newline(out, in);
    out += ']';
  }
  newline(out, depth);
  out += '}';
}

}  // namespace

void append_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buffer[64];
  const char* end = nlohmann::detail::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, static_cast<std::size_t>(end - buffer));
}

void StepText::append(std::string& out, const StepRecord& st) {
  // The step is an element of /steps: its braces at depth 2, the vehicles' at 4.
  constexpr int kStep = 2, kVehicle = 4;
  out += '{';
  key(out, "step", kStep + 1, true);
  append_integer(out, st.step);
  key(out, "t_s", kStep + 1);
  append_number(out, st.t_s);
  key(out, "vehicles", kStep + 1);
  if (st.vehicles.empty()) {
    out += "[]";
  } else {
    out += '[';
    specs_.resize(st.vehicles.size());
    spec_text_.resize(st.vehicles.size());
    for (std::size_t j = 0; j < st.vehicles.size(); ++j) {
      const VehicleRecord& v = st.vehicles[j];
      if (spec_text_[j].empty() || !(specs_[j] == v.spec)) {
        specs_[j] = v.spec;
        spec_text_[j] = spec_text(v.spec, kVehicle + 1);
      }
      if (j > 0) out += ',';
      newline(out, kVehicle);
      append_vehicle(out, v, spec_text_[j], kVehicle);
    }
    newline(out, kStep + 1);
    out += ']';
  }
  newline(out, kStep);
  out += '}';
}

void write_steps(std::ostream& out, const std::vector<StepRecord>& steps, int threads) {
  if (steps.empty()) return;
  constexpr std::size_t kChunkBytes = std::size_t{1} << 20;
  std::string first;
  StepText().append(first, steps.front());
  const std::size_t per_chunk =
      std::clamp<std::size_t>(kChunkBytes / first.size(), 1, steps.size());
  const std::size_t chunks = (steps.size() + per_chunk - 1) / per_chunk;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int workers = static_cast<int>(
      std::min<std::size_t>(static_cast<std::size_t>(threads < 1 ? cores : threads), chunks));
  WorkerPool pool(workers);
  // Two chunks per worker at a time: the text of a batch is what is held in memory.
  std::vector<std::string> texts(2 * static_cast<std::size_t>(workers));
  for (std::size_t c0 = 0; c0 < chunks; c0 += texts.size()) {
    const std::size_t n = std::min(texts.size(), chunks - c0);
    pool.run(n, [&](int, std::size_t i) {
      std::string& t = texts[i];
      t.clear();
      StepText text;
      const std::size_t from = (c0 + i) * per_chunk;
      for (std::size_t k = from; k < std::min(from + per_chunk, steps.size()); ++k) {
        t += k == 0 ? "\n  " : ",\n  ";
        text.append(t, steps[k]);
      }
    });
    for (std::size_t i = 0; i < n; ++i)
      out.write(texts[i].data(), static_cast<std::streamsize>(texts[i].size()));
  }
}

}  // namespace dvp::record::detail
