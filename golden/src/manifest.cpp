// golden/manifest.toml loading and case expansion (see manifest.hpp).
#include "dvp/golden/manifest.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "dvp/base/error.hpp"
#include "dvp/base/toml_text.hpp"

namespace dvp::golden {
namespace {

namespace fs = std::filesystem;

std::string where(const fs::path& file, const toml::node& node) {
  const auto& src = node.source();
  if (src.begin.line == 0) return file.string();
  return fmt::format("{}:{}:{}", file.string(), src.begin.line, src.begin.column);
}

void reject_unknown_keys(const fs::path& file, const toml::table& table,
                         std::initializer_list<std::string_view> known, std::string_view context) {
  for (const auto& [key, value] : table) {
    if (std::find(known.begin(), known.end(), key.str()) == known.end()) {
      throw InputError(where(file, value),
                       fmt::format("unknown key '{}' in {} (expected one of: {})", key.str(),
                                   context, fmt::join(known, ", ")));
    }
  }
}

std::string string_of(const fs::path& file, const toml::node& node, std::string_view key) {
  const auto* s = node.as_string();
  if (s == nullptr) throw InputError(where(file, node), fmt::format("'{}' must be a string", key));
  if (has_control_character(s->get())) {
    throw InputError(where(file, node),
                     fmt::format("'{}' must not contain control characters", key));
  }
  return s->get();
}

std::int64_t integer_of(const fs::path& file, const toml::node& node, std::string_view key) {
  const auto* i = node.as_integer();
  if (i == nullptr)
    throw InputError(where(file, node), fmt::format("'{}' must be an integer", key));
  return i->get();
}

double number_of(const fs::path& file, const toml::node& node, std::string_view key) {
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  const auto* f = node.as_floating_point();
  if (f == nullptr || !is_finite(f->get())) {
    throw InputError(where(file, node), fmt::format("'{}' must be a finite number", key));
  }
  return f->get();
}

bool bool_of(const fs::path& file, const toml::node& node, std::string_view key) {
  const auto* b = node.as_boolean();
  if (b == nullptr)
    throw InputError(where(file, node), fmt::format("'{}' must be true or false", key));
  return b->get();
}

const toml::array& array_of(const fs::path& file, const toml::node& node, std::string_view key) {
  const auto* a = node.as_array();
  if (a == nullptr || a->empty())
    throw InputError(where(file, node), fmt::format("'{}' must be a non-empty array", key));
  return *a;
}

Tolerance parse_tolerance(const fs::path& file, const toml::table& table,
                          const std::string& backend) {
  reject_unknown_keys(
      file, table, {"threshold", "include_aa", "max_mismatched_pixels", "max_mismatched_fraction"},
      fmt::format("[backends.{}]", backend));
  Tolerance t;
  if (const auto* n = table.get("threshold")) t.threshold = number_of(file, *n, "threshold");
  if (const auto* n = table.get("include_aa")) t.include_aa = bool_of(file, *n, "include_aa");
  if (const auto* n = table.get("max_mismatched_pixels")) {
    t.max_mismatched_pixels = integer_of(file, *n, "max_mismatched_pixels");
  }
  if (const auto* n = table.get("max_mismatched_fraction")) {
    t.max_mismatched_fraction = number_of(file, *n, "max_mismatched_fraction");
  }
  try {
    validate(t.compare_options());
  } catch (const InputError& e) {
    throw InputError(where(file, table), fmt::format("[backends.{}]: {}", backend, e.what()));
  }
  return t;
}

std::string stem_of(const std::string& scenario) { return fs::path(scenario).stem().string(); }

}  // namespace

CompareOptions Tolerance::compare_options() const {
  CompareOptions o;
  o.threshold = threshold;
  o.include_aa = include_aa;
  o.max_mismatched_pixels = max_mismatched_pixels;
  o.max_mismatched_fraction = max_mismatched_fraction;
  return o;
}

std::string Tolerance::describe() const {
  std::string budget;
  if (!max_mismatched_pixels && !max_mismatched_fraction) budget = "0 mismatched pixels";
  if (max_mismatched_pixels) budget = fmt::format("{} mismatched pixels", *max_mismatched_pixels);
  if (max_mismatched_fraction) {
    budget += fmt::format("{}{:g}% of pixels", budget.empty() ? "" : " and ",
                          *max_mismatched_fraction * 100.0);
  }
  return fmt::format("threshold {:g}{}, at most {}", threshold, include_aa ? " incl. AA" : "",
                     budget);
}

std::vector<GoldenCase> Manifest::cases() const {
  std::vector<GoldenCase> out;
  for (const auto& e : entries) {
    for (const auto& backend : e.backends) {
      const auto add = [&](int step, int figure) {
        GoldenCase c;
        c.backend = backend;
        c.scenario = e.scenario;
        c.scenario_file = scenarios_dir / e.scenario;
        c.step = step;
        c.figure = figure;
        const std::string name =
            figure > 0 ? fmt::format("figure-{}", figure) : fmt::format("step-{:04d}", step);
        c.id = fmt::format("{}/{}/{}", backend, stem_of(e.scenario), name);
        c.baseline = baselines_dir / backend / stem_of(e.scenario) / (name + ".png");
        c.tolerance = backends.at(backend);
        out.push_back(std::move(c));
      };
      for (int step : e.steps) add(step, 0);
      for (int figure : e.figures) add(0, figure);
    }
  }
  return out;
}

std::vector<GoldenCase> Manifest::cases_for_file(const fs::path& scenario_file) const {
  std::vector<GoldenCase> out;
  for (auto& c : cases()) {
    std::error_code ec;
    if (fs::equivalent(c.scenario_file, scenario_file, ec) && !ec) out.push_back(std::move(c));
  }
  return out;
}

std::vector<GoldenCase> Manifest::select(const std::vector<std::string>& selectors) const {
  const auto all = cases();
  if (selectors.empty()) return all;
  std::vector<GoldenCase> out;
  std::set<std::string> taken;
  for (const auto& sel : selectors) {
    bool matched = false;
    for (const auto& c : all) {
      const bool hit = c.id == sel || c.id.starts_with(sel + "/") || stem_of(c.scenario) == sel ||
                       c.scenario == sel;
      if (!hit) continue;
      matched = true;
      if (taken.insert(c.id).second) out.push_back(c);
    }
    if (!matched) {
      throw InputError(
          file.string(),
          fmt::format("no golden case matches '{}' (ids look like cairo/{}/step-0000)", sel,
                      entries.empty() ? "SCENARIO" : stem_of(entries.front().scenario)));
    }
  }
  return out;
}

Manifest load_manifest(const fs::path& file) {
  return parse_manifest(read_whole_file(file, "golden manifest", kMaxTomlFileBytes), file);
}

namespace {

// The manifest's schema, folders and image size.
void parse_header(const toml::table& root, const fs::path& file, Manifest& m) {
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  const auto* schema = root.get("schema");
  if (schema == nullptr)
    throw InputError(file.string(), "missing 'schema' (expected \"dvpsim.golden/1\")");
  if (string_of(file, *schema, "schema") != "dvpsim.golden/1") {
    throw InputError(where(file, *schema), "unsupported schema (expected \"dvpsim.golden/1\")");
  }
  m.scenarios_dir = dir / "../scenarios";
  m.baselines_dir = dir / "baselines";
  if (const auto* n = root.get("scenarios_dir"))
    m.scenarios_dir = dir / string_of(file, *n, "scenarios_dir");
  if (const auto* n = root.get("baselines_dir"))
    m.baselines_dir = dir / string_of(file, *n, "baselines_dir");
  m.scenarios_dir = m.scenarios_dir.lexically_normal();
  m.baselines_dir = m.baselines_dir.lexically_normal();
  for (auto [key, value] :
       {std::pair{"width_px", &m.width_px}, std::pair{"height_px", &m.height_px}}) {
    if (const auto* n = root.get(key)) {
      const auto v = integer_of(file, *n, key);
      if (v < 16 || v > 8192)
        throw InputError(where(file, *n), fmt::format("'{}' must be in 16..8192", key));
      *value = static_cast<int>(v);
    }
  }
}

// The [backends.<name>] tables: the tolerance of each backend.
void parse_backends(const toml::table& root, const fs::path& file, Manifest& m) {
  const auto* backends = root.get("backends");
  if (backends == nullptr || !backends->is_table()) {
    throw InputError(file.string(),
                     "missing [backends.<name>] tables (the tolerance of each backend)");
  }
  for (const auto& [key, value] : *backends->as_table()) {
    const std::string name(key.str());
    if (std::find_if(std::begin(kBackendNames), std::end(kBackendNames),
                     [&](const char* b) { return name == b; }) == std::end(kBackendNames)) {
      throw InputError(where(file, value),
                       fmt::format("unknown backend '{}' (expected cairo or gl)", name));
    }
    if (!value.is_table())
      throw InputError(where(file, value), fmt::format("[backends.{}] must be a table", name));
    m.backends[name] = parse_tolerance(file, *value.as_table(), name);
  }
}

// One [[entries]] table: its scenario (a file of scenarios_dir), steps, figures and
// backends (each with a tolerance in `m`).
ManifestEntry parse_entry(const fs::path& file, const toml::node& node, const Manifest& m) {
  std::error_code ec;
  const auto* t = node.as_table();
  if (t == nullptr) throw InputError(where(file, node), "each [[entries]] must be a table");
  reject_unknown_keys(file, *t, {"scenario", "steps", "figures", "backends"}, "[[entries]]");
  ManifestEntry e;
  const auto* scenario = t->get("scenario");
  const auto* steps = t->get("steps");
  const auto* figures = t->get("figures");
  const auto* bes = t->get("backends");
  if (scenario == nullptr || (steps == nullptr && figures == nullptr) || bes == nullptr) {
    throw InputError(where(file, node),
                     "each [[entries]] needs 'scenario', 'steps' and/or 'figures', and 'backends'");
  }
  e.scenario = string_of(file, *scenario, "scenario");
  if (e.scenario.empty() || e.scenario.find('/') != std::string::npos ||
      !e.scenario.ends_with(".toml")) {
    throw InputError(where(file, *scenario),
                     "'scenario' must be a file name in scenarios_dir ending in .toml");
  }
  if (!fs::is_regular_file(m.scenarios_dir / e.scenario, ec)) {
    throw InputError(where(file, *scenario), fmt::format("scenario '{}' not found in {}",
                                                         e.scenario, m.scenarios_dir.string()));
  }
  if (steps != nullptr) {
    for (const auto& s : array_of(file, *steps, "steps")) {
      const auto v = integer_of(file, s, "steps");
      if (v < 0 || v > 1'000'000) throw InputError(where(file, s), "a step must be in 0..1000000");
      e.steps.push_back(static_cast<int>(v));
    }
  }
  if (figures != nullptr) {
    for (const auto& f : array_of(file, *figures, "figures")) {
      const auto v = integer_of(file, f, "figures");
      if (v < 1 || v > 99) throw InputError(where(file, f), "a figure number must be in 1..99");
      e.figures.push_back(static_cast<int>(v));
    }
  }
  for (const auto& b : array_of(file, *bes, "backends")) {
    const std::string name = string_of(file, b, "backends");
    if (!m.backends.contains(name)) {
      throw InputError(where(file, b),
                       fmt::format("backend '{}' has no [backends.{}] tolerance", name, name));
    }
    e.backends.push_back(name);
  }
  return e;
}

}  // namespace

Manifest parse_manifest(const std::string& text, const fs::path& file) {
  const toml::table root = parse_toml(text, file.string());
  reject_unknown_keys(
      file, root,
      {"schema", "scenarios_dir", "baselines_dir", "width_px", "height_px", "backends", "entries"},
      "the manifest");
  Manifest m;
  m.file = file;
  parse_header(root, file, m);
  parse_backends(root, file, m);

  const auto* entries = root.get("entries");
  if (entries == nullptr) throw InputError(file.string(), "missing [[entries]]");
  const auto* list = entries->as_array();
  if (list == nullptr)
    throw InputError(where(file, *entries), "'entries' must be an array of tables ([[entries]])");
  for (const auto& node : *list) m.entries.push_back(parse_entry(file, node, m));
  std::set<std::string> ids;
  for (const auto& c : m.cases()) {
    if (!ids.insert(c.id).second)
      throw InputError(file.string(), fmt::format("case '{}' is listed twice", c.id));
  }
  return m;
}

}  // namespace dvp::golden
