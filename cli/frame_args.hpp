#pragma once
// Options shared by the subcommands that draw frames (render, video, frames, report).
#include <string>

#include "dvp/render/frame.hpp"

namespace dvp::cli {

// "cairo" or "gl"; InputError on --backend otherwise.
render::Backend parse_frame_backend(const std::string& name);
// "WIDTHxHEIGHT" in pixels, each side 1..render::kMaxFrameSidePx and at most
// render::kMaxFramePixels in all; InputError on --size otherwise.
void parse_frame_size(const std::string& text, int& width_px, int& height_px);

}  // namespace dvp::cli
