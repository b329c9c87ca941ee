#include "dvp/reports/ci_summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "dvp/base/html_escape.hpp"

namespace dvp::reports {
namespace fs = std::filesystem;
using golden::CaseOutcome;
using golden::CaseStatus;

namespace {

// "12 mismatched pixels, budget 0"; "" without a diff (missing baseline, error).
std::string mismatch_text(const CaseOutcome& o) {
  if (!o.diff) return "";
  return fmt::format("{} mismatched pixels, budget {}", o.diff->mismatched, o.diff->budget);
}

// Markdown table cells: a | would end the cell, a newline the row.
std::string md_cell(const std::string& text) {
  std::string out;
  for (const char c : escape_control(text)) {
    if (c == '|')
      out += "\\|";
    else
      out += c;
  }
  return out;
}

// The path of `file` from `dir`, if `file` is in `dir` or below it.
std::string relative_inside(const fs::path& file, const fs::path& dir) {
  if (file.empty()) return "";
  std::error_code ec;
  const fs::path rel =
      fs::relative(fs::absolute(file, ec), fs::absolute(dir.empty() ? fs::path(".") : dir, ec), ec);
  if (ec || rel.empty() || *rel.begin() == "..") return "";
  return rel.generic_string();
}

int rank(CaseStatus s) {  // failing first
  switch (s) {
    case CaseStatus::kError:
      return 0;
    case CaseStatus::kFail:
      return 1;
    case CaseStatus::kMissing:
      return 2;
    case CaseStatus::kPass:
      return 3;
  }
  return 3;
}

}  // namespace

std::string golden_junit(const golden::CheckReport& report) {
  const int failures = report.count(CaseStatus::kFail) + report.count(CaseStatus::kMissing);
  const int errors = report.count(CaseStatus::kError);
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<testsuites name=\"dvp golden check\" tests=\"{0}\" failures=\"{1}\" errors=\"{2}\">\n"
      "  <testsuite name=\"golden\" tests=\"{0}\" failures=\"{1}\" errors=\"{2}\" skipped=\"0\">\n",
      report.outcomes.size(), failures, errors);
  for (const auto& o : report.outcomes) {
    const auto& c = o.golden_case;
    out += fmt::format("    <testcase classname=\"golden.{}\" name=\"{}\"", html_escape(c.backend),
                       html_escape(c.id));
    if (o.status == CaseStatus::kPass) {
      out += "/>\n";
      continue;
    }
    const bool error = o.status == CaseStatus::kError;
    std::string detail = o.message;
    const std::string mismatch = mismatch_text(o);
    if (!mismatch.empty()) detail += "\n" + mismatch;
    if (!o.actual_file.empty()) detail += "\nactual: " + o.actual_file.string();
    if (!o.diff_file.empty()) detail += "\ndiff: " + o.diff_file.string();
    detail += "\nbaseline: " + c.baseline.string();
    for (const auto& v : report.version_differences) detail += "\nversion: " + v;
    // html_escape turns control characters into visible escapes, so split the lines first.
    std::string body;
    std::size_t start = 0;
    while (start <= detail.size()) {
      const std::size_t end = std::min(detail.find('\n', start), detail.size());
      body += html_escape(detail.substr(start, end - start)) + (end < detail.size() ? "\n" : "");
      start = end + 1;
    }
    out += fmt::format(">\n      <{0} message=\"{1}\" type=\"{2}\">{3}</{0}>\n    </testcase>\n",
                       error ? "error" : "failure", html_escape(o.message),
                       golden::to_string(o.status), body);
  }
  out += "  </testsuite>\n</testsuites>\n";
  return out;
}

std::string golden_summary_markdown(const golden::CheckReport& report,
                                    const fs::path& markdown_dir) {
  std::vector<const CaseOutcome*> order;
  for (const auto& o : report.outcomes) order.push_back(&o);
  std::stable_sort(order.begin(), order.end(), [](const CaseOutcome* a, const CaseOutcome* b) {
    return rank(a->status) < rank(b->status);
  });
  std::string out =
      fmt::format("### Golden images: {}\n\n", report.passed() ? "all passed" : "FAILED");
  out += report.summary() + "\n\n| case | status | mismatch | diff |\n|---|---|---|---|\n";
  for (const CaseOutcome* o : order) {
    const std::string diff = relative_inside(o->diff_file, markdown_dir);
    out += fmt::format(
        "| `{}` | {} | {} | {} |\n", md_cell(o->golden_case.id), golden::to_string(o->status),
        md_cell(o->status == CaseStatus::kPass ? mismatch_text(*o) : o->message),
        diff.empty() ? "" : fmt::format("<img src=\"{}\" width=\"240\">", html_escape(diff)));
  }
  for (const auto& v : report.version_differences) out += "\n- version differs: " + md_cell(v);
  if (!report.version_differences.empty()) out += "\n";
  return out;
}

std::string sweep_summary_markdown(const SweepSummary& s) {
  std::string out = fmt::format(
      "### Sweep {}: {} runs\n\n| variant | runs | MEV collision rate [95 %] | halting cost "
      "mean | median |\n|---|---|---|---|---|\n",
      md_cell(s.name), s.runs);
  for (const auto& v : s.variants) {
    out += fmt::format("| {} | {} | {} | {:.4g} | {:.4g} |\n", md_cell(v.variant), v.runs,
                       md_cell(format_rate(v)), v.halting_cost_mean, v.halting_cost_median);
  }
  if (!s.pairs.empty()) {
    out +=
        "\n| A | B | A collides, B not | B collides, A not | both | neither "
        "|\n|---|---|---|---|---|---|\n";
    for (const auto& p : s.pairs) {
      out += fmt::format("| {} | {} | {} | {} | {} | {} |\n", md_cell(p.a), md_cell(p.b), p.a_only,
                         p.b_only, p.both, p.neither);
    }
  }
  return out;
}

}  // namespace dvp::reports
