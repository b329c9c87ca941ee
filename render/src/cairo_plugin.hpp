#pragma once
// The one entry point of the Cairo plugin, libdvp_cairo.so: the Cairo backend
// (cairo_backend.cpp) beside dvp, opened by cairo_loader.cpp the first time a frame, a
// figure or a plot is drawn. Cairo brings 14 shared libraries (pixman, fontconfig,
// expat, X11, xcb and theirs) that a command which draws nothing (`dvp --help`,
// `dvp run`, `dvp golden diff`) need not load at start-up. As with the GL
// providers (gl_plugin.hpp), plugin and executable come from one build, so C++ types
// cross the boundary and the ABI number catches a plugin left from another build.
#include <cstdint>
#include <string>
#include <vector>

#include "dvp/image/pixel_allocator.hpp"
#include "dvp/render/cairo_backend.hpp"

namespace dvp::render {

inline constexpr int kCairoPluginAbi = 2;

// The premultiplied ARGB32 pixels Cairo draws a frame into, on PixelAllocator (huge
// pages from 2 MiB, as Image's). The caller keeps one per thread (cairo_loader.cpp),
// reused while the size stays the same: fresh multi-MB buffers cost more in page faults
// than drawing a frame does. So the plugin holds no state of its own.
using CairoPixels = std::vector<std::uint8_t, image::PixelAllocator<std::uint8_t>>;

struct CairoPlugin {
  int abi = kCairoPluginAbi;
  image::Image (*draw)(const Scene& scene, CairoPixels& pixels) = nullptr;
  std::string (*encode)(const Scene& scene, FileFormat format) = nullptr;
  CairoVersions (*versions)() = nullptr;
};

// Defined by the plugin (cairo_backend.cpp); dvp calls them through CairoPlugin only.
image::Image draw_with_cairo(const Scene& scene, CairoPixels& pixels);
std::string encode_with_cairo(const Scene& scene, FileFormat format);
CairoVersions cairo_library_versions();

}  // namespace dvp::render

extern "C" const dvp::render::CairoPlugin* dvp_cairo_plugin();
