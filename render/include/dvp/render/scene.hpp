#pragma once
// The display list a backend draws (docs/design.md#drawing: state, then scene, then backend): plain
// primitives in pixel coordinates (x right, y down, origin at the top-left corner of the
// canvas; for SVG/PDF one pixel is one point). A backend sees primitives, never vehicles.
// Each primitive carries a Role naming what it depicts, so tests and tools can count
// "planned points" without knowing the drawing details.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace dvp::render {

struct Rgba {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  std::uint8_t a = 255;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Vec2&, const Vec2&) = default;
};

// Axis-aligned rectangle in pixels: top-left corner and size.
struct RectPx {
  double x = 0.0;
  double y = 0.0;
  double w = 0.0;
  double h = 0.0;
  friend bool operator==(const RectPx&, const RectPx&) = default;
};

enum class Role : std::uint8_t {
  kDecoration,  // frames, panel borders
  kAxis,        // axis lines, ticks and tick labels
  kRoadSurface,
  kRoadEdge,       // solid road boundaries
  kLaneMarking,    // dashed lane separators
  kVehicle,        // an MEV or a moving HDV body
  kObstacle,       // a stationary HDV body
  kCollisionMark,  // the extra marking of a vehicle that has collided
  kVehicleLabel,
  kPlannedPoint,  // circle
  kDesiredPoint,  // cross
  kHdvPrediction,
  kLegend,
  kStepLabel,
  kTitle,
  kCaption,
  kHud,    // the per-MEV band of review videos (hud.hpp)
  kTrail,  // where a vehicle has been (Style::trail_s)
};

// Line style. An empty dash pattern is a solid line; otherwise alternating on/off
// lengths in pixels starting with "on" at the first point. Caps and joins are round.
struct Stroke {
  Rgba color;
  double width_px = 1.0;
  std::vector<double> dash_px;
  friend bool operator==(const Stroke&, const Stroke&) = default;
};

struct Polyline {
  std::vector<Vec2> points;
  Stroke stroke;
  bool closed = false;
  Role role = Role::kDecoration;
};

struct Circle {
  Vec2 centre;
  double radius_px = 1.0;
  std::optional<Stroke> stroke;
  std::optional<Rgba> fill;
  Role role = Role::kDecoration;
};

// An "×": the two diagonals of a square of side 2 * half_px centred on `centre`.
struct Cross {
  Vec2 centre;
  double half_px = 1.0;
  Stroke stroke;
  Role role = Role::kDecoration;
};

// A rotated rectangle: `length_px` along the direction (cos angle, sin angle) in pixel
// coordinates (so a world heading h with y up is angle = -h), `width_px` across it.
struct Box {
  Vec2 centre;
  double length_px = 1.0;
  double width_px = 1.0;
  double angle_rad = 0.0;
  std::optional<Rgba> fill;
  std::optional<Stroke> stroke;
  Role role = Role::kDecoration;
};

struct FilledRect {
  RectPx rect;
  Rgba fill;
  Role role = Role::kDecoration;
};

enum class HAlign : std::uint8_t { kLeft, kCentre, kRight };
// kBaseline: anchor.y is the baseline; kMiddle: half the cap height above the
// baseline; kTop: the font's ascender; kBottom: the font's descender.
enum class VAlign : std::uint8_t { kBaseline, kMiddle, kTop, kBottom };

// UTF-8 text in DejaVu Sans (the one project font, loaded explicitly).
struct Text {
  Vec2 anchor;
  std::string utf8;
  double size_px = 12.0;
  Rgba color;
  HAlign h_align = HAlign::kLeft;
  VAlign v_align = VAlign::kBaseline;
  Role role = Role::kDecoration;
};

// Restricts every following primitive to `rect` (integer pixel edges), or lifts the
// restriction when `rect` is empty.
struct Clip {
  std::optional<RectPx> rect;
};

using Primitive = std::variant<Polyline, Circle, Cross, Box, FilledRect, Text, Clip>;

struct Scene {
  int width_px = 0;
  int height_px = 0;
  Rgba background{255, 255, 255, 255};
  std::vector<Primitive> items;
};

// Splits a polyline into its dashes (each a solid polyline) following `stroke.dash_px`.
// A solid stroke gives the polyline itself. Backends without native dashing use it.
std::vector<std::vector<Vec2>> dash_polyline(const std::vector<Vec2>& points, bool closed,
                                             const std::vector<double>& dash_px);

}  // namespace dvp::render
