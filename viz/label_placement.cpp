#include "viz/label_placement.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "viz/figure_style.h"
#include "viz/fonts.h"

namespace viz {

namespace {

// A text's rectangle when its `anchor` point sits at `pos` (the backends' text_at rule).
PixelRect anchored(const FontSet& fonts, float px, Vec2 pos, Anchor anchor, const std::string& s) {
  const ImVec2 sz = fonts.font(px)->CalcTextSizeA(px, FLT_MAX, 0, s.c_str(), s.c_str() + s.size());
  float fx = 0, fy = 0;
  anchor_fraction(anchor, fx, fy);
  return {std::round(pos[0] - fx * sz.x), std::round(pos[1] - fy * sz.y), sz.x, sz.y};
}

// The rectangle with the backgrounds' padding, which is what must not touch another label.
PixelRect padded(const PixelRect& r, float px) {
  const float pad = std::max(2.0f, px * 0.18f);
  return {r.x - pad, r.y - pad * 0.5f, r.w + 2 * pad, r.h + pad};
}

float overlap_area(const PixelRect& a, const PixelRect& b) {
  const float w = std::min(a.x + a.w, b.x + b.w) - std::max(a.x, b.x);
  const float h = std::min(a.y + a.h, b.y + b.h) - std::max(a.y, b.y);
  return w > 0 && h > 0 ? w * h : 0;
}

// Where a label starts: its rectangle, and the glyph it belongs to (a label may sit beside its
// own marker but not on it).
struct Start {
  PlacedLabel label;
  Vec2 anchor{};        // the pixel the label belongs to (box corner, shaft middle, marker, point)
  int own_marker = -1;
};

std::vector<Start> starting_spots(const Panel& p, const PanelLayout& L, const TextPixels& tp, const FontSet& fonts) {
  std::vector<Start> out;
  for (size_t i = 0; i < p.boxes.size(); ++i) {
    const BoxGlyph& b = p.boxes[i];
    if (b.label.empty()) continue;
    const Vec2 at = box_label_anchor(b, [&](Vec2 w) { return L.to_px(w); });
    out.push_back({{LabelSource::box, int(i), anchored(fonts, tp.small, {at[0] + 3, at[1]}, Anchor::bottom_left, b.label),
                    tp.small},
                   at});
  }
  for (size_t i = 0; i < p.arrows.size(); ++i) {
    const ArrowGlyph& a = p.arrows[i];
    if (a.label.empty()) continue;
    // At the middle of the shaft, pushed off it below (mostly horizontal shafts) or to the left
    // (mostly vertical ones): box labels sit at the top-right of their boxes.
    const Vec2 f = L.to_px(a.from), e = L.to_px(a.to);
    const float dx = e[0] - f[0], dy = e[1] - f[1], len = std::max(1.0f, std::sqrt(dx * dx + dy * dy));
    float nx = -dy / len, ny = dx / len;
    if (std::fabs(dx) > std::fabs(dy) ? ny < 0 : nx > 0) nx = -nx, ny = -ny;
    const Vec2 mid{(f[0] + e[0]) * 0.5f + nx * tp.normal * 0.9f, (f[1] + e[1]) * 0.5f + ny * tp.normal * 0.9f};
    out.push_back({{LabelSource::arrow, int(i), anchored(fonts, tp.normal, mid, Anchor::center, a.label), tp.normal},
                   {(f[0] + e[0]) * 0.5f, (f[1] + e[1]) * 0.5f}});
  }
  for (size_t i = 0; i < p.markers.size(); ++i) {
    const Marker& m = p.markers[i];
    if (m.label.empty()) continue;
    const Vec2 c = L.to_px(m.xy);
    out.push_back({{LabelSource::marker, int(i),
                    anchored(fonts, tp.small, {c[0] + m.size_px * 0.5f + 4, c[1]}, Anchor::left, m.label), tp.small},
                   c, int(i)});
  }
  for (size_t i = 0; i < p.texts.size(); ++i) {
    const TextLabel& t = p.texts[i];
    if (t.text.empty()) continue;
    const Vec2 c = L.to_px(t.xy);
    const float px = tp.of(t.size);
    out.push_back({{LabelSource::text, int(i),
                    anchored(fonts, px, {c[0] + t.offset_px[0], c[1] + t.offset_px[1]}, t.anchor, t.text), px},
                   c});
  }
  return out;
}

}  // namespace

bool rects_overlap(const PixelRect& a, const PixelRect& b) { return overlap_area(a, b) > 0; }

LabelLook label_look(const Panel& p, const PlacedLabel& l) {
  switch (l.source) {
    case LabelSource::box: return {&p.boxes[l.index].label, kInk, true};
    case LabelSource::arrow: return {&p.arrows[l.index].label, p.arrows[l.index].color, true};
    case LabelSource::marker: return {&p.markers[l.index].label, kInk, true};
    case LabelSource::text: break;
  }
  const TextLabel& t = p.texts[l.index];
  return {&t.text, t.color, t.background};
}

std::vector<PlacedLabel> place_labels(const Panel& p, const PanelLayout& L, const TextPixels& tp, const FontSet& fonts) {
  std::vector<PixelRect> taken;  // padded label rectangles placed so far, ring labels, markers
  std::vector<PixelRect> marker_rects(p.markers.size());
  for (size_t i = 0; i < p.markers.size(); ++i) {
    const Vec2 c = L.to_px(p.markers[i].xy);
    const float r = p.markers[i].size_px * 0.5f + 1;
    marker_rects[i] = {c[0] - r, c[1] - r, 2 * r, 2 * r};
  }
  for (const CircleGlyph& c : p.circles) {
    if (c.label.empty()) continue;
    const Vec2 cc = L.to_px(c.c);
    taken.push_back(padded(anchored(fonts, tp.small, {cc[0], cc[1] - c.r * L.px_per_m - 1}, Anchor::bottom, c.label),
                           tp.small));
  }
  const PixelRect& plot = L.plot;
  auto clash = [&](const PixelRect& r, int own_marker) {
    float a = 0;
    for (const PixelRect& t : taken) a += overlap_area(r, t);
    for (size_t i = 0; i < marker_rects.size(); ++i)
      if (int(i) != own_marker) a += overlap_area(r, marker_rects[i]);
    // Past the plot's edge counts as clashing too (the plot clips the text there).
    const float inside = overlap_area(r, plot);
    return a + (r.w * r.h - inside);
  };
  std::vector<PlacedLabel> out;
  for (Start& s : starting_spots(p, L, tp, fonts)) {
    PlacedLabel& lab = s.label;
    const PixelRect start = lab.rect;
    const float step = start.h + std::max(2.0f, lab.px * 0.18f) + 1;
    // A label of something outside the plot is not drawn there anyway: leave it.
    if (!(s.anchor[0] >= plot.x && s.anchor[0] <= plot.x + plot.w && s.anchor[1] >= plot.y &&
          s.anchor[1] <= plot.y + plot.h)) {
      out.push_back(lab);
      continue;
    }
    std::vector<Vec2> moves = {{0, 0}};
    const float flip = -(start.w + (s.own_marker >= 0 ? p.markers[s.own_marker].size_px + 8 : 6));
    for (int k = 1; k <= 3; ++k)
      for (Vec2 m : {Vec2{0, -k * step}, Vec2{0, k * step}, Vec2{flip, 0}, Vec2{flip, -k * step}, Vec2{flip, k * step}})
        moves.push_back(m);
    PixelRect best = start;
    float best_clash = FLT_MAX;
    for (const Vec2& m : moves) {
      PixelRect r{start.x + m[0], start.y + m[1], start.w, start.h};
      // Slid inside the plot where it would reach past an edge (and still fits).
      if (r.w <= plot.w) r.x = std::clamp(r.x, plot.x + 2, plot.x + plot.w - r.w - 2);
      if (r.h <= plot.h) r.y = std::clamp(r.y, plot.y + 2, plot.y + plot.h - r.h - 2);
      r.x = std::round(r.x);
      r.y = std::round(r.y);
      const float c = clash(padded(r, lab.px), s.own_marker);
      if (c < best_clash - 0.5f) {
        best = r;
        best_clash = c;
        if (c <= 0) break;
      }
    }
    lab.rect = best;
    lab.moved = best.x != start.x || best.y != start.y;
    taken.push_back(padded(best, lab.px));
    out.push_back(lab);
  }
  return out;
}

}  // namespace viz
