#pragma once
// What every page the project writes starts and ends with (index.html, the use-case
// pages, golden.html, the sweep and tune pages): one head, one style sheet and, at the
// end, the script of the sortable tables, inline so a page needs no other file.
#include <fmt/format.h>

#include <string>

#include "dvp/base/html_escape.hpp"
#include "image_compare_js.hpp"
#include "table_sort_js.hpp"

namespace dvp::reports {

// Shared by every page: inline, so the pages need no other file.
inline constexpr const char* kCss = R"css(
body{font-family:"DejaVu Sans",Verdana,sans-serif;margin:1.5em;color:#222;background:#fff}
h1{font-size:1.5em;margin:0 0 .3em}h2{font-size:1.15em;margin:1.4em 0 .5em}
table{border-collapse:collapse;font-size:.9em}
th,td{border:1px solid #ccc;padding:.3em .5em;text-align:left;vertical-align:middle}
th{background:#f2f2f2}td.num{text-align:right;font-variant-numeric:tabular-nums}
.pass{color:#176d17;font-weight:bold}.fail{color:#b00020;font-weight:bold}.none{color:#777}
img.thumb{width:200px;height:auto;display:block}
.strip{display:flex;flex-wrap:wrap;gap:.6em}.strip figure{margin:0}.strip img{width:640px;max-width:100%;height:auto;border:1px solid #ccc}
figcaption{font-size:.8em;color:#555}
.plots{display:flex;flex-wrap:wrap;gap:.8em}.plots img{width:560px;max-width:100%;height:auto;border:1px solid #ddd}
.golden{display:flex;gap:.6em;max-width:100%}.golden figure{margin:0;flex:1 1 0;min-width:0}.golden img{width:100%;height:auto;border:1px solid #ccc;box-sizing:border-box}
.compare{margin:.4em 0 1em}.compare .stack{position:relative;display:inline-block;max-width:100%}.compare .stack img{display:block;max-width:100%;height:auto;image-rendering:pixelated}
.compare .stack img.over{position:absolute;left:0;top:0;width:100%;height:100%}.compare label{font-size:.85em;margin-right:.6em}
video{max-width:100%;height:auto;border:1px solid #ccc;background:#000}
#video{width:100%}.scrubber{display:flex;align-items:center;gap:.8em;margin:.4em 0}
#scrub{flex:1}#scrub-label{font-variant-numeric:tabular-nums;min-width:14em}.differs{color:#b00020}
.beside{display:flex;flex-wrap:wrap;gap:0 1.2em;align-items:flex-start}.beside h3{margin:.3em 0}.beside table{font-size:.82em}.beside th,.beside td{padding:.2em .4em}
.side{display:flex;gap:.6em}.side figure{flex:1;margin:0}.side video{width:100%}
img.moment{width:360px;height:auto;border:1px solid #ccc}
img.figure{max-width:100%;height:auto;border:1px solid #ccc}
.meta{color:#555;font-size:.9em}
th.sort{cursor:pointer;user-select:none}th.sort::after{content:" \2195";color:#aaa}
th[aria-sort=ascending]::after{content:" \2191";color:#222}th[aria-sort=descending]::after{content:" \2193";color:#222}
input.filter{display:block;margin:.3em 0;font:inherit;font-size:.85em;padding:.15em .4em;width:16em}
.plots figure.plot{position:relative;display:block;margin:0;width:560px;max-width:100%}.plots figure.plot img{width:100%;display:block}
.plot .cursor{position:absolute;width:0;border-left:1.5px solid #b00020;pointer-events:none}
.plot .hover{position:absolute;top:2px;right:4px;font-size:.75em;color:#333;background:#fffe;pointer-events:none;white-space:pre;text-align:right;line-height:1.25}
figure{display:inline-block;margin:.5em}img.golden{image-rendering:pixelated}
)css";

inline std::string head(const std::string& title) {
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>{}</title>\n<link rel=\"icon\" "
      "href=\"data:,\">\n<style>{}</style>\n</head>\n<body>\n",
      html_escape(title), kCss);
}

// A golden case's baseline under its actual image, with the swipe / onion-skin slider of
// image_compare_js.hpp; paths relative to the page, already escaped.
inline std::string image_compare(const std::string& baseline, const std::string& actual) {
  return fmt::format(
      "<div class=\"compare\"><label>compare <select aria-label=\"comparison\"><option "
      "value=\"swipe\">swipe</option><option value=\"onion\">onion skin</option></select></label>"
      "<input type=\"range\" min=\"0\" max=\"100\" value=\"50\" aria-label=\"baseline to "
      "actual\"><br><span class=\"stack\"><img src=\"{}\" alt=\"baseline\"><img class=\"over\" "
      "src=\"{}\" alt=\"actual over the baseline\"></span></div>\n",
      baseline, actual);
}

// The end of every page: the scripts after every element they drive.
inline std::string page_end() {
  return std::string("<script>") + kTableSortJs + "</script>\n<script>" + kImageCompareJs +
         "</script>\n</body>\n</html>\n";
}

}  // namespace dvp::reports
