// The figures of a trace (docs/model.md sections 2 and 6): a_i over the point tokens, the M
// proposals with alpha_j, and the point attention beta_i on N_ref around p_j*.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

#include "viz/builder_parts.h"
#include "viz/figure_builders.h"

namespace viz {

using namespace parts;

namespace {

const model::Trace& need_trace(const model::Trace* t, const char* kind) {
  if (!t) throw std::invalid_argument(std::string("figure '") + kind + "' needs a trace (--traces FILE or --checkpoint)");
  return *t;
}

std::string fmt(const char* f, double a, double b = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

}  // namespace

Figure build_scores_figure(const model::Scene& scene, const model::QaRecord* qa, const model::Trace* trace,
                           const FigureOptions& opt) {
  const model::Trace& t = need_trace(trace, "scores");
  check_trace(t, scene, qa);
  Panel p;
  p.view = square_view({0, 0}, opt.extent_m > 0 ? opt.extent_m : kScanHalfExtent, opt);
  p.title = "Proposal scores a_i over the point tokens";
  const ScalarRange r = opt.score_range ? *opt.score_range : token_score_range(t);
  p.subtitle = "P = " + std::to_string(t.token_c.size()) + " tokens; a_i = g_prop(F_i) + eta ||F_i||" +
               fmt(", range %.3g to %.3g", r.lo, r.hi);
  const LayerStyle st = layer_style(opt);
  add_scan_context(p, scene, opt, st);
  if (opt.layers.boxes) {
    add_class_boxes(p, scene, 90, opt.layers.box_labels, false, st);
    add_target_box(p, scene, qa, st);
  }
  if (opt.layers.ego) add_ego(p, st);
  add_token_scores(p, t, {opt.score_cmap, r.lo, r.hi}, opt.mask_top_k, st);
  return single(std::move(p), opt);
}

Figure build_alpha_figure(const model::Scene& scene, const model::QaRecord* qa, const model::Trace* trace,
                          const FigureOptions& opt) {
  const model::Trace& t = need_trace(trace, "alpha");
  check_trace(t, scene, qa);
  if (t.proposals.empty())
    throw std::invalid_argument("trace " + t.qa_id + ": figure 'alpha' needs proposals (PRL did not run: variant " +
                                t.variant + ")");
  Panel p;
  // Zoom on the competition: the strongest proposals, p~ and the truth (the NMS radius
  // and the seeds would be specks over the whole 108 m square).
  std::vector<Vec2> focus;
  {
    std::vector<size_t> by_alpha(t.proposals.size());
    std::iota(by_alpha.begin(), by_alpha.end(), size_t(0));
    std::sort(by_alpha.begin(), by_alpha.end(), [&](size_t a, size_t b) { return t.proposals[a].alpha > t.proposals[b].alpha; });
    for (size_t n = 0; n < std::min<size_t>(by_alpha.size(), size_t(std::max(5, opt.label_top_k))); ++n)
      focus.push_back(t.proposals[by_alpha[n]].p);
  }
  if (t.p_coarse) focus.push_back(*t.p_coarse);
  if (qa && qa->target) focus.push_back({float(qa->target->xy[0]), float(qa->target->xy[1])});
  p.view = opt.extent_m > 0 ? square_view(focus.front(), opt.extent_m, opt) : fit_view(focus, 6.0f, 12.0f, opt);
  int in_view = 0;
  for (const auto& pr : t.proposals)
    in_view += std::fabs(pr.p[0] - p.view.center[0]) <= p.view.half_w && std::fabs(pr.p[1] - p.view.center[1]) <= p.view.half_h;
  const ScalarRange r = opt.alpha_range ? *opt.alpha_range : alpha_range(t);
  p.title = "Proposal attention alpha_j over the M proposals";
  p.subtitle = "M = " + std::to_string(t.proposals.size()) +
               (t.j_star >= 0 ? fmt("; j* = %.0f, alpha_j* = %.3f", t.j_star, t.proposals[size_t(t.j_star)].alpha) : "") +
               "; seeds o_j joined to centres p_j; " + std::to_string(in_view) + " of them in view";
  const LayerStyle st = layer_style(opt);
  const FigureLayers& L = opt.layers;
  add_scan_context(p, scene, opt, st);
  if (L.boxes) {
    add_class_boxes(p, scene, 90, L.box_labels, false, st);
    add_target_box(p, scene, qa, st);
  }
  const ColorScale scale{opt.score_cmap, r.lo, r.hi};
  if (L.proposals) {
    add_proposals(p, t, scale, opt.label_top_k, st);
    add_coarse(p, t, true, st);
  }
  if (qa && L.prediction) add_truth(p, *qa, st);
  if (qa && L.hit_rings) add_hit_rings(p, *qa, st);
  if (L.ego) add_ego(p, st);
  if (st.legend) {
    const std::vector<LegendEntry> legend = proposal_legend(t, scale, opt.label_top_k);
    p.legend.insert(p.legend.end(), legend.begin(), legend.end());
  }
  if (st.colorbar) p.colorbars.push_back({"alpha_j (softmax of s_j)", scale});
  return single(std::move(p), opt);
}

Figure build_beta_figure(const model::Scene& scene, const model::QaRecord* qa, const model::Trace* trace,
                         const FigureOptions& opt) {
  const model::Trace& t = need_trace(trace, "beta");
  check_trace(t, scene, qa);
  if (t.j_star < 0 && !t.p_coarse)
    throw std::invalid_argument("trace " + t.qa_id + ": figure 'beta' needs PRL output (j_star or p_coarse)");
  const Vec2 centre = n_ref_centre(t);
  const float r_agg = trace_r_agg(t);
  Panel p;
  std::vector<Vec2> focus = {centre};
  if (t.pred_xy) focus.push_back(*t.pred_xy);
  if (qa && qa->target) focus.push_back({float(qa->target->xy[0]), float(qa->target->xy[1])});
  p.view = fit_view(focus, r_agg * 1.5f, r_agg * 1.8f, opt);
  const ScalarRange r = opt.beta_range ? *opt.beta_range : beta_range(t);
  p.title = "Point attention beta_i on N_ref around p_j*";
  std::string sub = "|N_ref| = " + std::to_string(t.beta_index.size()) + fmt(" tokens within r_agg = %g m", r_agg);
  if (t.fallback) sub += "; fallback: p^ = p~ (too few points)";
  if (qa && qa->target && t.pred_xy)
    sub += fmt("; |p^ - truth| = %.2f m", std::hypot((*t.pred_xy)[0] - qa->target->xy[0], (*t.pred_xy)[1] - qa->target->xy[1]));
  if (qa && qa->target && t.p_coarse)
    sub += fmt(", |p~ - truth| = %.2f m", std::hypot((*t.p_coarse)[0] - qa->target->xy[0], (*t.p_coarse)[1] - qa->target->xy[1]));
  p.subtitle = sub;
  const LayerStyle st = layer_style(opt);
  const FigureLayers& L = opt.layers;
  add_scan_context(p, scene, opt, st);
  const ColorScale scale{opt.score_cmap, r.lo, r.hi};
  add_beta_tokens(p, t, scale, opt.mask_top_k, st);
  if (L.n_ref) add_n_ref_circle(p, t);
  if (L.boxes) add_target_box(p, scene, qa, st);
  if (L.proposals) add_coarse(p, t, false, st);
  if (qa && L.prediction) add_truth(p, *qa, st);
  if (qa && L.hit_rings) add_hit_rings(p, *qa, st);
  if (L.prediction) add_prediction(p, qa, t, st);  // after p~ so the star p^ is on top
  if (st.legend) {
    const std::vector<LegendEntry> legend = n_ref_legend(t, scale);
    p.legend.insert(p.legend.end(), legend.begin(), legend.end());
  }
  p.scale_bar = true;
  return single(std::move(p), opt);
}

}  // namespace viz
