#include "dvp/record/states_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <map>
#include <optional>
#include <system_error>
#include <vector>

#include "dvp/base/csv.hpp"
#include "dvp/base/error.hpp"
#include "dvp/record/limits.hpp"
#include "toml_write.hpp"

namespace dvp::record {
namespace {

namespace lim = limits;

constexpr std::array kColumns{"id", "kind",    "x",    "speed",    "lane",
                              "y",  "heading", "mode", "length_m", "width_m"};

using detail::toml_float;
using detail::toml_string;

struct Row {
  std::string id, kind, mode;
  double x = 0.0, speed = 0.0, heading = 0.0, length_m = 4.0, width_m = 1.8;
  std::optional<int> lane;
  std::optional<double> y;
};

class Reader {
 public:
  Reader(std::string where, const StatesCsvOptions& options)
      : where_(std::move(where)), options_(options) {}

  std::vector<Row> read(const std::string& text) {
    std::vector<Row> rows;
    std::map<std::string, std::size_t> first_line_of_id;
    for_each_csv_row(
        text, line_,
        [&](const std::vector<std::string>& fields) {
          if (columns_.empty()) {
            header(fields);
            return;
          }
          Row r = row(fields);
          const auto [it, fresh] = first_line_of_id.emplace(r.id, line_);
          if (!fresh) fail(fmt::format("duplicate id '{}' (first on line {})", r.id, it->second));
          rows.push_back(std::move(r));
        },
        [&](const std::string& problem) { fail(problem); });
    if (columns_.empty())
      throw InputError(where_, "no header line (expected columns id,kind,x,speed and lane or y)");
    if (rows.empty()) throw InputError(where_, "no vehicle rows after the header");
    return rows;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(fmt::format("{}:{}", where_, line_), what);
  }

  void header(const std::vector<std::string>& names) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      bool known = false;
      for (const char* c : kColumns) known = known || names[i] == c;
      if (!known) {
        fail(
            fmt::format("unknown column '{}' (expected id, kind, x, speed, lane or y, and "
                        "optionally heading, mode, "
                        "length_m, width_m)",
                        names[i]));
      }
      if (!index_.emplace(names[i], i).second)
        fail(fmt::format("column '{}' appears twice", names[i]));
    }
    for (const char* c : {"id", "kind", "x", "speed"}) {
      if (!index_.count(c)) fail(fmt::format("missing column '{}'", c));
    }
    if (!index_.count("lane") && !index_.count("y"))
      fail("missing column 'lane' or 'y' (one is needed)");
    columns_ = names;
  }

  const std::string* cell(const std::vector<std::string>& fields, const char* name) const {
    const auto it = index_.find(name);
    if (it == index_.end() || fields[it->second].empty()) return nullptr;
    return &fields[it->second];
  }

  double number(const std::string& text, const char* name, lim::Range range,
                const char* unit) const {
    double v = 0.0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !is_finite(v)) {
      fail(fmt::format("{}: '{}' is not a finite number", name, text));
    }
    if (!range.contains(v))
      fail(fmt::format("{}: {} is outside {}..{}{}", name, text, range.min, range.max, unit));
    return v;
  }

  Row row(const std::vector<std::string>& f) const {
    if (f.size() != columns_.size()) {
      fail(fmt::format("expected {} fields (as the header), got {}", columns_.size(), f.size()));
    }
    Row r;
    const auto* id = cell(f, "id");
    if (!id) fail("'id' is empty");
    if (has_control_character(*id)) fail("'id' must not contain control characters");
    r.id = *id;
    const auto* kind = cell(f, "kind");
    if (!kind || !kind_named(*kind))
      fail(fmt::format("kind: '{}' is not mev or hdv", kind ? *kind : ""));
    r.kind = *kind;
    const auto* x = cell(f, "x");
    const auto* speed = cell(f, "speed");
    if (!x) fail("'x' is empty");
    if (!speed) fail("'speed' is empty");
    r.x = number(*x, "x", lim::kPositionXM, " m");
    r.speed = number(*speed, "speed", lim::kSpeedMps, " m/s");
    if (const auto* h = cell(f, "heading"))
      r.heading = number(*h, "heading", lim::kHeadingRad, " rad");
    if (const auto* l = cell(f, "length_m"))
      r.length_m = number(*l, "length_m", lim::kLengthM, " m");
    if (const auto* w = cell(f, "width_m")) r.width_m = number(*w, "width_m", lim::kWidthM, " m");
    if (const auto* m = cell(f, "mode")) {
      if (!mode_named(*m))
        fail(fmt::format("mode: '{}' is not cooperative or non_cooperative", *m));
      if (r.kind == "hdv")
        fail(fmt::format("mode: '{}' is for MEVs (an HDV never cooperates)", *m));
      r.mode = *m;
    }
    const auto* lane = cell(f, "lane");
    const auto* y = cell(f, "y");
    if ((lane != nullptr) == (y != nullptr))
      fail(fmt::format("vehicle '{}' needs exactly one of lane or y", r.id));
    if (lane) {
      int l = 0;
      const auto res = std::from_chars(lane->data(), lane->data() + lane->size(), l);
      if (res.ec != std::errc() || res.ptr != lane->data() + lane->size() || l < 0 ||
          l >= options_.lanes) {
        fail(fmt::format("lane: '{}' is not a lane of the {}-lane road (0..{})", *lane,
                         options_.lanes, options_.lanes - 1));
      }
      r.lane = l;
    } else {
      r.y = number(*y, "y", lim::kPositionXM, " m");
    }
    return r;
  }

  std::string where_;
  const StatesCsvOptions& options_;
  std::size_t line_ = 0;
  std::vector<std::string> columns_;
  std::map<std::string, std::size_t> index_;
};

}  // namespace

ConvertedScenario convert_states_csv(const std::string& csv_text, const std::string& where,
                                     const StatesCsvOptions& options) {
  if (!lim::kLanes.contains(options.lanes)) {
    throw InputError("--lanes", fmt::format("{} is outside {}..{}", options.lanes, lim::kLanes.min,
                                            lim::kLanes.max));
  }
  const std::vector<Row> rows = Reader(where, options).read(csv_text);
  std::string t;
  t += fmt::format("# Initial states converted by `dvp import csv` from {}.\n",
                   escape_control(where));
  t += "# Weights and [prediction] are the defaults (scenarios/weights.toml).\n";
  t += fmt::format("name = {}\n", toml_string(options.name));
  t += fmt::format("title = {}\n",
                   toml_string(fmt::format("Imported from {}", escape_control(where))));
  t += fmt::format("duration_s = {}\n", toml_float(options.duration_s));
  t += fmt::format("\n[road]\nlanes = {}\nlane_width_m = {}\n", options.lanes,
                   toml_float(options.lane_width_m));
  for (const Row& r : rows) {
    t += fmt::format("\n[[vehicles]]\nid = {}\nkind = \"{}\"\n", toml_string(r.id), r.kind);
    if (!r.mode.empty()) t += fmt::format("mode = \"{}\"\n", r.mode);
    if (r.lane)
      t += fmt::format("lane = {}\n", *r.lane);
    else
      t += fmt::format("y = {}\n", toml_float(*r.y));
    t += fmt::format("x = {}\nspeed = {}\n", toml_float(r.x), toml_float(r.speed));
    if (r.heading != 0.0) t += fmt::format("heading = {}\n", toml_float(r.heading));
    t +=
        fmt::format("length_m = {}\nwidth_m = {}\n", toml_float(r.length_m), toml_float(r.width_m));
  }
  // Whatever only the whole scenario shows (vehicles overlapping at t = 0, off the road)
  // is found by the rule every scenario file is checked with.
  ConvertedScenario out;
  out.scenario = parse_scenario_text(t, fmt::format("{} (converted)", where));
  out.toml_text = std::move(t);
  return out;
}

}  // namespace dvp::record
