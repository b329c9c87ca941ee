#include "dvp/render/output.hpp"

#include <fmt/format.h>

#include "dvp/base/error.hpp"
#include "dvp/image/png.hpp"
#include "dvp/render/cairo_backend.hpp"
#include "dvp/render/gl_backend.hpp"

namespace dvp::render {

void check_output(const std::filesystem::path& file, Backend backend) {
  const FileFormat format = format_for_path(file);
  if (backend == Backend::kGl && format != FileFormat::kPng) {
    throw InputError(file.string(),
                     "the gl backend draws raster images only: use a .png name or --backend cairo");
  }
}

void write_scene(const Scene& scene, const std::filesystem::path& file, Backend backend) {
  check_output(file, backend);
  if (format_for_path(file) == FileFormat::kPng) {
    image::write_png(backend == Backend::kGl ? draw_gl(scene) : draw_cairo(scene), file);
  } else {
    write_cairo(scene, file);
  }
}

}  // namespace dvp::render
