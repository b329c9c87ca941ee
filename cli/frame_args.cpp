#include "frame_args.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cstdint>
#include <string_view>
#include <system_error>

#include "dvp/base/error.hpp"

namespace dvp::cli {

render::Backend parse_frame_backend(const std::string& name) {
  if (name == "cairo") return render::Backend::kCairo;
  if (name == "gl") return render::Backend::kGl;
  throw InputError("--backend", fmt::format("unknown backend '{}' (expected cairo or gl)", name));
}

void parse_frame_size(const std::string& text, int& width_px, int& height_px) {
  const auto x = text.find('x');
  auto number = [](std::string_view part, int& out) {
    const auto r = std::from_chars(part.data(), part.data() + part.size(), out);
    return r.ec == std::errc() && r.ptr == part.data() + part.size() && out > 0;
  };
  const std::string_view v(text);
  int w = 0, h = 0;
  if (x == std::string::npos || !number(v.substr(0, x), w) || !number(v.substr(x + 1), h)) {
    throw InputError("--size", fmt::format("'{}' is not WIDTHxHEIGHT in pixels (e.g. 1280x480)", text));
  }
  if (w > render::kMaxFrameSidePx || h > render::kMaxFrameSidePx ||
      static_cast<std::int64_t>(w) * h > render::kMaxFramePixels) {
    throw InputError("--size", fmt::format("{}x{} is too large (at most {} pixels a side and {} in all)", w, h,
                                           render::kMaxFrameSidePx, render::kMaxFramePixels));
  }
  width_px = w;
  height_px = h;
}

}  // namespace dvp::cli
