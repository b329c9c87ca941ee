#pragma once
// Options shared by the subcommands that draw frames (render, video, frames, report).
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "dvp/render/camera.hpp"
#include "dvp/render/frame.hpp"

namespace dvp::cli {

// "cairo" or "gl"; InputError on --backend otherwise.
render::Backend parse_frame_backend(const std::string& name);
// "WIDTHxHEIGHT" in pixels, each side 1..render::kMaxFrameSidePx and at most
// render::kMaxFramePixels in all; InputError on --size otherwise.
void parse_frame_size(const std::string& text, int& width_px, int& height_px);

// "x0,x1,y0,y1" in metres within sim/limits.hpp's window limits; InputError on --view.
record::View parse_view(const std::string& text);
// --camera and --view (video, frames, report): the window of --camera fixed, nothing
// for follow and fit; InputError when fixed has no --view or another camera has one.
void add_camera_options(CLI::App& cmd, std::string& camera, std::string& view);
render::CameraMode parse_frame_camera(const std::string& name);  // InputError on --camera
// --trail SECONDS (render, video, frames): each vehicle's path up to the step, fading with
// age (render::Style::trail_s).
void add_trail_option(CLI::App& cmd, double& trail_s);
std::optional<record::View> camera_window(render::CameraMode camera, const std::string& view);

}  // namespace dvp::cli
