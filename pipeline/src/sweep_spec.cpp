// A sweep spec (docs/sweeps.md; pipeline/sweep.hpp): its scenarios, [generate] and
// [variants.NAME] tables flattened to PATH=VALUE overrides, checked when it is read.
#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <sstream>

#include "dvp/base/error.hpp"
#include "dvp/base/whole_file.hpp"
#include "dvp/pipeline/sweep.hpp"
#include "spec_files.hpp"

namespace dvp::pipeline {
namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t kMaxGenerated = 10000;

using Positioned = std::vector<std::pair<toml::source_position, std::string>>;

std::string value_text(const toml::node& node) {
  if (auto s = node.value_exact<std::string>())
    return *s;  // a bare word: --set takes it as a string
  std::ostringstream os;
  node.visit([&](const auto& v) { os << v; });
  return os.str();
}

// In file order (toml++ keeps a table's keys sorted), so overrides apply as written.
void flatten(const toml::table& table, const std::string& prefix, const fs::path& file,
             Positioned& out) {
  for (const auto& [key, node] : table) {
    const std::string path =
        prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const auto* t = node.as_table()) {
      flatten(*t, path, file, out);
    } else {
      if (node.is_array_of_tables())
        fail_at(file, node, fmt::format("'{}': arrays of tables cannot be set", path));
      out.emplace_back(key.source().begin, path + "=" + value_text(node));
    }
  }
}

// Sorts `items` (source position, value) into the order they stand in the file.
template <typename T>
void sort_by_position(std::vector<std::pair<toml::source_position, T>>& items) {
  std::stable_sort(items.begin(), items.end(), [](const auto& a, const auto& b) {
    return a.first.line != b.first.line ? a.first.line < b.first.line
                                        : a.first.column < b.first.column;
  });
}

toml::table parse_root(const std::string& text, const fs::path& file) {
  try {
    return toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw InputError(
        fmt::format("{}:{}:{}", file.string(), e.source().begin.line, e.source().begin.column),
        std::string(e.description()));
  }
}

void parse_scenarios(const fs::path& file, const toml::node& node, std::vector<fs::path>& files) {
  const auto* arr = node.as_array();
  if (!arr) fail_at(file, node, "'scenarios' must be an array of file names or globs");
  for (const auto& e : *arr) {
    auto s = e.value_exact<std::string>();
    if (!s) fail_at(file, e, "'scenarios' entries must be strings");
    for (auto& f : resolve_scenario_entry(file, e, *s)) files.push_back(std::move(f));
  }
}

void parse_generate(const fs::path& file, const toml::node& node, SweepSpec& spec) {
  const auto* t = node.as_table();
  if (!t) fail_at(file, node, "'generate' must be a table");
  spec.generate_count = 0;
  bool have_count = false;
  for (const auto& [gk, gn] : *t) {
    const std::string g(gk.str());
    auto i = gn.value_exact<std::int64_t>();
    if (g == "count") {
      if (!i || *i < 1 || static_cast<std::uint64_t>(*i) > kMaxGenerated)
        fail_at(file, gn, fmt::format("'count' must be an integer in 1..{}", kMaxGenerated));
      spec.generate_count = static_cast<std::uint64_t>(*i);
      have_count = true;
    } else if (g == "seed") {
      if (!i || *i < 0) fail_at(file, gn, "'seed' must be an integer >= 0");
      spec.generate_seed = static_cast<std::uint64_t>(*i);
    } else if (g == "style") {
      const auto style = record::generator_style_named(gn.value_or(std::string()));
      if (!style) fail_at(file, gn, "'style' must be \"default\" or \"dense\"");
      spec.generate_style = *style;
    } else {
      fail_at(file, gk, fmt::format("unknown key 'generate.{}' (expected count, seed, style)", g));
    }
  }
  if (!have_count) fail_at(file, node, "'generate' needs a count");
}

SweepVariant parse_variant(const fs::path& file, const std::string& name, const toml::node& node) {
  const auto* vt = node.as_table();
  if (!vt) fail_at(file, node, fmt::format("variant '{}' must be a table of PATH = VALUE", name));
  if (name.empty() || has_control_character(name))
    fail_at(file, node, "a variant name must be printable");
  SweepVariant v;
  v.name = name;
  Positioned sets;
  flatten(*vt, "", file, sets);
  sort_by_position(sets);
  for (auto& [pos, text] : sets) v.overrides.push_back(std::move(text));
  return v;
}

void parse_variants(const fs::path& file, const toml::node& node, SweepSpec& spec) {
  const auto* t = node.as_table();
  if (!t) fail_at(file, node, "'variants' must be a table of tables");
  // toml++ keeps tables sorted by key; the spec order is the order in the file.
  std::vector<std::pair<toml::source_position, SweepVariant>> ordered;
  for (const auto& [vk, vn] : *t)
    ordered.emplace_back(vk.source().begin, parse_variant(file, std::string(vk.str()), vn));
  sort_by_position(ordered);
  for (auto& [pos, v] : ordered) spec.variants.push_back(std::move(v));
}

// What a spec must have whatever its keys: scenarios, variants, at most kMaxSweepRuns runs.
void check_spec(const SweepSpec& spec, bool have_scenarios) {
  const fs::path& file = spec.file;
  if (spec.scenarios.empty() && !spec.generate_count) {
    throw InputError(file.string(), have_scenarios
                                        ? "'scenarios' is empty and nothing is generated"
                                        : "no scenarios (give 'scenarios' or [generate])");
  }
  if (spec.variants.empty())
    throw InputError(file.string(), "no variants (add at least one [variants.NAME] table)");
  // Checked before any scenario is generated or loaded.
  const std::uint64_t scenarios = spec.scenarios.size() + spec.generate_count.value_or(0);
  if (scenarios * spec.variants.size() > kMaxSweepRuns) {
    throw InputError(
        file.string(),
        fmt::format("{} scenarios x {} variants make {} runs, more than the {} a sweep may "
                    "have; split it into several specs",
                    scenarios, spec.variants.size(), scenarios * spec.variants.size(),
                    kMaxSweepRuns));
  }
}

}  // namespace

SweepSpec parse_sweep_spec(const std::string& text, const fs::path& file) {
  const toml::table root = parse_root(text, file);
  SweepSpec spec;
  spec.file = file;
  spec.text = text;
  spec.name = file.stem().string();
  std::vector<fs::path> files;
  bool have_scenarios = false;
  for (const auto& [key, node] : root) {
    const std::string k(key.str());
    if (k == "name") {
      auto s = node.value_exact<std::string>();
      if (!s || s->empty() || has_control_character(*s))
        fail_at(file, node, "'name' must be a non-empty string");
      spec.name = *s;
    } else if (k == "scenarios") {
      have_scenarios = true;
      parse_scenarios(file, node, files);
    } else if (k == "generate") {
      parse_generate(file, node, spec);
    } else if (k == "variants") {
      parse_variants(file, node, spec);
    } else {
      fail_at(file, key,
              fmt::format("unknown key '{}' (expected name, scenarios, generate, variants)", k));
    }
  }
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  spec.scenarios = std::move(files);
  check_spec(spec, have_scenarios);
  return spec;
}

SweepSpec load_sweep_spec(const fs::path& file) {
  return parse_sweep_spec(read_whole_file(file, "sweep spec", kMaxTomlFileBytes), file);
}

}  // namespace dvp::pipeline
