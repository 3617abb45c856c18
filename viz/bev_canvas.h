// The interactive BEV canvas as one panel of figure data: every layer of bev_layers.h that its
// toggles switch on, in the order the figure kinds draw them, over a view the caller sets. The
// studio draws this panel; with the same toggles, its layers are those of the figure kinds.
#pragma once

#include <optional>

#include "viz/bev_layers.h"

namespace viz {

struct BevSources {
  const model::Scene* scene = nullptr;      // points and boxes (points may be empty)
  const model::QaRecord* record = nullptr;  // role boxes, relations, truth
  const model::Trace* trace = nullptr;      // a_i, proposals, N_ref, beta, p^
};

struct BevCanvasOptions {
  FigureLayers layers;  // legend, colorbar, axes and scale_bar are the panel's chrome
  PointColoring coloring = PointColoring::height;
  ScalarRange point_range;  // height / intensity
  ScalarRange score_range;  // a_i (alpha_j and beta_i run from 0 to their maximum)
  Colormap point_cmap = Colormap::viridis;
  Colormap score_cmap = Colormap::turbo;
  int label_top_k = 5;   // proposals numbered by alpha_j
  float k = 1;           // glyph scale, as LayerStyle::k
};

// Everything but the view (see set_view below, or Panel::view).
Panel build_bev_canvas(const BevSources& in, const BevCanvasOptions& o);
// The colour bar of the point colouring the canvas shows, if its points layer is on.
std::optional<Colorbar> bev_canvas_colorbar(const BevSources& in, const BevCanvasOptions& o);

}  // namespace viz
