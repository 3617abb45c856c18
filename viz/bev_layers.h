// The BEV layers every picture of a scan is made of, as figure data: the scan coloured by height
// or intensity, class boxes, the QA objects by role, relation arrows, the true centre and the
// prediction p^ with the hit rings, the point tokens by a_i, the proposals by alpha_j, p~, the
// N_ref circle and tokens by beta_i, range rings and the ego; their colour ranges, colour bars
// and legend entries. The figure kinds (figure_builders.h) and the studio canvas (bev_canvas.h)
// both draw with these, so a layer looks the same wherever it is shown.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "model/qa_record.h"
#include "model/scene.h"
#include "model/trace.h"
#include "viz/figure.h"
#include "viz/figure_builders.h"

namespace viz {

// Glyph sizes scale with k (1 = a 1024-pixel panel); legend entries and colour bars are
// added only where asked for.
struct LayerStyle {
  float k = 1;
  bool legend = true;
  bool colorbar = true;
};
// k from the figure size (at least 0.5), legend and colour bar from its layers.
LayerStyle layer_style(const FigureOptions& opt);

// A marker glyph (edge_px 0: no edge).
Marker make_marker(Vec2 xy, MarkerShape shape, float size_px, Rgba fill, Rgba edge, float edge_px,
                   std::string label = "");

// ---- colour ranges
// Lower and upper percentile of the finite values of `v` (q in [0,1]); {0,1} when empty.
ScalarRange percentile_range(std::vector<float> v, float q_lo, float q_hi);
// The scan value a colouring maps: intensity for `intensity`, else the height z.
float scan_value(const model::LidarPoint& q, PointColoring c);
// 1st..99th percentile of the scan's values (per-sample normalisation of the points).
ScalarRange scan_range(const std::vector<model::LidarPoint>& pts, PointColoring c);
// a_i: min..max over the trace; alpha_j and beta_i: 0..max.
ScalarRange token_score_range(const model::Trace& t);
ScalarRange alpha_range(const model::Trace& t);
ScalarRange beta_range(const model::Trace& t);
// The colour bar that explains a colouring of the points.
Colorbar point_colorbar(PointColoring c, const ColorScale& scale);

// ---- the scan and the boxes
// The scan coloured by `scale` over scan_value (size_px 0: from k), with its colour bar.
void add_scan_points(Panel& p, const model::Scene& s, PointColoring c, const ColorScale& scale, float size_px,
                     const LayerStyle& st);
// The scan in one light grey, as context under other layers (size_px 0: from k).
void add_context_points(Panel& p, const model::Scene& s, float size_px, const LayerStyle& st);
// The points the objectness seed gate calls object-like (model/analysis/objectness.h, with the
// ground rule the network uses), in one colour over the scan, with a legend entry. What the gate
// rejected (walls, curbs, canopies) stays in the scan's own colours beneath.
constexpr Rgba kObjectLikeColor{255, 120, 0, 230};
void add_object_like_points(Panel& p, const model::Scene& s, float size_px, const LayerStyle& st);
// Every box in its class colour at `alpha`, the class name beside it when `labels`, and a legend
// entry per class shown when `legend` (and st.legend).
void add_class_boxes(Panel& p, const model::Scene& s, uint8_t alpha, bool labels, bool legend, const LayerStyle& st);
// Range rings every 10 m (every 20 m past 60 m) out to max_r, under the points.
void add_range_rings(Panel& p, float max_r);
void add_ego(Panel& p, const LayerStyle& st);

// ---- the QA record
Rgba role_color(const std::string& role);  // reference, intermediate, target, prediction
// Reference / intermediate / target as thick role-coloured, labelled boxes (a square marker
// where the scene has no box), with legend entries.
void add_role_boxes(Panel& p, const model::Scene& s, const model::QaRecord& qa, const LayerStyle& st);
// The target's box alone, outlined in the target colour (context for the trace figures).
void add_target_box(Panel& p, const model::Scene& s, const model::QaRecord* qa, const LayerStyle& st);
// One arrow per relation step, from the query point (else the reference) through the
// intermediate to the target, and the query point's marker.
void add_relations(Panel& p, const model::QaRecord& qa, const LayerStyle& st);
// The true centre (a plus).
void add_truth(Panel& p, const model::QaRecord& qa, const LayerStyle& st);
// Rings at the hit radii of model/analysis around the true centre.
void add_hit_rings(Panel& p, const model::QaRecord& qa, const LayerStyle& st);
// The prediction p^ (a star) and a dashed line to the true centre when the record has one.
void add_prediction(Panel& p, const model::QaRecord* qa, const model::Trace& t, const LayerStyle& st);

// ---- the trace (docs/model.md)
// The PRL radii the trace was made with.
float trace_r_agg(const model::Trace& t);
float trace_r_nms(const model::Trace& t);
// The point tokens coloured by a_i (highest on top); below the mask_top_k highest in grey
// (0 = all in colour); with its colour bar and the mask's legend entry.
void add_token_scores(Panel& p, const model::Trace& t, const ColorScale& scale, int mask_top_k, const LayerStyle& st);
// Seeds o_j joined to centres p_j, sized and coloured by alpha_j (strongest on top), the
// label_top_k strongest numbered, r_NMS around j*'s seed and a ring on p_j*.
void add_proposals(Panel& p, const model::Trace& t, const ColorScale& scale, int label_top_k, const LayerStyle& st);
// Legend of add_proposals (and of p~ when the trace has one), the numbered proposals last.
std::vector<LegendEntry> proposal_legend(const model::Trace& t, const ColorScale& scale, int label_top_k);
// p~ (a white diamond): `labelled` beside the proposals, larger and plain on the N_ref zoom.
void add_coarse(Panel& p, const model::Trace& t, bool labelled, const LayerStyle& st);
// The centre of N_ref: p_j* (p~ when PRL selected no proposal).
Vec2 n_ref_centre(const model::Trace& t);
// The r_agg circle around p_j* that holds N_ref.
void add_n_ref_circle(Panel& p, const model::Trace& t);
// The point tokens: N_ref sized and coloured by beta_i (highest on top, below mask_top_k in
// grey), the others in grey; with the colour bar of beta_i.
void add_beta_tokens(Panel& p, const model::Trace& t, const ColorScale& scale, int mask_top_k, const LayerStyle& st);
std::vector<LegendEntry> n_ref_legend(const model::Trace& t, const ColorScale& scale);
// Where each retrieval hop of a multi-hop model landed (Trace::hops): its p^ (else the centre
// of its j*) as a triangle in its role's colour, labelled "hop k", joined in hop order by a
// dashed line that ends at the answer p^. Nothing where the trace has no hops.
void add_hops(Panel& p, const model::Trace& t, const LayerStyle& st);
// The position add_hops marks for hop k; nullopt where the hop names no valid j* and no p^.
std::optional<Vec2> hop_position(const model::Trace& t, size_t k);

}  // namespace viz
