// The layers of a trace (docs/model.md): a_i over the point tokens, the M proposals with
// alpha_j, j* and r_NMS, p~, the N_ref circle around p_j* and beta_i on its tokens.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "model/analysis/prl_params.h"
#include "viz/bev_layers.h"

namespace viz {

namespace {

// The value of the k-th largest entry (k >= 1); -inf when k covers everything.
float kth_largest(std::vector<float> v, int k) {
  if (k <= 0 || size_t(k) >= v.size()) return -INFINITY;
  std::nth_element(v.begin(), v.begin() + (k - 1), v.end(), std::greater<float>());
  return v[size_t(k - 1)];
}

// Indices of `v` by increasing value (drawn in this order, the highest ends on top).
template <class Key>
std::vector<size_t> ascending(size_t n, Key key) {
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key(a) < key(b); });
  return order;
}

std::string fmt(const char* f, double a, double b = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

const Rgba kMaskGrey{175, 175, 175, 255};

}  // namespace

// The radii the trace records (format 2); the paper's for a trace without them.
float trace_r_agg(const model::Trace& t) { return t.prl && t.prl->r_agg > 0 ? t.prl->r_agg : float(model::kPrlRAgg); }
float trace_r_nms(const model::Trace& t) { return t.prl && t.prl->r_nms >= 0 && t.prl->r_agg > 0 ? t.prl->r_nms : float(model::kPrlRNms); }

void add_token_scores(Panel& p, const model::Trace& t, const ColorScale& scale, int mask_top_k, const LayerStyle& st) {
  PointLayer L;
  L.name = "a_i";
  L.scale = scale;
  L.size_px = std::max(3.0f, 5.0f * st.k);
  const float cut = kth_largest(t.token_a, mask_top_k);
  for (size_t i : ascending(t.token_c.size(), [&](size_t i) { return t.token_a[i]; })) {
    L.xy.push_back(t.token_c[i]);
    L.color.push_back(t.token_a[i] >= cut ? scale.color(t.token_a[i]) : with_alpha(kMaskGrey, 200));
  }
  p.points.push_back(std::move(L));
  if (st.colorbar) p.colorbars.push_back(point_colorbar(PointColoring::a_i, scale));
  if (mask_top_k > 0 && st.legend)
    p.legend.push_back({"below the top " + std::to_string(mask_top_k), kMaskGrey, LegendSwatch::point});
}

void add_proposals(Panel& p, const model::Trace& t, const ColorScale& scale, int label_top_k, const LayerStyle& st) {
  const float amax = alpha_range(t).hi;
  const float k = st.k;
  // Low alpha first so the strong proposals are drawn on top.
  const std::vector<size_t> order = ascending(t.proposals.size(), [&](size_t j) { return t.proposals[j].alpha; });
  for (size_t j : order) {
    const auto& pr = t.proposals[j];
    Polyline l;
    l.pts = {pr.o, pr.p};
    l.color = {60, 60, 60, 160};
    l.line_px = 1;
    p.polylines.push_back(l);
    p.markers.push_back(make_marker(pr.o, MarkerShape::cross, std::max(5.0f, 7.0f * k), {60, 60, 60, 220}, {}, 0));
    const float share = std::sqrt(std::max(0.0f, pr.alpha) / amax);
    p.markers.push_back(
        make_marker(pr.p, MarkerShape::circle, (5.0f + 17.0f * share) * k, scale.color(pr.alpha), {30, 30, 30, 255}, 1));
  }
  // The top-k by alpha: a short rank label beside the centre (the values are in the legend).
  for (int n = 0; n < std::min<int>(label_top_k, int(order.size())); ++n) {
    const size_t j = order[order.size() - 1 - size_t(n)];
    TextLabel tl;
    tl.xy = t.proposals[j].p;
    tl.text = "#" + std::to_string(n + 1);
    tl.size = TextSize::small;
    tl.anchor = Anchor::left;
    tl.offset_px = {(6.0f + 9.0f * std::sqrt(t.proposals[j].alpha / std::max(amax, 1e-9f))) * k + 2, 0};
    p.texts.push_back(tl);
  }
  if (t.j_star < 0 || size_t(t.j_star) >= t.proposals.size()) return;
  const auto& js = t.proposals[size_t(t.j_star)];
  CircleGlyph nms;
  nms.c = js.o;
  nms.r = trace_r_nms(t);
  nms.edge = {20, 20, 20, 255};
  nms.line_px = 1.5f;
  nms.dashed = true;
  p.circles.push_back(nms);
  p.markers.push_back(make_marker(js.p, MarkerShape::circle, (24.0f + 4) * k, {0, 0, 0, 0}, {0, 0, 0, 255}, 2.5f, "j*"));
}

std::vector<LegendEntry> proposal_legend(const model::Trace& t, const ColorScale& scale, int label_top_k) {
  std::vector<LegendEntry> L;
  L.push_back({"seed o_j", {60, 60, 60, 255}, LegendSwatch::marker, MarkerShape::cross});
  L.push_back({"centre p_j (size, colour: alpha_j)", scale.color(scale.hi), LegendSwatch::marker});
  L.push_back({"j* (argmax s_j)", {0, 0, 0, 255}, LegendSwatch::ring});
  L.push_back({fmt("NMS radius r_NMS = %g m", trace_r_nms(t)), {20, 20, 20, 255}, LegendSwatch::ring});
  if (t.p_coarse) L.push_back({"p~ = sum alpha_j p_j", {0, 0, 0, 255}, LegendSwatch::marker, MarkerShape::diamond});
  const std::vector<size_t> order = ascending(t.proposals.size(), [&](size_t j) { return t.proposals[j].alpha; });
  for (int n = 0; n < std::min<int>(label_top_k, int(order.size())); ++n) {
    const auto& pr = t.proposals[order[order.size() - 1 - size_t(n)]];
    L.push_back({fmt("#%.0f: alpha = %.3f", n + 1, pr.alpha) + fmt(", %.0f members", pr.members), scale.color(pr.alpha),
                 LegendSwatch::marker});
  }
  return L;
}

void add_coarse(Panel& p, const model::Trace& t, bool labelled, const LayerStyle& st) {
  if (!t.p_coarse) return;
  p.markers.push_back(make_marker(*t.p_coarse, MarkerShape::diamond,
                                  labelled ? std::max(10.0f, 14.0f * st.k) : std::max(12.0f, 16.0f * st.k),
                                  {255, 255, 255, 255}, {0, 0, 0, 255}, labelled ? 1.5f : 2.0f, labelled ? "p~" : ""));
}

Vec2 n_ref_centre(const model::Trace& t) {
  if (t.j_star >= 0 && size_t(t.j_star) < t.proposals.size()) return t.proposals[size_t(t.j_star)].p;
  return t.p_coarse ? *t.p_coarse : Vec2{0, 0};
}

void add_n_ref_circle(Panel& p, const model::Trace& t) {
  if (t.j_star < 0 && !t.p_coarse) return;
  CircleGlyph agg;
  agg.c = n_ref_centre(t);
  agg.r = trace_r_agg(t);
  agg.edge = {20, 20, 20, 255};
  agg.line_px = 1.5f;
  agg.dashed = true;
  p.circles.push_back(agg);
}

void add_beta_tokens(Panel& p, const model::Trace& t, const ColorScale& scale, int mask_top_k, const LayerStyle& st) {
  const float k = st.k;
  const float bmax = beta_range(t).hi;
  // Tokens outside N_ref in grey, N_ref coloured by beta_i (highest last, on top).
  PointLayer other;
  other.name = "tokens";
  other.uniform_color = {120, 120, 120, 200};
  other.size_px = std::max(3.0f, 4.0f * k);
  std::vector<char> in_ref(t.token_c.size(), 0);
  for (int i : t.beta_index)
    if (i >= 0 && size_t(i) < in_ref.size()) in_ref[size_t(i)] = 1;
  for (size_t i = 0; i < t.token_c.size(); ++i)
    if (!in_ref[i]) other.xy.push_back(t.token_c[i]);
  p.points.push_back(std::move(other));
  PointLayer L;
  L.name = "beta_i";
  L.scale = scale;
  const float cut = kth_largest(t.beta, mask_top_k);
  for (size_t n : ascending(t.beta.size(), [&](size_t n) { return t.beta[n]; })) {
    const int i = n < t.beta_index.size() ? t.beta_index[n] : -1;
    if (i < 0 || size_t(i) >= t.token_c.size()) continue;
    L.xy.push_back(t.token_c[size_t(i)]);
    L.color.push_back(t.beta[n] >= cut ? scale.color(t.beta[n]) : with_alpha(kMaskGrey, 220));
    L.size.push_back((7.0f + 9.0f * std::sqrt(t.beta[n] / bmax)) * k);
  }
  p.points.push_back(std::move(L));
  if (st.colorbar) p.colorbars.push_back(point_colorbar(PointColoring::beta, scale));
}

std::vector<LegendEntry> n_ref_legend(const model::Trace& t, const ColorScale& scale) {
  std::vector<LegendEntry> L;
  L.push_back({"N_ref token (size, colour: beta_i)", scale.color(scale.hi), LegendSwatch::point});
  L.push_back({"other point token", {120, 120, 120, 255}, LegendSwatch::point});
  L.push_back({fmt("r_agg = %g m around p_j*", trace_r_agg(t)), {20, 20, 20, 255}, LegendSwatch::ring});
  if (t.p_coarse) L.push_back({"p~ (coarse)", {0, 0, 0, 255}, LegendSwatch::marker, MarkerShape::diamond});
  return L;
}

std::optional<Vec2> hop_position(const model::Trace& t, size_t k) {
  if (k >= t.hops.size()) return std::nullopt;
  const model::TraceHop& h = t.hops[k];
  if (h.p_hat) return *h.p_hat;
  if (h.j_star >= 0 && size_t(h.j_star) < t.proposals.size()) return t.proposals[size_t(h.j_star)].p;
  return std::nullopt;
}

void add_hops(Panel& p, const model::Trace& t, const LayerStyle& st) {
  if (t.hops.empty()) return;
  Polyline path;
  path.color = {40, 40, 40, 220};
  path.line_px = 2;
  path.dashed = true;
  for (size_t k = 0; k < t.hops.size(); ++k) {
    const auto at = hop_position(t, k);
    if (!at) continue;
    path.pts.push_back(*at);
    // The role is the colour (that of the role's box); the label stays short beside the box's.
    p.markers.push_back(make_marker(*at, MarkerShape::triangle_up, std::max(11.0f, 15.0f * st.k),
                                    with_alpha(role_color(t.hops[k].role), 230), {0, 0, 0, 255}, 1.5f,
                                    "hop " + std::to_string(k + 1)));
  }
  if (t.pred_xy && !path.pts.empty()) path.pts.push_back(*t.pred_xy);
  if (path.pts.size() >= 2) p.polylines.push_back(path);
  if (st.legend)
    p.legend.push_back({"hop k (role colour)", {0, 0, 0, 255}, LegendSwatch::marker, MarkerShape::triangle_up});
}

}  // namespace viz
