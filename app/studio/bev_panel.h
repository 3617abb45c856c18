// The BEV canvas' content: viz's canvas panel (viz/bev_canvas.h, the layers the figures are made
// of) under the studio's toggles and colour ranges, and the key that says when to rebuild it.
#pragma once

#include <cstdint>
#include <optional>

#include "app/studio/bev_view.h"
#include "model/qa_record.h"
#include "model/scene.h"
#include "model/trace.h"
#include "viz/bev_canvas.h"
#include "viz/figure.h"

namespace app {

struct Layers;

struct BevInputs {
  const model::Scene* scene = nullptr;        // boxes and points (points may be empty)
  const model::QaRecord* record = nullptr;    // highlighted objects, arrows, truth
  const model::Trace* trace = nullptr;        // a_i, proposals, beta, p^
  viz::ScalarRange point_range;               // height / intensity colouring
  viz::ScalarRange score_range;               // a_i (alpha_j and beta_i use their own maxima)
};

// The toggles as viz canvas options (no legend or colour bar inside the panel: the canvas
// draws its colour bar as an overlay, see bev_panel_colorbar).
viz::BevCanvasOptions bev_canvas_options(const BevInputs& in, const Layers& layers);
// Everything but the view; rebuild only when inputs or layers change (see bev_panel_key).
viz::Panel build_bev_panel(const BevInputs& in, const Layers& layers);
std::optional<viz::Colorbar> bev_panel_colorbar(const BevInputs& in, const Layers& layers);
uint64_t bev_panel_key(const BevInputs& in, const Layers& layers);
// Sets the panel's view to what `v` shows in its rect.
void set_panel_view(viz::Panel& panel, const BevView& v);

}  // namespace app
