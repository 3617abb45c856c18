// The canvas composition: the layers in the order the figure kinds draw them (scan, class and
// role boxes, the N_ref circle, the proposals and p~, relations, truth, hit rings, p^, ego).
#include "viz/bev_canvas.h"

#include "viz/builder_parts.h"

namespace viz {

namespace {

bool token_colouring(PointColoring c) { return c == PointColoring::a_i || c == PointColoring::beta; }

LayerStyle canvas_style(const BevCanvasOptions& o) {
  LayerStyle st;
  st.k = o.k;
  st.legend = o.layers.legend;
  st.colorbar = o.layers.colorbar;
  return st;
}

}  // namespace

std::optional<Colorbar> bev_canvas_colorbar(const BevSources& in, const BevCanvasOptions& o) {
  if (!o.layers.points) return std::nullopt;
  switch (o.coloring) {
    case PointColoring::height:
    case PointColoring::intensity:
      return point_colorbar(o.coloring, {o.point_cmap, o.point_range.lo, o.point_range.hi});
    case PointColoring::a_i:
      return point_colorbar(o.coloring, {o.score_cmap, o.score_range.lo, o.score_range.hi});
    case PointColoring::beta: {
      const ScalarRange r = in.trace ? beta_range(*in.trace) : ScalarRange{};
      return point_colorbar(o.coloring, {o.score_cmap, r.lo, r.hi});
    }
  }
  return std::nullopt;
}

Panel build_bev_canvas(const BevSources& in, const BevCanvasOptions& o) {
  Panel p;
  p.axes = o.layers.axes;
  p.scale_bar = o.layers.scale_bar;
  const LayerStyle st = canvas_style(o);
  const FigureLayers& L = o.layers;
  const model::Trace* t = in.trace;
  const model::QaRecord* qa = in.record;
  if (L.range_rings) add_range_rings(p, parts::range_ring_reach(parts::kScanHalfExtent));
  if (L.points && in.scene) {
    if (!token_colouring(o.coloring)) {
      add_scan_points(p, *in.scene, o.coloring, {o.point_cmap, o.point_range.lo, o.point_range.hi}, 0, st);
    } else {
      add_context_points(p, *in.scene, 0, st);
      if (t && o.coloring == PointColoring::a_i)
        add_token_scores(p, *t, {o.score_cmap, o.score_range.lo, o.score_range.hi}, 0, st);
      if (t && o.coloring == PointColoring::beta) {
        const ScalarRange r = beta_range(*t);
        add_beta_tokens(p, *t, {o.score_cmap, r.lo, r.hi}, 0, st);
      }
    }
  }
  if (L.objectness && in.scene) add_object_like_points(p, *in.scene, 0, st);
  if (L.boxes && in.scene) {
    // With a record the other boxes step back, as in the qa figure.
    add_class_boxes(p, *in.scene, qa ? 110 : 255, L.box_labels, false, st);
    if (qa) add_role_boxes(p, *in.scene, *qa, st);
  }
  if (t && L.n_ref) add_n_ref_circle(p, *t);
  if (t && L.proposals) {
    add_proposals(p, *t, {o.score_cmap, 0, alpha_range(*t).hi}, o.label_top_k, st);
    add_coarse(p, *t, true, st);
  }
  if (qa && L.relations) add_relations(p, *qa, st);
  if (qa && L.prediction) add_truth(p, *qa, st);
  if (qa && L.hit_rings) add_hit_rings(p, *qa, st);
  if (t && L.hops) add_hops(p, *t, st);
  if (t && L.prediction) add_prediction(p, qa, *t, st);
  if (L.ego) add_ego(p, st);
  return p;
}

}  // namespace viz
