// A figure as plain data, separate from drawing it: panels of BEV layers in world metres plus the
// text that explains them. Builders (figure_builders.h) fill it from a scene, a QA record
// and a trace; GlRenderer draws it in a window or headless. Nothing here touches GL.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "viz/colormap.h"

namespace viz {

using Vec2 = std::array<float, 2>;  // BEV world point (x right, y forward), metres

enum class TextSize { small, normal, large };

// How a label's position relates to its text box.
enum class Anchor { top_left, top, top_right, left, center, right, bottom_left, bottom, bottom_right };

// Where the anchor sits in a text's box, as fractions of its width and height (top-left = 0, 0).
// Every backend (GL, SVG, PDF) places text by this one rule.
inline void anchor_fraction(Anchor a, float& fx, float& fy) {
  fx = (a == Anchor::top || a == Anchor::center || a == Anchor::bottom) ? 0.5f
     : (a == Anchor::top_right || a == Anchor::right || a == Anchor::bottom_right) ? 1.0f : 0.0f;
  fy = (a == Anchor::left || a == Anchor::center || a == Anchor::right) ? 0.5f
     : (a == Anchor::bottom_left || a == Anchor::bottom || a == Anchor::bottom_right) ? 1.0f : 0.0f;
}

// Points with one colour each: from `color` when non-empty, else `value` through
// `scale`, else `uniform_color`. Sizes are pixel diameters.
struct PointLayer {
  std::string name;                  // "points", "a_i", "beta_i", ...
  std::vector<Vec2> xy;              // (N)
  std::vector<float> value;          // (N) or empty
  std::vector<Rgba> color;           // (N) or empty
  ColorScale scale;                  // maps `value` to colour (clamped to [lo, hi])
  Rgba uniform_color{90, 90, 90, 255};
  float size_px = 2.0f;
  std::vector<float> size;           // (N) per-point diameter in px, or empty
};

// An oriented BEV rectangle: centre, length along yaw, width across.
struct BoxGlyph {
  Vec2 c{};
  float l = 0, w = 0, yaw = 0;   // yaw: counter-clockwise from +x to the length axis
  Rgba edge{0, 0, 0, 255};
  Rgba fill{0, 0, 0, 0};         // alpha 0: not filled
  float line_px = 2.0f;
  bool heading_tick = true;      // a line from the centre to the front edge
  bool halo = true;              // a thin dark outline under the edge, for contrast over points
  bool dashed = false;
  std::string label;             // drawn beside the box ("" = none)
};

struct CircleGlyph {
  Vec2 c{};
  float r = 1;                   // metres
  Rgba edge{0, 0, 0, 255};
  Rgba fill{0, 0, 0, 0};
  float line_px = 1.5f;
  bool dashed = false;
  bool under_points = false;     // drawn before the points (range rings), else over them
  std::string label;             // drawn at the top of the circle
};

struct ArrowGlyph {
  Vec2 from{}, to{};
  Rgba color{0, 0, 0, 255};
  float line_px = 3.0f;
  float head_px = 14.0f;         // arrow head length
  std::string label;             // drawn at the middle of the shaft
};

struct Polyline {
  std::vector<Vec2> pts;
  bool closed = false;
  Rgba color{0, 0, 0, 255};
  float line_px = 1.5f;
  bool dashed = false;
};

enum class MarkerShape { circle, cross, plus, star, triangle_up, square, diamond, ego };

struct Marker {
  Vec2 xy{};
  MarkerShape shape = MarkerShape::circle;
  float size_px = 12.0f;         // outer diameter
  Rgba fill{0, 0, 0, 255};
  Rgba edge{255, 255, 255, 255};
  float edge_px = 1.5f;
  float yaw = 1.5707963f;        // orientation of triangle_up / ego (default: +y forward)
  std::string label;             // drawn to the right of the marker
};

struct TextLabel {
  Vec2 xy{};                     // world position
  std::string text;
  Rgba color{20, 20, 20, 255};
  TextSize size = TextSize::normal;
  Anchor anchor = Anchor::bottom_left;
  Vec2 offset_px{4, -4};         // pixel offset from the projected point (y down)
  bool background = true;        // a translucent white box behind the text
};

enum class LegendSwatch { box, point, line, ring, marker };

struct LegendEntry {
  std::string label;
  Rgba color{0, 0, 0, 255};
  LegendSwatch swatch = LegendSwatch::box;
  MarkerShape shape = MarkerShape::circle;  // for LegendSwatch::marker
};

// A vertical colour bar explaining one ColorScale.
struct Colorbar {
  std::string label;             // e.g. "height z (m)", "a_i (proposal score)"
  ColorScale scale;
};

// World rectangle shown in the plot area; the plot keeps equal metres per pixel on
// both axes, so the rectangle is widened along one axis to fill the area.
struct View {
  Vec2 center{0, 0};
  float half_w = 54, half_h = 54;  // metres
};

struct Panel {
  std::string title;              // wrapped to the panel width
  std::string subtitle;           // smaller second block (e.g. the answer), may be ""
  View view;
  bool axes = true;               // metre ticks and grid
  bool scale_bar = true;
  Rgba background{255, 255, 255, 255};
  Rgba plot_background{250, 250, 250, 255};
  // Drawn in this order: circles under_points, points, circles, polylines, boxes, arrows,
  // markers, texts; then legend and colour bars in the right-hand column.
  std::vector<CircleGlyph> circles;
  std::vector<PointLayer> points;
  std::vector<Polyline> polylines;
  std::vector<BoxGlyph> boxes;
  std::vector<ArrowGlyph> arrows;
  std::vector<Marker> markers;
  std::vector<TextLabel> texts;
  std::vector<LegendEntry> legend;
  std::vector<Colorbar> colorbars;
};

// One or more panels on a rows x cols grid, each of width/cols x (height - title)/rows.
struct Figure {
  std::string title;              // sheet title above the grid ("" = none)
  int width = 1024, height = 1024;
  int rows = 1, cols = 1;
  Rgba background{255, 255, 255, 255};
  std::vector<Panel> panels;      // row-major, rows*cols at most
};

}  // namespace viz
