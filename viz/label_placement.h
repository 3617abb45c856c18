// Where a panel's labels go in pixels, computed once from the figure data so that the GL draw
// list and the vector export place every label alike. Each label starts where its glyph puts
// it (box labels at the footprint's top-right, arrow labels beside the shaft's middle, marker
// labels right of the marker, texts at their anchor and offset). Then, in drawing order, a label
// that would overlap a label placed before it or a marker glyph, or reach past the plot's edge,
// moves to the first free candidate spot near its start (above, below, to the other side); when
// no candidate is free it takes the one overlapping least. Ring labels stay where they are but
// count as taken space.
#pragma once

#include <string>
#include <vector>

#include "viz/figure.h"
#include "viz/figure_layout.h"

namespace viz {

class FontSet;

enum class LabelSource { box, arrow, marker, text };

struct PlacedLabel {
  LabelSource source = LabelSource::text;
  int index = 0;       // into the panel's boxes / arrows / markers / texts
  PixelRect rect;      // the text's rectangle, top-left at (rect.x, rect.y), whole pixels
  float px = 13;       // text size
  bool moved = false;  // not at its starting spot
};

// Every label of `p`'s boxes, arrows, markers and texts (those with text), in drawing order.
std::vector<PlacedLabel> place_labels(const Panel& p, const PanelLayout& L, const TextPixels& tp, const FontSet& fonts);

// What a placed label shows and how: its text, colour and whether a white box goes behind it.
struct LabelLook {
  const std::string* text = nullptr;
  Rgba color;
  bool background = true;
};
LabelLook label_look(const Panel& p, const PlacedLabel& l);

// Whether two rectangles share any area.
bool rects_overlap(const PixelRect& a, const PixelRect& b);

}  // namespace viz
