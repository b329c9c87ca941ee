#pragma once
// What the sweep and tune specs share: errors at a TOML position ("SPEC:LINE:COL: what")
// and scenario entries resolved to files (a file, or `*?[` globs in the file-name part,
// relative to the spec's folder).
#include <fmt/format.h>
#include <fnmatch.h>
#include <toml++/toml.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "dvp/base/error.hpp"

namespace dvp::pipeline {

template <class Located>  // a toml::node or a toml::key
[[noreturn]] void fail_at(const std::filesystem::path& file, const Located& node,
                          const std::string& what) {
  const auto& src = node.source();
  throw InputError(fmt::format("{}:{}:{}", file.string(), src.begin.line, src.begin.column), what);
}

// The files `entry` names; an error at `node` when it names none.
inline std::vector<std::filesystem::path> resolve_scenario_entry(
    const std::filesystem::path& spec_file, const toml::node& node, const std::string& entry) {
  namespace fs = std::filesystem;
  const fs::path base = spec_file.parent_path().empty() ? fs::path(".") : spec_file.parent_path();
  const fs::path pattern = fs::path(entry).is_absolute() ? fs::path(entry) : base / entry;
  const std::string name = pattern.filename().string();
  std::error_code ec;
  if (name.find_first_of("*?[") == std::string::npos) {
    if (!fs::is_regular_file(pattern, ec))
      fail_at(spec_file, node, fmt::format("no scenario file '{}'", entry));
    return {pattern};
  }
  const fs::path dir = pattern.parent_path();
  if (!fs::is_directory(dir, ec))
    fail_at(spec_file, node, fmt::format("'{}': no folder '{}'", entry, dir.string()));
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.is_regular_file() &&
        ::fnmatch(name.c_str(), e.path().filename().c_str(), FNM_PERIOD) == 0) {
      out.push_back(e.path());
    }
  }
  if (out.empty()) fail_at(spec_file, node, fmt::format("'{}' matches no file", entry));
  return out;
}

}  // namespace dvp::pipeline
