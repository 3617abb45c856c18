// The layers of the scan and the QA record: colour ranges, the scan, class and role boxes, range
// rings, the ego, relation arrows, the true centre, the hit rings and the prediction.
#include "viz/bev_layers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <set>

#include "model/analysis/ground.h"
#include "model/analysis/objectness.h"
#include "model/analysis/query_metrics.h"
#include "model/record_index.h"

namespace viz {

namespace {

Vec2 v2(const std::array<double, 2>& a) { return {float(a[0]), float(a[1])}; }

BoxGlyph box_glyph(const model::Box& b) {
  BoxGlyph g;
  g.c = {float(b.x), float(b.y)};
  g.l = float(b.l);
  g.w = float(b.w);
  g.yaw = float(b.yaw);
  return g;
}

// The objectness flags of a scan's points, computed once per scan: a composite draws the layer
// in four panels and the studio in every rebuild of its canvas, and the ground and the clusters
// take tens of milliseconds. One entry, keyed by a hash of the points themselves (so an edited
// scan is computed again); guarded, as figures may be built on any thread.
std::vector<char> object_like_flags(const std::vector<model::LidarPoint>& points) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a over the points' bytes
  const auto* b = reinterpret_cast<const unsigned char*>(points.data());
  for (size_t i = 0, n = points.size() * sizeof(model::LidarPoint); i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  static std::mutex mu;
  static uint64_t cached_hash = 0;
  static size_t cached_size = 0;
  static std::vector<char> cached;
  std::lock_guard<std::mutex> lock(mu);
  if (cached_hash != h || cached_size != points.size() || cached.size() != points.size()) {
    cached = model::object_like_points(points, model::ground_levels(points, /*reach=*/1));
    cached_hash = h;
    cached_size = points.size();
  }
  return cached;  // a copy: another thread's scan may replace the entry afterwards
}

}  // namespace

Marker make_marker(Vec2 xy, MarkerShape shape, float size_px, Rgba fill, Rgba edge, float edge_px, std::string label) {
  Marker m;
  m.xy = xy;
  m.shape = shape;
  m.size_px = size_px;
  m.fill = fill;
  m.edge = edge;
  m.edge_px = edge_px;
  m.label = std::move(label);
  return m;
}

LayerStyle layer_style(const FigureOptions& opt) {
  LayerStyle st;
  st.k = std::max(0.5f, std::min(opt.width, opt.height) / 1024.0f);
  st.legend = opt.layers.legend;
  st.colorbar = opt.layers.colorbar;
  return st;
}

ScalarRange percentile_range(std::vector<float> v, float q_lo, float q_hi) {
  v.erase(std::remove_if(v.begin(), v.end(), [](float x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return {0, 1};
  auto at = [&](float q) {
    const size_t k = std::min(v.size() - 1, size_t(q * float(v.size() - 1) + 0.5f));
    std::nth_element(v.begin(), v.begin() + long(k), v.end());
    return v[k];
  };
  ScalarRange r{at(q_lo), at(q_hi)};
  if (!(r.hi > r.lo)) r.hi = r.lo + 1e-3f;
  return r;
}

float scan_value(const model::LidarPoint& q, PointColoring c) { return c == PointColoring::intensity ? q.intensity : q.z; }

ScalarRange scan_range(const std::vector<model::LidarPoint>& pts, PointColoring c) {
  std::vector<float> v;
  v.reserve(pts.size());
  for (const auto& q : pts) v.push_back(scan_value(q, c));
  return percentile_range(std::move(v), 0.01f, 0.99f);
}

ScalarRange token_score_range(const model::Trace& t) { return percentile_range(t.token_a, 0.0f, 1.0f); }

ScalarRange alpha_range(const model::Trace& t) {
  float amax = 0;
  for (const auto& pr : t.proposals) amax = std::max(amax, pr.alpha);
  return {0, std::max(amax, 1e-6f)};
}

ScalarRange beta_range(const model::Trace& t) {
  float bmax = 0;
  for (float b : t.beta) bmax = std::max(bmax, b);
  return {0, std::max(bmax, 1e-6f)};
}

Colorbar point_colorbar(PointColoring c, const ColorScale& scale) {
  switch (c) {
    case PointColoring::height: return {"point height z (m)", scale};
    case PointColoring::intensity: return {"point intensity", scale};
    case PointColoring::a_i: return {"a_i (proposal score)", scale};
    case PointColoring::beta: return {"beta_i (point attention)", scale};
  }
  return {"", scale};
}

void add_scan_points(Panel& p, const model::Scene& s, PointColoring c, const ColorScale& scale, float size_px,
                     const LayerStyle& st) {
  if (s.points.empty()) return;
  PointLayer L;
  L.name = "scan";
  L.xy.reserve(s.points.size());
  L.color.reserve(s.points.size());
  // Colours once here rather than in every frame the studio redraws.
  for (const auto& q : s.points) {
    L.xy.push_back({q.x, q.y});
    L.color.push_back(scale.color(scan_value(q, c)));
  }
  L.scale = scale;
  L.size_px = size_px > 0 ? size_px : std::max(1.5f, 2.2f * st.k);
  if (st.colorbar) p.colorbars.push_back(point_colorbar(c, scale));
  p.points.push_back(std::move(L));
}

void add_context_points(Panel& p, const model::Scene& s, float size_px, const LayerStyle& st) {
  if (s.points.empty()) return;
  PointLayer L;
  L.name = "scan";
  L.xy.reserve(s.points.size());
  for (const auto& q : s.points) L.xy.push_back({q.x, q.y});
  L.uniform_color = {150, 150, 150, 150};
  L.size_px = size_px > 0 ? size_px : std::max(1.2f, 1.6f * st.k);
  p.points.push_back(std::move(L));
}

void add_object_like_points(Panel& p, const model::Scene& s, float size_px, const LayerStyle& st) {
  if (s.points.empty()) return;
  const std::vector<char> flags = object_like_flags(s.points);
  PointLayer L;
  L.name = "object-like";
  for (size_t k = 0; k < s.points.size(); ++k)
    if (flags[k]) L.xy.push_back({s.points[k].x, s.points[k].y});
  L.uniform_color = kObjectLikeColor;
  L.size_px = size_px > 0 ? size_px : std::max(2.0f, 2.8f * st.k);
  if (st.legend) p.legend.push_back({"object-like (objectness gate)", kObjectLikeColor, LegendSwatch::point});
  p.points.push_back(std::move(L));
}

void add_class_boxes(Panel& p, const model::Scene& s, uint8_t alpha, bool labels, bool legend, const LayerStyle& st) {
  std::set<int> shown;
  for (const auto& b : s.boxes) {
    BoxGlyph g = box_glyph(b);
    g.edge = with_alpha(class_color(b.cls), alpha);
    g.line_px = std::max(1.5f, 2.0f * st.k);
    g.halo = alpha > 200;
    if (labels) g.label = std::string(model::class_name(b.cls));
    p.boxes.push_back(g);
    shown.insert(model::class_index(b.cls));
  }
  if (!legend || !st.legend) return;
  for (int c : shown) {
    if (c < 0) continue;
    const auto cls = static_cast<model::ObjectClass>(c);
    p.legend.push_back({std::string(model::class_name(cls)), class_color(cls), LegendSwatch::box});
  }
  if (shown.count(-1)) p.legend.push_back({"other category", class_color(model::ObjectClass::none), LegendSwatch::box});
}

void add_range_rings(Panel& p, float max_r) {
  const float step = max_r > 60 ? 20.0f : 10.0f;
  for (float r = step; r <= max_r + 1e-3f; r += step) {
    CircleGlyph c;
    c.c = {0, 0};
    c.r = r;
    c.edge = {60, 60, 60, 110};
    c.line_px = 1.0f;
    c.dashed = true;
    c.under_points = true;
    char buf[16];
    std::snprintf(buf, sizeof buf, "%.0f m", r);
    c.label = buf;
    p.circles.push_back(c);
  }
}

void add_ego(Panel& p, const LayerStyle& st) {
  p.markers.push_back(make_marker({0, 0}, MarkerShape::ego, std::max(14.0f, 22.0f * st.k), {20, 20, 20, 255},
                                  {255, 255, 255, 255}, 1.5f));
  if (st.legend) p.legend.push_back({"ego / LiDAR (+y forward)", {20, 20, 20, 255}, LegendSwatch::marker, MarkerShape::ego});
}

Rgba role_color(const std::string& role) {
  if (role == "target") return {0xd5, 0x5e, 0x00, 255};        // vermillion
  if (role == "reference") return {0x00, 0x72, 0xb2, 255};     // blue
  if (role == "intermediate") return {0x00, 0x9e, 0x73, 255};  // bluish green
  if (role == "prediction") return {0xcc, 0x79, 0xa7, 255};    // reddish purple
  return {0, 0, 0, 255};
}

void add_role_boxes(Panel& p, const model::Scene& s, const model::QaRecord& qa, const LayerStyle& st) {
  auto highlight = [&](const std::optional<model::QaObject>& o, const std::string& role) {
    if (!o) return;
    const Rgba c = role_color(role);
    if (const model::Box* b = model::find_box(s, *o)) {
      BoxGlyph g = box_glyph(*b);
      g.edge = c;
      g.fill = with_alpha(c, 50);
      g.line_px = std::max(2.5f, 3.5f * st.k);
      g.label = role + ": " + o->cls;
      p.boxes.push_back(g);
    } else {
      p.markers.push_back(make_marker(v2(o->xy), MarkerShape::square, 12.0f, c, {255, 255, 255, 255}, 1.5f,
                                      role + ": " + o->cls));
    }
    if (st.legend) p.legend.push_back({role + " (" + o->cls + ")", c, LegendSwatch::box});
  };
  highlight(qa.reference, "reference");
  highlight(qa.intermediate, "intermediate");
  highlight(qa.target, "target");
}

void add_target_box(Panel& p, const model::Scene& s, const model::QaRecord* qa, const LayerStyle& st) {
  if (!qa || !qa->target) return;
  const model::Box* b = model::find_box(s, *qa->target);
  if (!b) return;
  BoxGlyph g = box_glyph(*b);
  g.edge = role_color("target");
  g.line_px = std::max(2.0f, 3.0f * st.k);
  g.label = "target: " + qa->target->cls;
  p.boxes.push_back(g);
  if (st.legend) p.legend.push_back({"target box", role_color("target"), LegendSwatch::box});
}

void add_relations(Panel& p, const model::QaRecord& qa, const LayerStyle& st) {
  std::vector<Vec2> chain;
  if (qa.query_xy) chain.push_back(v2(*qa.query_xy));
  else if (qa.reference) chain.push_back(v2(qa.reference->xy));
  if (qa.intermediate) chain.push_back(v2(qa.intermediate->xy));
  if (qa.target && !chain.empty()) chain.push_back(v2(qa.target->xy));
  for (size_t i = 0; i + 1 < chain.size(); ++i) {
    ArrowGlyph a;
    a.from = chain[i];
    a.to = chain[i + 1];
    a.color = {30, 30, 30, 255};
    a.line_px = std::max(2.0f, 3.0f * st.k);
    a.head_px = std::max(10.0f, 16.0f * st.k);
    if (i < qa.relations.size()) a.label = qa.relations[i];
    p.arrows.push_back(a);
  }
  if (qa.query_xy) {
    p.markers.push_back(make_marker(v2(*qa.query_xy), MarkerShape::diamond, std::max(10.0f, 14.0f * st.k),
                                    {30, 30, 30, 255}, {255, 255, 255, 255}, 1.5f, "query point"));
  }
  if (chain.size() >= 2 && st.legend) p.legend.push_back({"relation step", {30, 30, 30, 255}, LegendSwatch::line});
}

void add_truth(Panel& p, const model::QaRecord& qa, const LayerStyle& st) {
  if (!qa.target) return;
  p.markers.push_back(
      make_marker(v2(qa.target->xy), MarkerShape::plus, std::max(10.0f, 14.0f * st.k), {0, 0, 0, 255}, {255, 255, 255, 255}, 1));
  if (st.legend) p.legend.push_back({"true centre", {0, 0, 0, 255}, LegendSwatch::marker, MarkerShape::plus});
}

void add_hit_rings(Panel& p, const model::QaRecord& qa, const LayerStyle& st) {
  if (!qa.target) return;
  std::string radii;
  for (size_t k = 0; k < std::size(model::kHitRadii); ++k) {
    const float r = float(model::kHitRadii[k]);
    CircleGlyph c;
    c.c = v2(qa.target->xy);
    c.r = r;
    c.edge = {40, 40, 40, 200};
    c.line_px = 1.2f;
    c.dashed = k > 0;  // the innermost ring solid, so the three read apart
    p.circles.push_back(c);
    char buf[16];
    std::snprintf(buf, sizeof buf, "%s%g", k ? " / " : "", r);
    radii += buf;
  }
  if (st.legend) p.legend.push_back({radii + " m of the truth", {40, 40, 40, 255}, LegendSwatch::ring});
}

void add_prediction(Panel& p, const model::QaRecord* qa, const model::Trace& t, const LayerStyle& st) {
  if (!t.pred_xy) return;
  p.markers.push_back(make_marker(*t.pred_xy, MarkerShape::star, std::max(14.0f, 20.0f * st.k), role_color("prediction"),
                                  {20, 20, 20, 255}, 1));
  if (qa && qa->target) {
    Polyline l;
    l.pts = {*t.pred_xy, v2(qa->target->xy)};
    l.color = role_color("prediction");
    l.line_px = 1.5f;
    l.dashed = true;
    p.polylines.push_back(l);
  }
  if (st.legend) p.legend.push_back({"prediction p^", role_color("prediction"), LegendSwatch::marker, MarkerShape::star});
}

}  // namespace viz
