// What the raster painter (draw_list.cpp) and the vector painter (vector_export.cpp) share so
// that a figure reads the same in PNG, SVG and PDF: the ink colours of text, axes and grid, and
// the tick steps and labels of metre axes, scale bars and colour bars.
#pragma once

#include <algorithm>
#include <array>
#include <string>

#include "viz/colormap.h"
#include "viz/figure.h"

namespace viz {

constexpr Rgba kInk{25, 25, 25, 255};     // titles, labels, legend text
constexpr Rgba kMuted{90, 90, 90, 255};   // tick labels, axis titles
constexpr Rgba kGrid{0, 0, 0, 28};        // metre grid
constexpr Rgba kHalo{20, 20, 20, 170};    // outline of markers drawn over points

// A "nice" step (1, 2, 2.5, 5 x 10^k) giving about `n` intervals over `span`; 1 for an empty span.
float nice_step(float span, float n);
// "12.5" / "-3" / "0.042": a short tick label for `v` on an axis of step `step`.
std::string fmt_tick(float v, float step);

// A box's footprint corners in metres, front-left first, then counter-clockwise; and the middle
// of its front edge (where the heading tick ends).
std::array<Vec2, 4> box_corners(const BoxGlyph& b);
Vec2 box_front(const BoxGlyph& b);
// Where a box's label goes: the top-right corner of the footprint's bounding rectangle in
// pixels, given the panel's metre-to-pixel map.
template <class ToPx>
Vec2 box_label_anchor(const BoxGlyph& b, ToPx&& to_px) {
  Vec2 at{-1e9f, 1e9f};
  for (const Vec2& c : box_corners(b)) {
    const Vec2 q = to_px(c);
    at = {std::max(at[0], q[0]), std::min(at[1], q[1])};
  }
  return at;
}

}  // namespace viz
