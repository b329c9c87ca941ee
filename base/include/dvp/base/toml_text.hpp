#pragma once
// TOML input (scenarios, weights, the golden manifest, VERSIONS) parsed with toml++; a
// syntax error becomes one InputError "FILE:LINE:COL: description". Include only from
// targets that link toml++.
#include <toml++/toml.h>

#include <filesystem>
#include <string>
#include <string_view>

#include "dvp/base/error.hpp"
#include "dvp/base/whole_file.hpp"

namespace dvp {

inline toml::table parse_toml(const std::string& text, const std::string& where) {
  try {
    return toml::parse(text, where);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}", where, e.source().begin.line, e.source().begin.column),
                     std::string(e.description()));
  }
}

inline toml::table parse_toml_file(const std::filesystem::path& file, std::string_view what) {
  return parse_toml(read_whole_file(file, what, kMaxTomlFileBytes), file.string());
}

}  // namespace dvp
