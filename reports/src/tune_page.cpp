#include "dvp/reports/tune_page.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <sstream>

#include "dvp/base/error.hpp"
#include "dvp/base/html_escape.hpp"
#include "dvp/render/compose.hpp"
#include "dvp/reports/plot.hpp"
#include "page_chrome.hpp"

namespace dvp::reports {

namespace {

constexpr const char* kHeader =
    "batch,evaluations,runs,sample,batch_best,batch_mean,best,validation,wall_s";

double number(const std::string& field, const std::string& where, std::size_t line) {
  double v = 0.0;
  const auto* end = field.data() + field.size();
  const auto [p, ec] = std::from_chars(field.data(), end, v);
  if (ec != std::errc() || p != end) {
    throw InputError(fmt::format("{}:{}", where, line),
                     fmt::format("expected a number, got '{}'", field));
  }
  return v;
}

std::string plot_of(const std::vector<TuneMethodTrace>& traces, bool validation) {
  PlotSpec spec;
  spec.title = validation ? "Validation objective of the current best (IV.B.2 score per run)"
                          : "Training objective: best so far (solid), batch mean (dashed)";
  spec.x_label = "training runs (simulations)";
  spec.y_label = "log10 objective";
  spec.width_px = 640;
  spec.height_px = 300;
  for (std::size_t i = 0; i < traces.size(); ++i) {
    Series best{traces[i].method, {}, {}, render::mev_colour(static_cast<int>(i)), false};
    Series mean{traces[i].method + " mean", {}, {}, render::mev_colour(static_cast<int>(i)), true};
    for (const auto& r : traces[i].rows) {
      best.x.push_back(static_cast<double>(r.runs));
      mean.x.push_back(static_cast<double>(r.runs));
      const double b = validation ? r.validation : r.best;
      best.y.push_back(std::log10(std::max(b, 1e-6)));
      mean.y.push_back(std::log10(std::max(r.batch_mean, 1e-6)));
    }
    spec.series.push_back(best);
    if (!validation) spec.series.push_back(mean);
  }
  return plot_svg_inline(spec, validation ? "validation-" : "training-");
}

}  // namespace

std::string tune_progress_csv(const std::vector<TuneProgressRow>& rows) {
  std::string out = std::string(kHeader) + "\n";
  for (const auto& r : rows) {
    out += fmt::format("{},{},{},{},{},{},{},{},{:.3f}\n", r.batch, r.evaluations, r.runs, r.sample,
                       r.batch_best, r.batch_mean, r.best, r.validation, r.wall_s);
  }
  return out;
}

std::vector<TuneProgressRow> parse_tune_progress_csv(const std::string& text,
                                                     const std::string& where) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kHeader)
    throw InputError(where, "not a dvp tune progress.csv");
  std::vector<TuneProgressRow> rows;
  std::size_t n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string field; std::getline(ss, field, ',');) f.push_back(field);
    if (f.size() != 9) throw InputError(fmt::format("{}:{}", where, n), "expected 9 fields");
    TuneProgressRow r;
    r.batch = static_cast<std::size_t>(number(f[0], where, n));
    r.evaluations = static_cast<std::size_t>(number(f[1], where, n));
    r.runs = static_cast<std::size_t>(number(f[2], where, n));
    r.sample = static_cast<std::size_t>(number(f[3], where, n));
    r.batch_best = number(f[4], where, n);
    r.batch_mean = number(f[5], where, n);
    r.best = number(f[6], where, n);
    r.validation = number(f[7], where, n);
    r.wall_s = number(f[8], where, n);
    rows.push_back(r);
  }
  return rows;
}

std::string tune_index_html(const TunePage& page) {
  std::string h = head(page.title);
  h += fmt::format("<h1>{}</h1>\n<p class=\"meta\">spec {}</p>\n<p>{}</p>\n",
                   html_escape(page.title), html_escape(page.spec), html_escape(page.summary));
  h += "<h2>Validation set</h2>\n<table class=\"sortable\">\n<tr><th>weights</th><th>objective per "
       "run</th><th>runs</th>"
       "<th>MEV collision rate (95 % Wilson)</th><th>halting cost mean</th><th>paper checks "
       "passed</th></tr>\n";
  for (const auto& s : page.scores) {
    const auto ci = wilson_interval(s.collided, s.runs);
    const double rate =
        s.runs ? static_cast<double>(s.collided) / static_cast<double>(s.runs) : 0.0;
    h += fmt::format(
        "<tr><td>{}</td><td>{:.5g}</td><td>{}</td><td>{}/{} = {:.3f} [{:.3f}, "
        "{:.3f}]</td><td>{:.4g}</td>"
        "<td>{}</td></tr>\n",
        html_escape(s.label), s.objective, s.runs, s.collided, s.runs, rate, ci.low, ci.high,
        s.halting_cost_mean,
        s.checks_total ? fmt::format("{} of {}", s.checks_passed, s.checks_total) : "no use-cases");
  }
  h += "</table>\n<h2>Convergence</h2>\n";
  if (!page.traces.empty()) {
    h += "<figure>" + plot_of(page.traces, false) + "</figure>\n";
    h += "<figure>" + plot_of(page.traces, true) + "</figure>\n";
  }
  h += "<h2>Weights</h2>\n<table "
       "class=\"sortable\">\n<tr><th>weight</th><th>tuned</th><th>shipped</th><th>ratio</"
       "th></tr>\n";
  for (const auto& [name, v] : page.weights) {
    h += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n", html_escape(name),
                     v.first, v.second,
                     v.second != 0.0 ? fmt::format("{:.3g}", v.first / v.second) : "");
  }
  h += "</table>\n" + page_end();
  return h;
}

}  // namespace dvp::reports
