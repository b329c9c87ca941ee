// golden.html: the verdicts of `dvp golden check -o DIR` as a page, in the same chrome as
// the report's pages.
#include <fmt/format.h>

#include "dvp/base/atomic_file.hpp"
#include "dvp/reports/html.hpp"
#include "page_chrome.hpp"

namespace dvp::reports {
namespace fs = std::filesystem;
namespace {

std::string relative_to(const fs::path& file, const fs::path& dir) {
  return file.lexically_relative(dir).generic_string();
}

}  // namespace

void write_golden_page(const golden::CheckReport& report, const golden::Manifest& manifest,
                       const fs::path& dir) {
  golden::prepare_output_folder(dir);
  const auto esc = [](std::string_view s) { return html_escape(s); };
  std::string html =
      head("dvpsim golden images") +
      fmt::format("<h1>Golden images</h1>\n<p>{}</p>\n<p>Manifest: <code>{}</code></p>\n",
                  esc(report.summary()), esc(manifest.file.string()));
  if (!report.version_differences.empty()) {
    html += "<p>Library versions differ from those that drew the baselines:</p>\n<ul>\n";
    for (const auto& line : report.version_differences)
      html += fmt::format("<li>{}</li>\n", esc(line));
    html += "</ul>\n";
  }
  html +=
      "<table "
      "class=\"sortable\">\n<tr><th>case</th><th>result</th><th>mismatched</th><th>anti-aliased</"
      "th><th>tolerance</th>"
      "<th>details</th></tr>\n";
  for (const auto& o : report.outcomes) {
    const bool pass = o.status == golden::CaseStatus::kPass;
    html += fmt::format(
        "<tr><td>{}</td><td "
        "class=\"{}\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
        pass ? esc(o.golden_case.id)
             : fmt::format("<a href=\"#{}\">{}</a>", esc(o.golden_case.id), esc(o.golden_case.id)),
        pass ? "pass" : "fail", golden::to_string(o.status),
        o.diff ? std::to_string(o.diff->mismatched) : "-",
        o.diff ? std::to_string(o.diff->anti_aliased) : "-",
        esc(o.golden_case.tolerance.describe()), esc(o.message));
  }
  html += "</table>\n";
  for (const auto& o : report.outcomes) {
    if (o.status == golden::CaseStatus::kPass) continue;
    html += fmt::format("<h2 id=\"{}\">{} <span class=\"fail\">{}</span></h2>\n<p>{}</p>\n",
                        esc(o.golden_case.id), esc(o.golden_case.id), golden::to_string(o.status),
                        esc(o.message));
    const auto figure = [&](const fs::path& file, const char* caption) {
      if (file.empty()) {
        html += fmt::format("<figure><figcaption>{} (none)</figcaption></figure>\n", caption);
      } else {
        html += fmt::format(
            "<figure><a href=\"{0}\"><img class=\"golden\" src=\"{0}\" "
            "alt=\"{1}\"></a><figcaption>{1}</figcaption></figure>\n",
            esc(relative_to(file, dir)), caption);
      }
    };
    html += "<div class=\"golden\">\n";
    figure(o.baseline_copy, "baseline");
    figure(o.actual_file, "actual");
    figure(o.diff_file, "diff");
    html += "</div>\n";
    if (!o.baseline_copy.empty() && !o.actual_file.empty())
      html += image_compare(esc(relative_to(o.baseline_copy, dir)),
                            esc(relative_to(o.actual_file, dir)));
    html += fmt::format("<p>If the change is intended: <code>dvp golden update {}</code></p>\n",
                        esc(o.golden_case.id));
  }
  html += page_end();
  write_file_atomically(dir / "golden.html", html);
}

}  // namespace dvp::reports
