#include "dvp/reports/sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

#include "dvp/base/csv.hpp"
#include "dvp/base/html_escape.hpp"
#include "dvp/render/compose.hpp"
#include "dvp/reports/plot.hpp"
#include "page_chrome.hpp"

namespace dvp::reports {

Interval wilson_interval(std::size_t k, std::size_t n, double z) {
  if (n == 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn;
  const double z2 = z * z;
  const double centre = p + z2 / (2.0 * nn);
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  const double denom = 1.0 + z2 / nn;
  return {std::max(0.0, (centre - half) / denom), std::min(1.0, (centre + half) / denom)};
}

SweepSummary summarize_sweep(const std::string& name, const std::vector<std::string>& variants,
                             const std::vector<SweepRow>& rows) {
  SweepSummary s;
  s.name = name;
  s.runs = rows.size();
  // scenario -> variant -> collided
  std::map<std::string, std::map<std::string, bool>> by_scenario;
  for (const auto& r : rows) by_scenario[r.scenario][r.variant] = r.mev_collided();
  for (const auto& v : variants) {
    VariantSummary vs;
    vs.variant = v;
    std::vector<double> halting;
    for (const auto& r : rows) {
      if (r.variant != v) continue;
      ++vs.runs;
      if (r.mev_collided()) ++vs.mev_collision_runs;
      if (r.avoidable_collisions > 0) ++vs.avoidable_runs;
      vs.avoidable_collisions += r.avoidable_collisions;
      vs.mev_mev_collisions += r.mev_mev_collisions;
      vs.other_mev_collisions += r.other_mev_collisions;
      vs.criteria_passed += r.criteria_passed;
      vs.criteria_failed += r.criteria_failed;
      vs.stranded_mevs += r.stranded_mevs;
      halting.push_back(r.halting_cost);
    }
    if (vs.runs > 0) {
      vs.collision_rate = static_cast<double>(vs.mev_collision_runs) / static_cast<double>(vs.runs);
      double sum = 0.0;
      for (double h : halting) sum += h;
      vs.halting_cost_mean = sum / static_cast<double>(halting.size());
      std::sort(halting.begin(), halting.end());
      const std::size_t m = halting.size() / 2;
      vs.halting_cost_median =
          halting.size() % 2 == 1 ? halting[m] : (halting[m - 1] + halting[m]) / 2.0;
    }
    vs.collision_interval = wilson_interval(vs.mev_collision_runs, vs.runs);
    vs.avoidable_interval = wilson_interval(vs.avoidable_runs, vs.runs);
    s.variants.push_back(vs);
  }
  for (std::size_t i = 0; i < variants.size(); ++i) {
    for (std::size_t j = i + 1; j < variants.size(); ++j) {
      PairSummary p;
      p.a = variants[i];
      p.b = variants[j];
      for (const auto& [scenario, results] : by_scenario) {
        const auto a = results.find(p.a), b = results.find(p.b);
        if (a == results.end() || b == results.end()) continue;
        if (a->second && b->second)
          ++p.both;
        else if (a->second)
          ++p.a_only;
        else if (b->second)
          ++p.b_only;
        else
          ++p.neither;
      }
      s.pairs.push_back(p);
    }
  }
  return s;
}

namespace {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (c < 0x20)
          out += fmt::format("\\u{:04x}", c);
        else
          out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

// JSON has no infinity: a number that is not finite is written as null.
std::string json_number(double v) {
  return std::isfinite(v) ? fmt::format("{}", v) : std::string("null");
}

std::string num(double v) { return fmt::format("{}", v); }

// A number for people: always fixed-point with `decimals` places (never 1.2e+04 beside
// 12.5 in one column); "none" where there is nothing to measure (no pair: +inf gap).
std::string fixed(double v, int decimals) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, decimals) : std::string("none");
}

// The end of a table the page lists at most kListedRuns rows of.
std::string more_in_csv(std::size_t rows) {
  return rows > kListedRuns
             ? fmt::format("</table>\n<p class=\"meta\">and {} more in results.csv</p>\n",
                           rows - kListedRuns)
             : std::string("</table>\n");
}

// A sortable table's start: the header row of `headings` (HTML).
std::string table_start(const std::vector<std::string>& headings) {
  std::string out = "<table class=\"sortable\">\n<tr>";
  for (const auto& h : headings) out += "<th>" + h + "</th>";
  return out + "</tr>\n";
}

// A table row of `cells` (HTML): the first `text_cells` text, the rest numbers.
std::string table_row(const std::vector<std::string>& cells, std::size_t text_cells) {
  std::string out = "<tr>";
  for (std::size_t i = 0; i < cells.size(); ++i)
    out += (i < text_cells ? "<td>" : "<td class=\"num\">") + cells[i] + "</td>";
  return out + "</tr>\n";
}

// `intro` (HTML), then a table of `headings` with one row per variant: its name and
// three counts (cells of `counts(variant)`).
template <typename Counts>
void three_counts(std::string& out, const SweepSummary& s, const std::string& intro,
                  const std::vector<std::string>& headings, Counts&& counts) {
  out += intro + table_start(headings);
  for (const auto& v : s.variants) {
    const auto c = counts(v);
    out += table_row({html_escape(v.variant), fmt::format("{}", c[0]), fmt::format("{}", c[1]),
                      fmt::format("{}", c[2])},
                     1);
  }
  out += "</table>\n";
}

// A run's name, linked to its page when it has one.
struct RunLinks {
  const std::vector<SweepRow>& rows;
  const std::map<std::size_t, std::string>& links;
  std::string operator()(std::size_t row, const std::string& text) const {
    const auto link = links.find(rows[row].index);
    return link == links.end()
               ? html_escape(text)
               : fmt::format("<a href=\"{}\">{}</a>", html_escape(link->second), html_escape(text));
  }
};

std::string page_intro(const SweepSummary& s) {
  return fmt::format(
      "<h1>Sweep {}</h1>\n<p class=\"meta\">{} runs; a run counts as colliding when an MEV is in a "
      "collision (with an MEV, an HDV or an obstacle). "
      "Intervals: Wilson score, 95 %.</p>\n"
      "<p class=\"meta\">Files: <a href=\"results.csv\">results.csv</a> (one row per run), "
      "<a href=\"summary.json\">summary.json</a> (these tables), <a "
      "href=\"sweep.json\">sweep.json</a> "
      "(the runs and their overrides).</p>\n",
      html_escape(s.name), s.runs);
}

void variants_table(std::string& out, const SweepSummary& s) {
  out += "<h2>Variants</h2>\n" +
         table_start({"variant", "runs", "runs with an MEV collision", "collision rate [95 %]",
                      "halting cost mean", "halting cost median",
                      "runs with a collision braking would have avoided [95 %]"});
  for (const auto& v : s.variants) {
    out += table_row({html_escape(v.variant), fmt::format("{}", v.runs),
                      fmt::format("{}", v.mev_collision_runs), html_escape(format_rate(v)),
                      fixed(v.halting_cost_mean, 2), fixed(v.halting_cost_median, 2),
                      fmt::format("{} [{:.4f}, {:.4f}]", v.avoidable_runs, v.avoidable_interval.low,
                                  v.avoidable_interval.high)},
                     1);
  }
  out += "</table>\n";
}

// Each MEV collision by class (sim/collision_class.hpp), then the scenarios' own
// [[expect]] criteria and the stranded MEVs (sim/criteria.hpp).
void count_tables(std::string& out, const SweepSummary& s) {
  three_counts(
      out, s,
      "<h2>MEV collisions by class</h2>\n<p class=\"meta\">Avoidable by braking: some MEV of it, "
      "braking straight from t = 0 at no more than 80 % of its max_braking_decel while the other "
      "drove as it did, would have missed it. MEV-MEV and other: the rest, between two MEVs or "
      "with an HDV or obstacle.</p>\n",
      {"variant", "avoidable by braking", "MEV-MEV", "other"}, [](const auto& v) {
        return std::array{v.avoidable_collisions, v.mev_mev_collisions, v.other_mev_collisions};
      });
  three_counts(out, s,
               "<h2>Acceptance criteria</h2>\n<p class=\"meta\">The criteria the scenario files "
               "declare ([[expect]]; generated scenarios declare none), summed over the runs, and "
               "the MEVs stranded: below 0.1 m/s for 5 s with room to move on.</p>\n",
               {"variant", "criteria passed", "criteria failed", "stranded MEVs"},
               [](const auto& v) {
                 return std::array{v.criteria_passed, v.criteria_failed, v.stranded_mevs};
               });
}

void pairs_table(std::string& out, const SweepSummary& s) {
  if (s.pairs.empty()) return;
  out += "<h2>Paired outcomes</h2>\n" +
         table_start({"A", "B", "A collides, B not", "B collides, A not", "both", "neither"});
  for (const auto& p : s.pairs) {
    out += table_row(
        {html_escape(p.a), html_escape(p.b), fmt::format("{}", p.a_only),
         fmt::format("{}", p.b_only), fmt::format("{}", p.both), fmt::format("{}", p.neither)},
        2);
  }
  out += "</table>\n";
}

void avoidable_table(std::string& out, const std::vector<SweepRow>& rows, const RunLinks& link) {
  const std::vector<std::size_t> avoidable = avoidable_runs(rows, rows.size());
  if (avoidable.empty()) return;
  out += fmt::format("<h2>Runs with a collision braking straight would have avoided: {}</h2>\n",
                     avoidable.size()) +
         table_start({"scenario", "variant", "avoidable", "MEV-MEV", "other", "score"});
  for (std::size_t k = 0; k < avoidable.size() && k < kListedRuns; ++k) {
    const SweepRow& r = rows[avoidable[k]];
    out += table_row(
        {link(avoidable[k], r.scenario), html_escape(r.variant),
         fmt::format("{}", r.avoidable_collisions), fmt::format("{}", r.mev_mev_collisions),
         fmt::format("{}", r.other_mev_collisions), fixed(r.score, 2)},
        2);
  }
  out += more_in_csv(avoidable.size());
}

// For each pair of variants, each way: the scenarios where one collides and the other not.
void disagreement_tables(std::string& out, const SweepSummary& s, const std::vector<SweepRow>& rows,
                         const RunLinks& link) {
  for (const auto& p : s.pairs) {
    for (const auto& [a, b] : {std::pair{p.a, p.b}, std::pair{p.b, p.a}}) {
      const auto list = disagreements(rows, a, b);
      if (list.empty()) continue;
      out += fmt::format("<h2>{} collides, {} does not: {} scenarios</h2>\n", html_escape(a),
                         html_escape(b), list.size()) +
             table_start({"scenario", html_escape(a) + ": score", html_escape(b) + ": score"});
      for (std::size_t k = 0; k < list.size() && k < kListedRuns; ++k) {
        const auto& d = list[k];
        out +=
            table_row({html_escape(d.scenario), link(d.collided, fixed(rows[d.collided].score, 2)),
                       link(d.avoided, fixed(rows[d.avoided].score, 2))},
                      1);
      }
      out += more_in_csv(list.size());
    }
  }
}

// The first `most` runs of `list`, and how many more results.csv has.
void run_table(std::string& out, const std::string& heading, const std::vector<SweepRow>& rows,
               const std::vector<std::size_t>& list, std::size_t most, const RunLinks& link) {
  out +=
      fmt::format("<h2>{}</h2>\n", html_escape(heading)) +
      table_start({"scenario", "variant", "score", "collision cost", "halting cost", "collisions",
                   "MEV collisions", "min gap (m)", "speed kept", "lane changes", "stranded MEVs"});
  for (std::size_t k = 0; k < list.size() && k < most; ++k) {
    const SweepRow& r = rows[list[k]];
    out += table_row(
        {link(list[k], r.scenario), html_escape(r.variant), fixed(r.score, 2),
         fixed(r.collision_cost, 2), fixed(r.halting_cost, 2), fmt::format("{}", r.collisions),
         fmt::format("{}", r.mev_collisions), fixed(r.min_gap_m, 2),
         r.mean_speed_kept ? fixed(*r.mean_speed_kept, 3) : std::string("-"),
         fmt::format("{}", r.lane_changes), fmt::format("{}", r.stranded_mevs)},
        2);
  }
  out += list.size() > most
             ? fmt::format(
                   "</table>\n<p class=\"meta\">and {} more in <a href=\"results.csv\">"
                   "results.csv</a></p>\n",
                   list.size() - most)
             : std::string("</table>\n");
}

}  // namespace

std::string sweep_csv(const std::vector<SweepRow>& rows) {
  std::string out = std::string(kSweepCsvHeader) + "\n";
  for (const auto& r : rows) {
    const auto opt = [](const std::optional<double>& v) { return v ? num(*v) : std::string(); };
    out += fmt::format(
        "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
        csv_field(r.scenario), csv_field(r.variant), r.mevs, r.hdvs, r.collisions, r.mev_collisions,
        num(r.collision_cost), num(r.halting_cost), num(r.score), num(r.min_gap_m),
        r.mean_speed_kept ? num(*r.mean_speed_kept) : std::string(), r.lane_changes,
        r.avoidable_collisions, r.mev_mev_collisions, r.other_mev_collisions, r.max_plan_flips,
        r.mevs_passed, r.lost_messages, r.criteria_passed, r.criteria_failed, r.stranded_mevs,
        opt(r.min_ttc_s), opt(r.min_thw_s), num(r.ttc_below_s), num(r.wall_s));
  }
  return out;
}

std::string sweep_summary_json(const SweepSummary& s) {
  std::string out = fmt::format("{{\n  \"name\": {},\n  \"runs\": {},\n  \"variants\": [",
                                json_string(s.name), s.runs);
  for (std::size_t i = 0; i < s.variants.size(); ++i) {
    const auto& v = s.variants[i];
    out += fmt::format(
        "{}\n    {{\"variant\": {}, \"runs\": {}, \"mev_collision_runs\": {}, \"collision_rate\": "
        "{}, "
        "\"collision_rate_95\": [{}, {}], \"halting_cost_mean\": {}, \"halting_cost_median\": {}, "
        "\"avoidable_runs\": {}, \"avoidable_rate_95\": [{}, {}], \"collisions_by_class\": "
        "{{\"avoidable_by_braking\": {}, \"mev_mev\": {}, \"other\": {}}}, \"criteria_passed\": "
        "{}, "
        "\"criteria_failed\": {}, \"stranded_mevs\": {}}}",
        i ? "," : "", json_string(v.variant), v.runs, v.mev_collision_runs,
        json_number(v.collision_rate), json_number(v.collision_interval.low),
        json_number(v.collision_interval.high), json_number(v.halting_cost_mean),
        json_number(v.halting_cost_median), v.avoidable_runs, json_number(v.avoidable_interval.low),
        json_number(v.avoidable_interval.high), v.avoidable_collisions, v.mev_mev_collisions,
        v.other_mev_collisions, v.criteria_passed, v.criteria_failed, v.stranded_mevs);
  }
  out += s.variants.empty() ? "],\n  \"pairs\": [" : "\n  ],\n  \"pairs\": [";
  for (std::size_t i = 0; i < s.pairs.size(); ++i) {
    const auto& p = s.pairs[i];
    out += fmt::format(
        "{}\n    {{\"a\": {}, \"b\": {}, \"a_collides_only\": {}, \"b_collides_only\": {}, "
        "\"both_collide\": {}, "
        "\"neither_collides\": {}}}",
        i ? "," : "", json_string(p.a), json_string(p.b), p.a_only, p.b_only, p.both, p.neither);
  }
  out += s.pairs.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

std::string format_rate(const VariantSummary& v) {
  if (v.runs == 0) return "n/a (no runs)";
  return fmt::format("{}/{} = {:.4f} [{:.4f}, {:.4f}]", v.mev_collision_runs, v.runs,
                     v.collision_rate, v.collision_interval.low, v.collision_interval.high);
}

std::vector<std::size_t> worst_runs(const std::vector<SweepRow>& rows, std::size_t count) {
  std::vector<std::size_t> order(rows.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (rows[a].score != rows[b].score) return rows[a].score > rows[b].score;
    return rows[a].index < rows[b].index;
  });
  if (order.size() > count) order.resize(count);
  return order;
}

std::vector<std::size_t> avoidable_runs(const std::vector<SweepRow>& rows, std::size_t count) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < rows.size() && out.size() < count; ++i) {
    if (rows[i].avoidable_collisions > 0) out.push_back(i);
  }
  return out;
}

std::vector<Disagreement> disagreements(const std::vector<SweepRow>& rows, const std::string& a,
                                        const std::string& b) {
  std::map<std::string, std::size_t> of_b;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].variant == b) of_b[rows[i].scenario] = i;
  }
  std::vector<Disagreement> out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].variant != a || !rows[i].mev_collided()) continue;
    const auto other = of_b.find(rows[i].scenario);
    if (other != of_b.end() && !rows[other->second].mev_collided())
      out.push_back({rows[i].scenario, i, other->second});
  }
  return out;
}

std::string collision_rate_svg(const SweepSummary& s) {
  // One vertical bar per variant from the interval's low to its high end, crossed at
  // the rate: the plot says at a glance whether two variants' intervals overlap.
  PlotSpec spec;
  spec.title = "Runs with an MEV collision (95 % Wilson interval)";
  spec.x_label = "variant";
  spec.y_label = "rate";
  // A little room below 0, so a variant with no collision is drawn above the axis line.
  double top = 0.0;
  for (const auto& v : s.variants) top = std::max(top, v.collision_interval.high);
  spec.y_min = -0.04 * std::max(top, 0.05);
  for (std::size_t i = 0; i < s.variants.size(); ++i) {
    spec.x_categories.push_back(s.variants[i].variant);
    const auto& v = s.variants[i];
    const double x = static_cast<double>(i + 1);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    Series series;
    series.label = v.variant;
    series.colour = render::mev_colour(static_cast<int>(i));
    series.x = {x, x, nan, x - 0.15, x + 0.15};
    series.y = {v.collision_interval.low, v.collision_interval.high, nan, v.collision_rate,
                v.collision_rate};
    spec.series.push_back(std::move(series));
  }
  return plot_svg(spec);
}

std::string halting_cost_svg(const SweepSummary& s, const std::vector<SweepRow>& rows) {
  // The empirical distribution of halting cost (eq. 7), on log10(1 + cost) since it
  // spans from 0 (every MEV kept its speed) to hundreds (MEVs stopped).
  PlotSpec spec;
  spec.title = "Halting cost per run (eq. 7): share of runs at or below";
  spec.x_label = "log10(1 + halting cost)";
  spec.y_label = "share";
  spec.y_min = 0.0;
  spec.y_max = 1.0;
  for (std::size_t i = 0; i < s.variants.size(); ++i) {
    std::vector<double> costs;
    for (const auto& r : rows) {
      if (r.variant == s.variants[i].variant)
        costs.push_back(std::log10(1.0 + std::max(0.0, r.halting_cost)));
    }
    if (costs.empty()) continue;
    std::sort(costs.begin(), costs.end());
    Series series;
    series.label = s.variants[i].variant;
    series.colour = render::mev_colour(static_cast<int>(i));
    series.dashed = i % 2 == 1;
    const double n = static_cast<double>(costs.size());
    double below = 0.0;
    series.x.push_back(0.0);
    series.y.push_back(0.0);
    for (std::size_t k = 0; k < costs.size(); ++k) {  // a step at each run
      series.x.push_back(costs[k]);
      series.y.push_back(below);
      below = static_cast<double>(k + 1) / n;
      series.x.push_back(costs[k]);
      series.y.push_back(below);
    }
    spec.series.push_back(std::move(series));
  }
  return plot_svg(spec);
}

std::string sweep_page(const SweepSummary& s, const std::vector<SweepRow>& rows, std::size_t worst,
                       const std::map<std::size_t, std::string>& links) {
  std::string out = head(fmt::format("sweep {}", s.name)) + page_intro(s);
  variants_table(out, s);
  count_tables(out, s);
  pairs_table(out, s);
  out += fmt::format(
      "<h2>Plots</h2>\n<div class=\"plots\">\n<img src=\"{}\" alt=\"collision rate per variant "
      "with "
      "its 95 % interval\">\n<img src=\"{}\" alt=\"distribution of halting cost per variant\">\n"
      "</div>\n",
      kCollisionRatePlot, kHaltingCostPlot);
  const RunLinks link{rows, links};
  avoidable_table(out, rows, link);
  disagreement_tables(out, s, rows, link);
  // The worst runs, then every run in the sweep's order (the first kListedAllRuns).
  const std::vector<std::size_t> sorted = worst_runs(rows, worst);
  run_table(out, fmt::format("The {} worst runs by score", sorted.size()), rows, sorted,
            sorted.size(), link);
  std::vector<std::size_t> all(rows.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  run_table(out, fmt::format("All {} runs", rows.size()), rows, all, kListedAllRuns, link);
  out += page_end();
  return out;
}

}  // namespace dvp::reports
