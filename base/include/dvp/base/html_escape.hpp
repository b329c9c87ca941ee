#pragma once
// The one HTML escape of every page the project writes (the report's pages and
// golden.html): & < > " ' as entities, and control characters as visible escapes
// (escape_control: "\n", "\x1b"), so any user text is safe and legal in HTML and XML.
#include <string>
#include <string_view>

#include "dvp/base/printable.hpp"

namespace dvp {

inline std::string html_escape(std::string_view text) {
  // Control characters first (XML 1.0 forbids most of C0; a newline would split an id
  // that should read as one): escape_control writes them as visible \n, \x1b, ...
  const std::string printable = escape_control(text);
  std::string out;
  out.reserve(printable.size());
  for (char c : printable) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out.push_back(c);
    }
  }
  return out;
}

}  // namespace dvp
