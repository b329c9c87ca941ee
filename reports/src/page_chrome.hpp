#pragma once
// What every page the project writes starts with (index.html, the use-case pages and
// golden.html): one head, one style sheet, inline so a page needs no other file.
#include <fmt/format.h>

#include <string>

#include "dvp/base/html_escape.hpp"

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
.strip{display:flex;flex-wrap:wrap;gap:.6em}.strip figure{margin:0}.strip img{width:300px;height:auto;border:1px solid #ccc}
figcaption{font-size:.8em;color:#555}
.plots{display:flex;flex-wrap:wrap;gap:.8em}.plots img{width:560px;max-width:100%;height:auto;border:1px solid #ddd}
.golden{display:flex;gap:.6em}.golden figure{margin:0}.golden img{max-width:32vw;height:auto;border:1px solid #ccc}
video{max-width:100%;height:auto;border:1px solid #ccc;background:#000}
#video{width:100%}.scrubber{display:flex;align-items:center;gap:.8em;margin:.4em 0}
#scrub{flex:1}#scrub-label{font-variant-numeric:tabular-nums;min-width:14em}.differs{color:#b00020}
.side{display:flex;gap:.6em}.side figure{flex:1;margin:0}.side video{width:100%}
img.moment{width:360px;height:auto;border:1px solid #ccc}
img.figure{max-width:100%;height:auto;border:1px solid #ccc}
.meta{color:#555;font-size:.9em}
figure{display:inline-block;margin:.5em}img.golden{max-width:32vw;border:1px solid #999;image-rendering:pixelated}
)css";

inline std::string head(const std::string& title) {
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>{}</title>\n<link rel=\"icon\" "
      "href=\"data:,\">\n<style>{}</style>\n</head>\n<body>\n",
      html_escape(title), kCss);
}

}  // namespace dvp::reports
