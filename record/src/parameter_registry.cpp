#include "dvp/record/parameter_registry.hpp"

#include <fmt/format.h>

#include <string_view>

namespace dvp::record {

namespace {

// 1e9 rather than 1000000000 or 1e+09.
std::string number_text(double v) {
  std::string t = fmt::format("{:g}", v);
  for (const char* from : {"e+0", "e+", "e-0"}) {
    if (const auto at = t.find(from); at != std::string::npos) {
      t.replace(at, std::string_view(from).size(), from[1] == '-' ? "e-" : "e");
      break;
    }
  }
  return t;
}

std::string range_text(const ParameterInfo& p) {
  return number_text(p.range.min) + ".." + number_text(p.range.max);
}

}  // namespace

std::string parameters_markdown() {
  std::string out =
      "| key | table | range | unit | paper | meaning | tuned by `dvp tune` |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const auto& p : parameter_registry()) {
    out += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} |\n", p.key,
                       p.planner() ? "`[planner]`" : "weights", range_text(p), p.unit, p.paper,
                       p.doc, p.tunable ? "yes" : "no");
  }
  return out;
}

}  // namespace dvp::record
