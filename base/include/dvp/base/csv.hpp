#pragma once
// CSV as RFC 4180 writes it, for the tables dvpsim writes (sweep results.csv, `dvp
// export`) and the one it reads (`dvp import csv`): a field holding a comma, a quote or
// a line break is quoted, quotes doubled. Records never span lines here: a line break
// inside a quoted field is refused on reading (no table dvpsim reads needs one).
#include <algorithm>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dvp {

inline std::string csv_field(std::string_view s) {
  if (s.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// The fields of one line (without its line break). On a malformed line (a quote inside
// an unquoted field, text after a closing quote, an unclosed quote) returns nothing and
// says why in `problem`.
inline std::optional<std::vector<std::string>> split_csv_line(std::string_view line,
                                                              std::string& problem) {
  std::vector<std::string> fields;
  std::size_t i = 0;
  while (true) {
    std::string field;
    if (i < line.size() && line[i] == '"') {
      ++i;
      while (true) {
        if (i >= line.size()) {
          problem = "unclosed quote";
          return std::nullopt;
        }
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            field += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        field += line[i++];
      }
      if (i < line.size() && line[i] != ',') {
        problem = "text after a closing quote";
        return std::nullopt;
      }
    } else {
      const std::size_t end = std::min(line.find(',', i), line.size());
      field.assign(line.substr(i, end - i));
      if (field.find('"') != std::string::npos) {
        problem = "a quote inside an unquoted field";
        return std::nullopt;
      }
      i = end;
    }
    fields.push_back(std::move(field));
    if (i >= line.size()) return fields;
    ++i;  // the comma
  }
}

// `s` without its leading and trailing blanks (spaces, tabs).
inline std::string trimmed(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  return std::string(s.substr(b, s.find_last_not_of(" \t") - b + 1));
}

// The tables dvpsim reads (`dvp import csv`, recorded tracks): calls `row(fields)` for
// every line of `text` that is neither blank nor a '#' comment, with its fields split and
// trimmed; `line` counts the lines read (1 = the first) for messages. A malformed line
// calls `fail(problem)`, which throws.
template <typename Row, typename Fail>
void for_each_csv_row(const std::string& text, std::size_t& line, Row&& row, Fail&& fail) {
  std::size_t pos = 0;
  while (pos < text.size()) {
    ++line;
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view content(text.data() + pos, end - pos);
    pos = end + 1;
    if (!content.empty() && content.back() == '\r') content.remove_suffix(1);
    const std::string bare = trimmed(content);
    if (bare.empty() || bare.front() == '#') continue;
    std::string problem;
    auto fields = split_csv_line(content, problem);
    if (!fields) fail(problem);
    for (auto& f : *fields) f = trimmed(f);
    row(*fields);
  }
}

}  // namespace dvp
