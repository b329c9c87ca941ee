#pragma once
// Options shared by the subcommands that turn a run into frames (video, frames, report).
#include <string>

#include "dvp/render/frame.hpp"

namespace dvp::cli {

// "cairo" or "gl"; InputError otherwise.
render::Backend parse_frame_backend(const std::string& name);
// "WIDTHxHEIGHT", each 1..16384; InputError otherwise.
void parse_frame_size(const std::string& text, int& width_px, int& height_px);

}  // namespace dvp::cli
