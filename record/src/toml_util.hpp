#pragma once
// Small helpers that turn toml++ nodes into checked values with one-line errors
// ("FILE:LINE:COL: problem").
#include <toml++/toml.h>

#include <string>

#include "dvp/base/error.hpp"
#include "dvp/base/toml_text.hpp"
#include "dvp/record/limits.hpp"
#include "dvp/record/planner_settings.hpp"
#include "dvp/record/weights.hpp"

namespace dvp::record::detail {

// A node that came from `--set PATH=VALUE` (overrides.cpp) is named by that override.
[[noreturn]] inline void fail_at(const std::string& file, const toml::node& node,
                                 const std::string& what) {
  const auto& src = node.source();
  if (src.path && src.path->starts_with("--set ")) throw InputError(*src.path, what);
  throw InputError(fmt::format("{}:{}:{}", file, src.begin.line, src.begin.column), what);
}

inline double require_number(const toml::node& node, const std::string& file,
                             const std::string& key) {
  double v = 0.0;
  if (auto i = node.value_exact<int64_t>()) {
    v = static_cast<double>(*i);
  } else if (auto d = node.value_exact<double>()) {
    v = *d;
  } else {
    fail_at(file, node, fmt::format("'{}' must be a number", key));
  }
  if (!is_finite(v)) fail_at(file, node, fmt::format("'{}' must be finite, got {}", key, v));
  return v;
}

inline std::int64_t require_integer(const toml::node& node, const std::string& file,
                                    const std::string& key) {
  auto i = node.value_exact<int64_t>();
  if (!i) fail_at(file, node, fmt::format("'{}' must be an integer", key));
  return *i;
}

// A number inside `range` (limits.hpp), with its unit in the message.
inline double require_in(const toml::node& node, const std::string& file, const std::string& key,
                         limits::Range range, std::string_view unit) {
  const double v = require_number(node, file, key);
  if (!range.contains(v)) {
    fail_at(file, node,
            fmt::format("'{}' must be in {}..{}{}, got {}", key, range.min, range.max, unit, v));
  }
  return v;
}

// An integer inside `range`, checked before it is narrowed, so 4294967296 is never lane 0.
inline int require_int_in(const toml::node& node, const std::string& file, const std::string& key,
                          limits::Range range) {
  const std::int64_t v = require_integer(node, file, key);
  if (static_cast<double>(v) < range.min || static_cast<double>(v) > range.max) {
    fail_at(file, node,
            fmt::format("'{}' must be an integer in {}..{}, got {}", key, range.min, range.max, v));
  }
  return static_cast<int>(v);
}

// Names and ids are printed in messages, pages and figures: no control characters.
inline std::string require_string(const toml::node& node, const std::string& file,
                                  const std::string& key) {
  auto s = node.value_exact<std::string>();
  if (!s) fail_at(file, node, fmt::format("'{}' must be a string", key));
  if (has_control_character(*s))
    fail_at(file, node, fmt::format("'{}' must not contain control characters", key));
  return *s;
}

inline const toml::table& require_table(const toml::node& node, const std::string& file,
                                        const std::string& key) {
  const auto* t = node.as_table();
  if (!t) fail_at(file, node, fmt::format("'{}' must be a table", key));
  return *t;
}

}  // namespace dvp::record::detail

namespace dvp::record {
// Override the keys present in `table` (unknown keys are errors).
Weights apply_weights_table(const toml::table& table, const std::string& where, Weights w);
PlannerSettings apply_planner_table(const toml::table& table, const std::string& where,
                                    PlannerSettings p);
}  // namespace dvp::record
