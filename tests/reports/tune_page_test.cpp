// The tuning page: its two convergence plots are inline SVG, each with its own ids.
#include "dvp/reports/tune_page.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>

using namespace dvp::reports;

namespace {

TunePage two_methods() {
  TunePage page;
  page.title = "tune";
  page.spec = "spec.toml";
  for (const char* method : {"random", "cmaes"}) {
    TuneMethodTrace trace{method, {}};
    for (std::size_t b = 1; b <= 3; ++b) {
      TuneProgressRow r;
      r.batch = b;
      r.runs = 10 * b;
      r.batch_best = r.best = 5.0 / static_cast<double>(b);
      r.batch_mean = 8.0 / static_cast<double>(b);
      r.validation = 6.0 / static_cast<double>(b);
      trace.rows.push_back(r);
    }
    page.traces.push_back(trace);
  }
  return page;
}

std::set<std::string> matches(const std::string& text, const std::regex& re) {
  std::set<std::string> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it)
    out.insert((*it)[1]);
  return out;
}

}  // namespace

// Cairo names the glyphs of every SVG it writes glyph0-0, glyph0-1, ...: inlined twice
// unchanged, the second plot would draw its text with the first one's glyphs.
TEST(TunePage, EveryInlineSvgIdIsUniqueAndEveryReferenceResolves) {
  const std::string html = tune_index_html(two_methods());
  const std::regex id(R"re(\bid="([^"]+)")re");
  std::size_t count = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), id); it != std::sregex_iterator();
       ++it)
    ++count;
  const std::set<std::string> ids = matches(html, id);
  ASSERT_GT(ids.size(), 10u);
  EXPECT_EQ(ids.size(), count) << "an id appears twice";
  std::set<std::string> references = matches(html, std::regex(R"re(href="#([^"]+)")re"));
  references.merge(matches(html, std::regex(R"re(url\(#([^)]+)\))re")));
  ASSERT_FALSE(references.empty());
  for (const auto& r : references) EXPECT_TRUE(ids.count(r)) << r;
  EXPECT_EQ(html.find("<?xml"), std::string::npos);
}
