// draw_cairo and the Cairo file output for dvp: the drawing is done by the Cairo plugin
// (cairo_plugin.hpp), opened on first use; choosing the format and writing the file
// atomically stay here.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <string>

#include "cairo_plugin.hpp"
#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/plugin.hpp"
#include "dvp/render/cairo_backend.hpp"

namespace dvp::render {
namespace {

const CairoPlugin& plugin() {
  return loaded_plugin<CairoPlugin>("libdvp_cairo.so", "drawing with Cairo", "dvp_cairo_plugin",
                                    kCairoPluginAbi);
}

}  // namespace

image::Image draw_cairo(const Scene& scene) {
  thread_local CairoPixels pixels;  // one per thread (cairo_plugin.hpp says why here)
  return plugin().draw(scene, pixels);
}

std::string encode_cairo(const Scene& scene, FileFormat format) {
  return plugin().encode(scene, format);
}

CairoVersions cairo_versions() { return plugin().versions(); }

FileFormat format_for_path(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".png") return FileFormat::kPng;
  if (ext == ".svg") return FileFormat::kSvg;
  if (ext == ".pdf") return FileFormat::kPdf;
  throw InputError(file.string(),
                   fmt::format("unknown output extension '{}' (expected .png, .svg or .pdf)", ext));
}

void write_cairo(const Scene& scene, const std::filesystem::path& file) {
  const FileFormat format = format_for_path(file);
  const std::string bytes = encode_cairo(scene, format);
  write_file_atomically(file, bytes);
}

}  // namespace dvp::render
