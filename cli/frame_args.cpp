#include "frame_args.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cstdint>
#include <string_view>
#include <system_error>
#include <vector>

#include "dvp/base/error.hpp"
#include "dvp/record/limits.hpp"
#include "option_checks.hpp"

namespace dvp::cli {

render::Backend parse_frame_backend(const std::string& name) {
  if (const auto backend = render::backend_named(name)) return *backend;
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
    throw InputError("--size",
                     fmt::format("'{}' is not WIDTHxHEIGHT in pixels (e.g. 1280x480)", text));
  }
  render::check_frame_size(w, h, "--size");
  width_px = w;
  height_px = h;
}

record::View parse_view(const std::string& s) {
  std::vector<double> v;
  std::size_t i = 0;
  while (i <= s.size()) {
    const std::size_t j = std::min(s.find(',', i), s.size());
    const std::string part = s.substr(i, j - i);
    double d = 0.0;
    const auto r = std::from_chars(part.data(), part.data() + part.size(), d);
    if (part.empty() || r.ec != std::errc() || r.ptr != part.data() + part.size() ||
        !is_finite(d)) {
      throw InputError("--view", fmt::format("'{}' is not x0,x1,y0,y1 in metres", s));
    }
    // The same window limits as a scenario's [view] (sim/limits.hpp).
    if (!record::limits::kViewM.contains(d)) {
      throw InputError("--view",
                       fmt::format("{} is outside {}..{} m", part, record::limits::kViewM.min,
                                   record::limits::kViewM.max));
    }
    v.push_back(d);
    i = j + 1;
  }
  if (v.size() != 4 || !(v[0] < v[1]) || !(v[2] < v[3])) {
    throw InputError("--view", fmt::format("'{}' is not x0,x1,y0,y1 with x0 < x1 and y0 < y1", s));
  }
  return {v[0], v[1], v[2], v[3]};
}

render::CameraMode parse_frame_camera(const std::string& name) {
  if (const auto mode = render::camera_named(name)) return *mode;
  throw InputError("--camera",
                   fmt::format("unknown camera '{}' (expected follow, fit or fixed)", name));
}

std::optional<record::View> camera_window(render::CameraMode camera, const std::string& view) {
  if (view.empty()) {
    if (camera == render::CameraMode::kFixed)
      throw InputError("--camera", "fixed needs --view x0,x1,y0,y1");
    return std::nullopt;
  }
  if (camera != render::CameraMode::kFixed)
    throw InputError("--view", "a window is for --camera fixed only");
  return parse_view(view);
}

void add_camera_options(CLI::App& cmd, std::string& camera, std::string& view) {
  cmd.add_option(
         "--camera", camera,
         "follow (a smooth window on the MEVs at one scale, frame height fitted to the road), "
         "fit (the whole run) or fixed (--view)")
      ->capture_default_str();
  cmd.add_option("--view", view, "Road window x0,x1,y0,y1 in metres, with --camera fixed");
}

void add_trail_option(CLI::App& cmd, double& trail_s) {
  cmd.add_option("--trail", trail_s,
                 "Draw each vehicle's path over the last SECONDS, fading with age (0: none)")
      ->check(finite_number(0.0, 600.0))
      ->capture_default_str();
}

}  // namespace dvp::cli
