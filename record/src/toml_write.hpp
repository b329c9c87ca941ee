#pragma once
// Numbers and strings as scenario files write them, for the converters that write one
// (`dvp import csv`, `dvp import commonroad`).
#include <fmt/format.h>

#include <string>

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

}  // namespace dvp::record::detail
