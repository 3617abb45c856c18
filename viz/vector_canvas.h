// Internal to viz/: the drawing calls the vector painter (vector_export.cpp) makes, in pixel
// coordinates (y down, one unit per pixel of the raster figure), and its two backends: SVG
// written as XML (text stays <text>) and PDF through cairo (fonts embedded, text selectable).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "viz/figure.h"
#include "viz/figure_layout.h"

namespace viz {

// Line styles: width in pixels; dash > 0 draws dashes and gaps of that length.
struct Stroke {
  Rgba color{0, 0, 0, 255};
  float width = 1;
  float dash = 0;
};

class VectorCanvas {
 public:
  virtual ~VectorCanvas() = default;
  virtual void push_clip(const PixelRect& r) = 0;
  virtual void pop_clip() = 0;
  // A polygon or polyline; fill (alpha 0: none) under the stroke (width 0: none).
  virtual void path(const std::vector<Vec2>& pts, bool closed, Rgba fill, const Stroke& s) = 0;
  virtual void circle(Vec2 c, float r, Rgba fill, const Stroke& s) = 0;
  virtual void rect(const PixelRect& r, Rgba fill, const Stroke& s, float rounding = 0) = 0;
  // One line of text in DejaVu Sans with an em of `em_px` pixels, its baseline starting at `baseline`.
  virtual void text(Vec2 baseline, const std::string& s, float em_px, Rgba color) = 0;
  // The finished file.
  virtual std::string finish() = 0;
};

std::unique_ptr<VectorCanvas> make_svg_canvas(float w, float h);
std::unique_ptr<VectorCanvas> make_pdf_canvas(float w, float h);

}  // namespace viz
