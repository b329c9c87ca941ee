#pragma once
// Writing a Scene to a file by extension: .png through either backend (encoded by
// dvp::image's write_png), .svg and .pdf through Cairo (vector output). Everything is
// validated before drawing, and files are written atomically.
#include <filesystem>

#include "dvp/render/frame.hpp"
#include "dvp/render/scene.hpp"

namespace dvp::render {

// Throws InputError for an unknown extension, or a vector format asked of the GL
// backend, before anything is drawn or written.
void check_output(const std::filesystem::path& file, Backend backend);

void write_scene(const Scene& scene, const std::filesystem::path& file,
                 Backend backend = Backend::kCairo);

}  // namespace dvp::render
