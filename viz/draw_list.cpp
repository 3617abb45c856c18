// Panel geometry with ImDrawList: boxes with heading ticks, rings, arrows, markers, text
// with translucent backgrounds, metre axes, scale bar, legend and colour bars.
#include "viz/draw_list.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "viz/figure_style.h"
#include "viz/label_placement.h"
#include "viz/fonts.h"

namespace viz {
namespace {

ImU32 col(Rgba c) { return IM_COL32(c.r, c.g, c.b, c.a); }
ImVec2 iv(Vec2 p) { return ImVec2(p[0], p[1]); }

// Screen coordinates farther than this from the origin lie beyond any framebuffer. Geometry is
// clipped to it before ImGui sees it: ImGui converts clip coordinates to int, and a dash or
// tessellation loop grows with the length it is given.
constexpr float kFar = 1e5f;
constexpr int kMaxDashes = 4096;  // per segment; longer dashes beyond that

bool finite(ImVec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }
bool near(ImVec2 p) { return finite(p) && std::fabs(p.x) <= kFar && std::fabs(p.y) <= kFar; }

// Clips a-b to the square |x|, |y| <= kFar (Liang-Barsky, in double so that huge finite
// coordinates do not overflow); false when nothing of it is left or it is not finite.
bool clip_segment(ImVec2& a, ImVec2& b) {
  if (!finite(a) || !finite(b)) return false;
  const double ax = a.x, ay = a.y, dx = double(b.x) - ax, dy = double(b.y) - ay;
  double t0 = 0, t1 = 1;
  auto edge = [&](double p, double q) {  // keep t with p * t <= q
    if (p == 0) return q >= 0;
    const double r = q / p;
    if (p < 0) t0 = std::max(t0, r);
    else t1 = std::min(t1, r);
    return t0 <= t1;
  };
  if (!edge(-dx, ax + kFar) || !edge(dx, kFar - ax) || !edge(-dy, ay + kFar) || !edge(dy, kFar - ay)) return false;
  a = ImVec2(float(ax + t0 * dx), float(ay + t0 * dy));
  b = ImVec2(float(ax + t1 * dx), float(ay + t1 * dy));
  return true;
}

void line(ImDrawList& dl, ImVec2 a, ImVec2 b, ImU32 c, float th) {
  if (clip_segment(a, b)) dl.AddLine(a, b, c, th);
}

void dashed_line(ImDrawList& dl, ImVec2 a, ImVec2 b, ImU32 c, float th, float dash) {
  if (!clip_segment(a, b)) return;
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float len = std::sqrt(dx * dx + dy * dy);
  if (len < 1e-3f) return;
  dash = std::max(dash, len / (2.0f * kMaxDashes));
  const float ux = dx / len, uy = dy / len;
  const int n = int(std::ceil(len / (2 * dash)));
  for (int k = 0; k < n; ++k) {
    const float s = 2 * dash * k, e = std::min(len, s + dash);
    dl.AddLine(ImVec2(a.x + ux * s, a.y + uy * s), ImVec2(a.x + ux * e, a.y + uy * e), c, th);
  }
}

void polyline(ImDrawList& dl, const std::vector<ImVec2>& pts, bool closed, ImU32 c, float th, bool dashed) {
  if (pts.size() < 2) return;
  const bool all_near = std::all_of(pts.begin(), pts.end(), near);
  if (!dashed && all_near) {
    dl.AddPolyline(pts.data(), int(pts.size()), c, closed ? ImDrawFlags_Closed : ImDrawFlags_None, th);
    return;
  }
  const size_t n = closed ? pts.size() : pts.size() - 1;
  for (size_t i = 0; i < n; ++i) {
    const ImVec2 a = pts[i], b = pts[(i + 1) % pts.size()];
    if (dashed) dashed_line(dl, a, b, c, th, std::max(4.0f, th * 3));
    else line(dl, a, b, c, th);
  }
}

// Text at `pos` placed by `anchor`, optionally over a translucent box. Returns its rect.
ImVec4 text_at(ImDrawList& dl, const FontSet& fonts, float px, ImVec2 pos, Anchor anchor, const std::string& s,
               Rgba c, bool background, float wrap = 0) {
  if (!near(pos) || !(px > 0 && px < 1000)) return ImVec4(0, 0, 0, 0);  // off any framebuffer: nothing drawn
  ImFont* f = fonts.font(px);
  const ImVec2 sz = f->CalcTextSizeA(px, FLT_MAX, wrap, s.c_str(), s.c_str() + s.size());
  float fx = 0, fy = 0;
  anchor_fraction(anchor, fx, fy);
  const ImVec2 p(std::round(pos.x - fx * sz.x), std::round(pos.y - fy * sz.y));
  if (background) {
    const float pad = std::max(2.0f, px * 0.18f);
    dl.AddRectFilled(ImVec2(p.x - pad, p.y - pad * 0.5f), ImVec2(p.x + sz.x + pad, p.y + sz.y + pad * 0.5f),
                     IM_COL32(255, 255, 255, 215), pad);
  }
  dl.AddText(f, px, p, col(c), s.c_str(), s.c_str() + s.size(), wrap);
  return ImVec4(p.x, p.y, p.x + sz.x, p.y + sz.y);
}

void marker_shape(ImDrawList& dl, ImVec2 c, MarkerShape shape, float size, float yaw, ImU32 fill, ImU32 edge,
                  float edge_px) {
  if (!near(c) || !(size > 0 && size < 1e4f) || !std::isfinite(yaw)) return;
  const float r = size * 0.5f;
  // Screen y is down: a world angle yaw points to (cos, -sin).
  const float ca = std::cos(yaw), sa = -std::sin(yaw);
  auto rot = [&](float fx, float fy) {  // fx along the heading, fy to its left
    return ImVec2(c.x + ca * fx + sa * fy, c.y + sa * fx - ca * fy);
  };
  switch (shape) {
    case MarkerShape::circle:
      dl.AddCircleFilled(c, r, fill);
      if (edge_px > 0) dl.AddCircle(c, r, edge, 0, edge_px);
      break;
    case MarkerShape::square: {
      const ImVec2 a(c.x - r * 0.85f, c.y - r * 0.85f), b(c.x + r * 0.85f, c.y + r * 0.85f);
      dl.AddRectFilled(a, b, fill);
      if (edge_px > 0) dl.AddRect(a, b, edge, 0, 0, edge_px);
      break;
    }
    case MarkerShape::diamond: {
      const ImVec2 q[4] = {ImVec2(c.x, c.y - r), ImVec2(c.x + r, c.y), ImVec2(c.x, c.y + r), ImVec2(c.x - r, c.y)};
      dl.AddConvexPolyFilled(q, 4, fill);
      if (edge_px > 0) dl.AddPolyline(q, 4, edge, ImDrawFlags_Closed, edge_px);
      break;
    }
    case MarkerShape::triangle_up: {
      const ImVec2 q[3] = {rot(r, 0), rot(-r * 0.7f, r * 0.8f), rot(-r * 0.7f, -r * 0.8f)};
      dl.AddConvexPolyFilled(q, 3, fill);
      if (edge_px > 0) dl.AddPolyline(q, 3, edge, ImDrawFlags_Closed, edge_px);
      break;
    }
    case MarkerShape::ego: {  // the sensor vehicle: a body with an arrow nose along the heading
      const ImVec2 body[5] = {rot(r, 0), rot(r * 0.35f, r * 0.55f), rot(-r, r * 0.55f), rot(-r, -r * 0.55f),
                              rot(r * 0.35f, -r * 0.55f)};
      dl.AddConvexPolyFilled(body, 5, fill);
      if (edge_px > 0) dl.AddPolyline(body, 5, edge, ImDrawFlags_Closed, edge_px);
      break;
    }
    case MarkerShape::cross:
    case MarkerShape::plus: {
      const float a = shape == MarkerShape::cross ? 0.7071f : 1.0f;
      const float d = r * a, th = std::max(2.0f, size * 0.18f);
      const ImVec2 p0 = shape == MarkerShape::cross ? ImVec2(c.x - d, c.y - d) : ImVec2(c.x - r, c.y);
      const ImVec2 p1 = shape == MarkerShape::cross ? ImVec2(c.x + d, c.y + d) : ImVec2(c.x + r, c.y);
      const ImVec2 p2 = shape == MarkerShape::cross ? ImVec2(c.x - d, c.y + d) : ImVec2(c.x, c.y - r);
      const ImVec2 p3 = shape == MarkerShape::cross ? ImVec2(c.x + d, c.y - d) : ImVec2(c.x, c.y + r);
      if (edge_px > 0) {
        dl.AddLine(p0, p1, edge, th + 2 * edge_px);
        dl.AddLine(p2, p3, edge, th + 2 * edge_px);
      }
      dl.AddLine(p0, p1, fill, th);
      dl.AddLine(p2, p3, fill, th);
      break;
    }
    case MarkerShape::star: {
      ImVec2 q[10];
      for (int k = 0; k < 10; ++k) {
        const float rr = (k % 2 == 0) ? r : r * 0.45f;
        const float a = -1.5707963f + k * 0.6283185f;
        q[k] = ImVec2(c.x + rr * std::cos(a), c.y + rr * std::sin(a));
      }
      for (int k = 0; k < 10; ++k) dl.AddTriangleFilled(c, q[k], q[(k + 1) % 10], fill);
      if (edge_px > 0) dl.AddPolyline(q, 10, edge, ImDrawFlags_Closed, edge_px);
      break;
    }
  }
}

void arrow(ImDrawList& dl, ImVec2 a, ImVec2 b, ImU32 c, float th, float head) {
  if (!near(a) || !near(b)) {  // a tip off the framebuffer: the visible part of the shaft only
    line(dl, a, b, c, th);
    return;
  }
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float len = std::sqrt(dx * dx + dy * dy);
  if (len < 1) return;
  const float ux = dx / len, uy = dy / len;
  const float hl = std::min(head, len * 0.6f), hw = hl * 0.45f;
  const ImVec2 base(b.x - ux * hl, b.y - uy * hl);
  const ImVec2 l(base.x - uy * hw, base.y + ux * hw), r(base.x + uy * hw, base.y - ux * hw);
  // White outline first so the arrow reads over points of any colour.
  dl.AddLine(a, ImVec2(base.x + ux, base.y + uy), IM_COL32(255, 255, 255, 230), th + 3);
  const ImVec2 tri[3] = {b, l, r};
  dl.AddPolyline(tri, 3, IM_COL32(255, 255, 255, 230), ImDrawFlags_Closed, 3);
  dl.AddLine(a, ImVec2(base.x + ux, base.y + uy), c, th);
  dl.AddTriangleFilled(b, l, r, c);
}

// What painting one panel needs: its two draw lists (under and over the points), the panel,
// its layout and text sizes.
struct PanelPaint {
  ImDrawList& U;
  ImDrawList& O;
  const Panel& p;
  const PanelLayout& L;
  const FontSet& fonts;
  TextPixels tp;
  float m;        // the margin, from the text size
  ImVec2 pa, pb;  // the plot's corners
  ImVec2 px(Vec2 w) const { return iv(L.to_px(w)); }
};

// The grid under the vector layers, ticks and axis labels.
void paint_grid(const PanelPaint& pp) {
  auto& [U, O, p, L, fonts, tp, m, pa, pb] = pp;
  auto px = [&](Vec2 w) { return pp.px(w); };
  // The panel and plot backgrounds are cleared by the renderer (a full-area quad costs
  // llvmpipe ~10 ms of fragment work).
  const float x_lo = L.view.center[0] - L.view.half_w, x_hi = L.view.center[0] + L.view.half_w;
  const float y_lo = L.view.center[1] - L.view.half_h, y_hi = L.view.center[1] + L.view.half_h;
  const float step = nice_step(std::min(x_hi - x_lo, y_hi - y_lo), 6);
  // Grid lines by integer index, at most kMaxTicks per axis: a float loop stalls once x + step
  // rounds back to x, and a non-finite view has no ticks at all.
  constexpr double kMaxTicks = 200;
  auto tick_range = [&](float lo, float hi, long& k0, long& k1) {
    const double a = std::ceil(double(lo) / step), b = std::floor((double(hi) + 1e-4) / step);
    if (!std::isfinite(a) || !std::isfinite(b) || b - a > kMaxTicks) return false;
    k0 = long(a), k1 = long(b);
    return true;
  };
  long kx0 = 0, kx1 = -1, ky0 = 0, ky1 = -1;
  if (p.axes && step > 0 && std::isfinite(step) && tick_range(x_lo, x_hi, kx0, kx1) && tick_range(y_lo, y_hi, ky0, ky1)) {
    const std::string xlab = "x (m)";
    const float xlab_w = fonts.text_width(xlab, tp.small);
    for (long k = kx0; k <= kx1; ++k) {
      const float x = float(k * double(step));
      const float sx = std::round(px({x, 0})[0]) + 0.5f;
      U.AddLine(ImVec2(sx, pa.y), ImVec2(sx, pb.y), col(kGrid), 1);
      O.AddLine(ImVec2(sx, pb.y), ImVec2(sx, pb.y + m * 0.35f), col(kMuted), 1);
      if (sx > pb.x - xlab_w - tp.small * 2.2f) continue;  // room for "x (m)"
      text_at(O, fonts, tp.small, ImVec2(sx, pb.y + m * 0.35f), Anchor::top, fmt_tick(x, step), kMuted, false);
    }
    for (long k = ky0; k <= ky1; ++k) {
      const float y = float(k * double(step));
      const float sy = std::round(px({0, y})[1]) + 0.5f;
      U.AddLine(ImVec2(pa.x, sy), ImVec2(pb.x, sy), col(kGrid), 1);
      O.AddLine(ImVec2(pa.x - m * 0.35f, sy), ImVec2(pa.x, sy), col(kMuted), 1);
      if (sy < pa.y + tp.small * 0.6f || sy > pb.y - tp.small * 0.6f) continue;
      text_at(O, fonts, tp.small, ImVec2(pa.x - m * 0.45f, sy), Anchor::right, fmt_tick(y, step), kMuted, false);
    }
    text_at(O, fonts, tp.small, ImVec2(pb.x, pb.y + m * 0.35f), Anchor::top_right, xlab, kInk, false);
    text_at(O, fonts, tp.small, ImVec2(L.panel.x + m, pa.y - 2), Anchor::bottom_left, "y (m)", kInk, false);
  }
}

// The world-coordinate glyphs (clipped to the plot by the caller), then every label.
void paint_world(const PanelPaint& pp) {
  auto& [U, O, p, L, fonts, tp, m, pa, pb] = pp;
  auto px = [&](Vec2 w) { return pp.px(w); };
  for (const auto& c : p.circles) {
    ImDrawList& dl = c.under_points ? U : O;
    const ImVec2 cc = px(c.c);
    const float r = c.r * L.px_per_m;
    if (!near(cc) || !(r >= 0 && r < kFar)) continue;
    if (c.fill.a > 0) dl.AddCircleFilled(cc, r, col(c.fill), 0);
    if (c.dashed) {
      const int n = std::clamp(int(r * 0.5f), 24, 256);
      std::vector<ImVec2> pts(n);
      for (int k = 0; k < n; ++k)
        pts[k] = ImVec2(cc.x + r * std::cos(6.2831853f * k / n), cc.y + r * std::sin(6.2831853f * k / n));
      for (int k = 0; k < n; k += 2) dl.AddLine(pts[k], pts[(k + 1) % n], col(c.edge), c.line_px);
    } else if (c.line_px > 0) {
      dl.AddCircle(cc, r, col(c.edge), 0, c.line_px);
    }
    if (!c.label.empty())
      text_at(dl, fonts, tp.small, ImVec2(cc.x, cc.y - r - 1), Anchor::bottom, c.label, with_alpha(c.edge, 255), true);
  }
  for (const auto& pl : p.polylines) {
    std::vector<ImVec2> pts;
    for (const auto& q : pl.pts) pts.push_back(px(q));
    polyline(O, pts, pl.closed, col(pl.color), pl.line_px, pl.dashed);
  }
  for (const auto& b : p.boxes) {
    std::vector<ImVec2> q;
    for (const Vec2& c : box_corners(b)) q.push_back(px(c));
    // Tiny boxes (pedestrians at 54 m) stay visible: at least a few pixels wide.
    if (b.fill.a > 0 && std::all_of(q.begin(), q.end(), near)) O.AddConvexPolyFilled(q.data(), 4, col(b.fill));
    if (b.halo) polyline(O, q, true, col(kHalo), b.line_px + 2, false);
    polyline(O, q, true, col(b.edge), b.line_px, b.dashed);
    if (b.heading_tick) {
      const ImVec2 c0 = px(b.c), c1 = px(box_front(b));
      if (b.halo) line(O, c0, c1, col(kHalo), b.line_px + 2);
      line(O, c0, c1, col(b.edge), b.line_px);
    }
  }
  for (const auto& a : p.arrows) arrow(O, px(a.from), px(a.to), col(a.color), a.line_px, a.head_px);
  for (const auto& mk : p.markers)
    marker_shape(O, px(mk.xy), mk.shape, mk.size_px, mk.yaw, col(mk.fill), col(mk.edge), mk.edge_px);
  // Every label after every glyph, where place_labels() put it (no label on another's).
  for (const PlacedLabel& l : place_labels(p, L, tp, fonts)) {
    const LabelLook look = label_look(p, l);
    text_at(O, fonts, l.px, ImVec2(l.rect.x, l.rect.y), Anchor::top_left, *look.text, look.color, look.background);
  }
}

// A scale bar of a round length in the plot's lower left corner.
void paint_scale_bar(const PanelPaint& pp) {
  auto& [U, O, p, L, fonts, tp, m, pa, pb] = pp;
  const float len_m = nice_step(2 * L.view.half_w, 5), len_px = len_m * L.px_per_m;
  if (p.scale_bar && std::isfinite(len_px) && len_px > 0 && len_px < L.plot.w) {
    const ImVec2 a(pa.x + m * 1.5f, pb.y - m * 1.5f);
    char buf[32];
    std::snprintf(buf, sizeof buf, len_m >= 1 ? "%.0f m" : "%.1f m", len_m);
    const float th = tp.small;
    O.AddRectFilled(ImVec2(a.x - m * 0.6f, a.y - th - m * 1.1f), ImVec2(a.x + len_px + m * 0.6f, a.y + m * 0.7f),
                    IM_COL32(255, 255, 255, 215), 3);
    O.AddRectFilled(ImVec2(a.x, a.y - 4), ImVec2(a.x + len_px, a.y), col(kInk));
    O.AddLine(ImVec2(a.x, a.y - 9), ImVec2(a.x, a.y), col(kInk), 1.5f);
    O.AddLine(ImVec2(a.x + len_px, a.y - 9), ImVec2(a.x + len_px, a.y), col(kInk), 1.5f);
    text_at(O, fonts, tp.small, ImVec2(a.x + len_px * 0.5f, a.y - 8), Anchor::bottom, buf, kInk, false);
  }
}

// The title and subtitle band.
void paint_title(const PanelPaint& pp) {
  auto& [U, O, p, L, fonts, tp, m, pa, pb] = pp;
  float ty = L.title.y + m;
  const float wrap = L.panel.w - 2 * m;
  if (!p.title.empty()) {
    const ImVec4 r = text_at(O, fonts, tp.large, ImVec2(L.panel.x + m, ty), Anchor::top_left, p.title, kInk, false, wrap);
    ty = r.w + tp.normal * 0.3f;
  }
  if (!p.subtitle.empty())
    text_at(O, fonts, tp.normal, ImVec2(L.panel.x + m, ty), Anchor::top_left, p.subtitle, kMuted, false, wrap);
}

// The legend rows from `y` down; `y` ends below the last row.
void paint_legend(const PanelPaint& pp, float& y) {
  auto& [U, O, p, L, fonts, tp, m, pa, pb] = pp;
  const float sx = L.side.x, sw = L.side.w;
  const float row = std::round(tp.small * 1.55f), sz = std::round(tp.small * 1.1f);
  for (const auto& e : p.legend) {
    const ImVec2 c(sx + sz * 0.75f, y + row * 0.5f);
    switch (e.swatch) {
      case LegendSwatch::box:
        O.AddRectFilled(ImVec2(c.x - sz * 0.6f, c.y - sz * 0.42f), ImVec2(c.x + sz * 0.6f, c.y + sz * 0.42f),
                        col(with_alpha(e.color, 60)));
        O.AddRect(ImVec2(c.x - sz * 0.6f, c.y - sz * 0.42f), ImVec2(c.x + sz * 0.6f, c.y + sz * 0.42f), col(e.color),
                  0, 0, 2.5f);
        break;
      case LegendSwatch::point: O.AddCircleFilled(c, sz * 0.3f, col(e.color)); break;
      case LegendSwatch::line: O.AddLine(ImVec2(c.x - sz * 0.7f, c.y), ImVec2(c.x + sz * 0.7f, c.y), col(e.color), 3); break;
      case LegendSwatch::ring: O.AddCircle(c, sz * 0.45f, col(e.color), 0, 2); break;
      case LegendSwatch::marker:
        marker_shape(O, c, e.shape, sz * 1.05f, 1.5707963f, col(e.color), IM_COL32(255, 255, 255, 255), 1);
        break;
    }
    text_at(O, fonts, tp.small, ImVec2(sx + sz * 1.8f, c.y), Anchor::left, e.label, kInk, false, sw - sz * 1.8f);
    y += std::max(row, fonts.text_height(e.label, tp.small, sw - sz * 1.8f) + tp.small * 0.45f);
  }
}

// The colour bars with their ticks, from `y` to the bottom of the side column.
void paint_colorbars(const PanelPaint& pp, float y) {
  auto& [U, O, p, L, fonts, tp, m, pa, pb] = pp;
  const float sx = L.side.x, sw = L.side.w;
  const float bars_h = L.side.y + L.side.h - y;
  const int nbars = int(p.colorbars.size());
  for (int i = 0; i < nbars; ++i) {
    const Colorbar& cb = p.colorbars[i];
    const ImVec4 lr = text_at(O, fonts, tp.small, ImVec2(sx, y), Anchor::top_left, cb.label, kInk, false, sw);
    y = lr.w + tp.small * 0.6f;
    const float h = std::min(L.plot.h * 0.42f, bars_h / float(nbars) - (lr.w - lr.y) - tp.small * 2.2f);
    if (h < tp.small * 3) break;
    const float bw = std::round(tp.normal * 0.95f);
    const int seg = 64;
    for (int k = 0; k < seg; ++k) {  // top = hi
      const float t0 = 1 - float(k) / seg, t1 = 1 - float(k + 1) / seg;
      const ImU32 c0 = col(colormap_color(cb.scale.cmap, t0)), c1 = col(colormap_color(cb.scale.cmap, t1));
      O.AddRectFilledMultiColor(ImVec2(sx, y + h * k / seg), ImVec2(sx + bw, y + h * (k + 1) / seg + 0.5f), c0, c0, c1, c1);
    }
    O.AddRect(ImVec2(sx - 0.5f, y - 0.5f), ImVec2(sx + bw + 0.5f, y + h + 0.5f), col(kMuted), 0, 0, 1);
    const float lo = cb.scale.lo, hi = cb.scale.hi;
    const float tstep = nice_step(std::fabs(hi - lo), 4);
    const double k0 = std::ceil(double(lo) / tstep - 1e-4), k1 = std::floor(double(hi) / tstep + 1e-3);
    if (hi > lo && tstep > 0 && std::isfinite(k0) && std::isfinite(k1) && k1 - k0 <= 50) {
      for (long k = long(k0); k <= long(k1); ++k) {
        const float v = float(k * double(tstep));
        const float ty2 = y + h * (1 - (v - lo) / (hi - lo));
        O.AddLine(ImVec2(sx + bw, ty2), ImVec2(sx + bw + 4, ty2), col(kMuted), 1);
        text_at(O, fonts, tp.small, ImVec2(sx + bw + 6, ty2), Anchor::left, fmt_tick(v, tstep), kInk, false);
      }
    }
    y += h + tp.small * 1.6f;
  }
}

}  // namespace

PanelPainter::PanelPainter() : shared_(new ImDrawListSharedData) {
  under_.reset(new ImDrawList(shared_.get()));
  over_.reset(new ImDrawList(shared_.get()));
}

PanelPainter::~PanelPainter() = default;

ImDrawList& PanelPainter::under() { return *under_; }
ImDrawList& PanelPainter::over() { return *over_; }

void PanelPainter::begin(const FontSet& fonts, int fb_w, int fb_h) {
  ImFontAtlas* atlas = fonts.atlas();
  shared_->TexUvWhitePixel = atlas->TexUvWhitePixel;
  shared_->TexUvLines = atlas->TexUvLines;
  shared_->Font = atlas->Fonts[0];
  shared_->FontSize = atlas->Fonts[0]->FontSize;
  shared_->CurveTessellationTol = 1.25f;
  shared_->SetCircleTessellationMaxError(0.30f);
  shared_->InitialFlags = ImDrawListFlags_AntiAliasedLines | ImDrawListFlags_AntiAliasedLinesUseTex |
                          ImDrawListFlags_AntiAliasedFill | ImDrawListFlags_AllowVtxOffset;
  shared_->ClipRectFullscreen = ImVec4(0, 0, float(fb_w), float(fb_h));
  for (ImDrawList* dl : {under_.get(), over_.get()}) {
    dl->_ResetForNewFrame();
    dl->PushClipRectFullScreen();
    dl->PushTextureID(atlas->TexID);
  }
}

void PanelPainter::paint_sheet_title(const std::string& title, const PixelRect& band, const FontSet& fonts) {
  const TextPixels tp = text_pixels_for(band.w, band.w);
  const float px = tp.large * 1.15f;
  text_at(*over_, fonts, px, ImVec2(band.x + band.w * 0.5f, band.y + tp.normal * 0.5f), Anchor::top, title, kInk,
          false, band.w - 2 * tp.normal);
}

void PanelPainter::paint_panel(const Panel& p, const PanelLayout& L, const FontSet& fonts) {
  const TextPixels tp = text_pixels_for(L.panel.w, L.panel.h);
  const PanelPaint c{*under_, *over_, p, L, fonts, tp, std::round(tp.normal * 0.6f),
                     ImVec2(L.plot.x, L.plot.y), ImVec2(L.plot.x + L.plot.w, L.plot.y + L.plot.h)};
  paint_grid(c);
  // Everything in world coordinates is clipped to the plot.
  c.U.PushClipRect(c.pa, c.pb, true);
  c.O.PushClipRect(c.pa, c.pb, true);
  paint_world(c);
  paint_scale_bar(c);
  c.U.PopClipRect();
  c.O.PopClipRect();
  c.O.AddRect(ImVec2(c.pa.x - 0.5f, c.pa.y - 0.5f), ImVec2(c.pb.x + 0.5f, c.pb.y + 0.5f), col(kMuted), 0, 0, 1);
  paint_title(c);

  // Legend, then colour bars, in the side column.
  if (L.side.w <= 0) return;
  float y = L.side.y;
  c.O.PushClipRect(ImVec2(L.side.x - 1, L.panel.y), ImVec2(L.panel.x + L.panel.w, L.panel.y + L.panel.h), true);
  paint_legend(c, y);
  if (!p.legend.empty()) y += std::round(tp.small * 1.55f) * 0.6f;
  paint_colorbars(c, y);
  c.O.PopClipRect();
}

}  // namespace viz
