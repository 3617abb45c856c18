// The vector painter: walks a figure's layout (figure_layout.h, text measured with the same
// DejaVu Sans metrics as the PNG) and draws each panel in the GL renderer's order (background,
// plot, small points, grid and rings under the points, large points, then the vector layers,
// labels, title band, legend and colour bars) onto an SVG or PDF canvas.
#include "viz/vector_export.h"

#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "model/json_util.h"
#include "model/output_file.h"
#include "viz/colormap.h"
#include "viz/figure_style.h"
#include "viz/label_placement.h"
#include "viz/fonts.h"
#include "viz/vector_canvas.h"

namespace viz {

namespace {

constexpr Rgba kWhiteBox{255, 255, 255, 215};
constexpr float kSplatMax = 3.0f;  // points up to this size are square splats in the PNG

Stroke line(Rgba c, float w, float dash = 0) { return {c, w, dash}; }
const Stroke kNoStroke{{0, 0, 0, 0}, 0, 0};
constexpr Rgba kNoFill{0, 0, 0, 0};

// ImGui (stb_truetype) sizes a font by ascent - descent; SVG and cairo by the em square. The
// ratio em / (ascent - descent) from the TTF's head and hhea tables; 1 when they cannot be read.
float em_per_pixel_height(const std::string& ttf_path) {
  std::ifstream in(ttf_path, std::ios::binary);
  const std::string f((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto u16 = [&](size_t o) { return o + 2 <= f.size() ? unsigned(uint8_t(f[o])) << 8 | uint8_t(f[o + 1]) : 0u; };
  auto u32 = [&](size_t o) { return size_t(u16(o)) << 16 | u16(o + 2); };
  size_t head = 0, hhea = 0;
  for (unsigned i = 0, n = u16(4); i < n; ++i) {
    const size_t r = 12 + 16 * size_t(i);
    if (r + 16 > f.size()) break;
    const std::string tag = f.substr(r, 4);
    if (tag == "head") head = u32(r + 8);
    if (tag == "hhea") hhea = u32(r + 8);
  }
  const int units = int(u16(head + 18)), ascent = int16_t(u16(hhea + 4)), descent = int16_t(u16(hhea + 6));
  if (!head || !hhea || units <= 0 || ascent - descent <= 0) return 1.0f;
  return float(units) / float(ascent - descent);
}

class Painter {
 public:
  Painter(VectorCanvas& c, const FontSet& fonts) : c_(c), fonts_(fonts), em_(em_per_pixel_height(fonts.path())) {}

  // Text placed by `anchor` at `pos`, wrapped like ImGui wraps it; returns its rect.
  PixelRect text_at(float px, Vec2 pos, Anchor anchor, const std::string& s, Rgba color, bool background,
                    float wrap = 0) {
    ImFont* f = fonts_.font(px);
    const ImVec2 sz = f->CalcTextSizeA(px, FLT_MAX, wrap, s.c_str(), s.c_str() + s.size());
    float fx = 0, fy = 0;
    anchor_fraction(anchor, fx, fy);
    const float x = std::round(pos[0] - fx * sz.x), y = std::round(pos[1] - fy * sz.y);
    if (background) {
      const float pad = std::max(2.0f, px * 0.18f);
      c_.rect({x - pad, y - pad * 0.5f, sz.x + 2 * pad, sz.y + pad}, kWhiteBox, kNoStroke, pad);
    }
    const float scale = px / f->FontSize, ascent = f->Ascent * scale;
    const char* b = s.c_str();
    const char* end = b + s.size();
    for (int line = 0; b < end; ++line) {
      const char* nl = std::find(b, end, '\n');
      const char* e = wrap > 0 ? std::min(nl, f->CalcWordWrapPositionA(scale, b, nl, wrap)) : nl;
      if (e == b && e < nl) ++e;  // a word wider than the wrap: one character per line
      std::string piece(b, e);
      while (!piece.empty() && piece.back() == ' ') piece.pop_back();
      if (!piece.empty()) c_.text({x, y + float(line) * px + ascent}, piece, px * em_, color);
      b = e;
      if (b < end && *b == '\n') ++b;
      else
        while (b < end && *b == ' ') ++b;  // ImGui drops the blanks a wrap breaks at
    }
    return {x, y, sz.x, sz.y};
  }

  void marker(Vec2 c, MarkerShape shape, float size, float yaw, Rgba fill, Rgba edge, float edge_px) {
    const float r = size * 0.5f;
    const float ca = std::cos(yaw), sa = -std::sin(yaw);
    auto rot = [&](float fx, float fy) { return Vec2{c[0] + ca * fx + sa * fy, c[1] + sa * fx - ca * fy}; };
    const Stroke es = edge_px > 0 ? line(edge, edge_px) : kNoStroke;
    switch (shape) {
      case MarkerShape::circle: c_.circle(c, r, fill, es); break;
      case MarkerShape::square: {
        const float d = r * 0.85f;
        c_.rect({c[0] - d, c[1] - d, 2 * d, 2 * d}, fill, es);
        break;
      }
      case MarkerShape::diamond:
        c_.path({{c[0], c[1] - r}, {c[0] + r, c[1]}, {c[0], c[1] + r}, {c[0] - r, c[1]}}, true, fill, es);
        break;
      case MarkerShape::triangle_up:
        c_.path({rot(r, 0), rot(-r * 0.7f, r * 0.8f), rot(-r * 0.7f, -r * 0.8f)}, true, fill, es);
        break;
      case MarkerShape::ego:
        c_.path({rot(r, 0), rot(r * 0.35f, r * 0.55f), rot(-r, r * 0.55f), rot(-r, -r * 0.55f), rot(r * 0.35f, -r * 0.55f)},
                true, fill, es);
        break;
      case MarkerShape::cross:
      case MarkerShape::plus: {
        const bool x = shape == MarkerShape::cross;
        const float d = x ? r * 0.7071f : r, th = std::max(2.0f, size * 0.18f);
        const Vec2 p0 = x ? Vec2{c[0] - d, c[1] - d} : Vec2{c[0] - r, c[1]};
        const Vec2 p1 = x ? Vec2{c[0] + d, c[1] + d} : Vec2{c[0] + r, c[1]};
        const Vec2 p2 = x ? Vec2{c[0] - d, c[1] + d} : Vec2{c[0], c[1] - r};
        const Vec2 p3 = x ? Vec2{c[0] + d, c[1] - d} : Vec2{c[0], c[1] + r};
        if (edge_px > 0) {
          c_.path({p0, p1}, false, kNoFill, line(edge, th + 2 * edge_px));
          c_.path({p2, p3}, false, kNoFill, line(edge, th + 2 * edge_px));
        }
        c_.path({p0, p1}, false, kNoFill, line(fill, th));
        c_.path({p2, p3}, false, kNoFill, line(fill, th));
        break;
      }
      case MarkerShape::star: {
        std::vector<Vec2> q;
        for (int k = 0; k < 10; ++k) {
          const float rr = (k % 2 == 0) ? r : r * 0.45f, a = -1.5707963f + k * 0.6283185f;
          q.push_back({c[0] + rr * std::cos(a), c[1] + rr * std::sin(a)});
        }
        c_.path(q, true, fill, es);
        break;
      }
    }
  }

  void arrow(Vec2 a, Vec2 b, Rgba c, float th, float head) {
    const float dx = b[0] - a[0], dy = b[1] - a[1], len = std::sqrt(dx * dx + dy * dy);
    if (len < 1) return;
    const float ux = dx / len, uy = dy / len, hl = std::min(head, len * 0.6f), hw = hl * 0.45f;
    const Vec2 base{b[0] - ux * hl, b[1] - uy * hl};
    const Vec2 l{base[0] - uy * hw, base[1] + ux * hw}, r{base[0] + uy * hw, base[1] - ux * hw};
    const Vec2 shaft_end{base[0] + ux, base[1] + uy};
    const Rgba white{255, 255, 255, 230};
    c_.path({a, shaft_end}, false, kNoFill, line(white, th + 3));
    c_.path({b, l, r}, true, kNoFill, line(white, 3));
    c_.path({a, shaft_end}, false, kNoFill, line(c, th));
    c_.path({b, l, r}, true, c, kNoStroke);
  }

  void points(const Panel& p, const PanelLayout& L, bool small) {
    const float x0 = L.plot.x - 32, x1 = L.plot.x + L.plot.w + 32, y0 = L.plot.y - 32, y1 = L.plot.y + L.plot.h + 32;
    for (const auto& layer : p.points) {
      if ((layer.size.empty() && layer.size_px <= kSplatMax) != small) continue;
      for (size_t i = 0; i < layer.xy.size(); ++i) {
        const Vec2 q = L.to_px(layer.xy[i]);
        if (q[0] < x0 || q[0] > x1 || q[1] < y0 || q[1] > y1) continue;
        const Rgba c = !layer.color.empty()   ? layer.color[i]
                       : !layer.value.empty() ? layer.scale.color(layer.value[i])
                                              : layer.uniform_color;
        const float d = layer.size.empty() ? layer.size_px : layer.size[i];
        if (small) {  // whole-pixel squares where the PNG splats them
          const float s = std::max(1.0f, std::round(d));
          c_.rect({std::floor(q[0] - 0.5f * s + 0.5f), std::floor(q[1] - 0.5f * s + 0.5f), s, s}, c, kNoStroke);
        }
        else c_.circle(q, 0.5f * d, c, kNoStroke);
      }
    }
  }

  void circle_glyph(const CircleGlyph& c, const PanelLayout& L, const TextPixels& tp) {
    const Vec2 cc = L.to_px(c.c);
    const float r = c.r * L.px_per_m;
    const int n = std::clamp(int(r * 0.5f), 24, 256);
    const float dash = 6.2831853f * r / float(n);
    c_.circle(cc, r, c.fill, c.line_px > 0 ? line(c.edge, c.line_px, c.dashed ? dash : 0) : kNoStroke);
    if (!c.label.empty())
      text_at(tp.small, {cc[0], cc[1] - r - 1}, Anchor::bottom, c.label, with_alpha(c.edge, 255), true);
  }

  void axes(const PanelLayout& L, const TextPixels& tp, float m, bool grid) {
    const float x_lo = L.view.center[0] - L.view.half_w, x_hi = L.view.center[0] + L.view.half_w;
    const float y_lo = L.view.center[1] - L.view.half_h, y_hi = L.view.center[1] + L.view.half_h;
    const float step = nice_step(std::min(x_hi - x_lo, y_hi - y_lo), 6);
    const float pax = L.plot.x, pay = L.plot.y, pbx = L.plot.x + L.plot.w, pby = L.plot.y + L.plot.h;
    const float xlab_w = fonts_.text_width("x (m)", tp.small);
    for (float x = std::ceil(x_lo / step) * step; x <= x_hi + 1e-4f; x += step) {
      const float sx = std::round(L.to_px({x, 0})[0]) + 0.5f;
      if (grid) {
        c_.path({{sx, pay}, {sx, pby}}, false, kNoFill, line(kGrid, 1));
        continue;
      }
      c_.path({{sx, pby}, {sx, pby + m * 0.35f}}, false, kNoFill, line(kMuted, 1));
      if (sx > pbx - xlab_w - tp.small * 2.2f) continue;
      text_at(tp.small, {sx, pby + m * 0.35f}, Anchor::top, fmt_tick(x, step), kMuted, false);
    }
    for (float y = std::ceil(y_lo / step) * step; y <= y_hi + 1e-4f; y += step) {
      const float sy = std::round(L.to_px({0, y})[1]) + 0.5f;
      if (grid) {
        c_.path({{pax, sy}, {pbx, sy}}, false, kNoFill, line(kGrid, 1));
        continue;
      }
      c_.path({{pax - m * 0.35f, sy}, {pax, sy}}, false, kNoFill, line(kMuted, 1));
      if (sy < pay + tp.small * 0.6f || sy > pby - tp.small * 0.6f) continue;
      text_at(tp.small, {pax - m * 0.45f, sy}, Anchor::right, fmt_tick(y, step), kMuted, false);
    }
    if (grid) return;
    text_at(tp.small, {pbx, pby + m * 0.35f}, Anchor::top_right, "x (m)", kInk, false);
    text_at(tp.small, {L.panel.x + m, pay - 2}, Anchor::bottom_left, "y (m)", kInk, false);
  }

  void plot_layers(const Panel& p, const PanelLayout& L, const TextPixels& tp) {
    for (const auto& c : p.circles)
      if (!c.under_points) circle_glyph(c, L, tp);
    for (const auto& pl : p.polylines) {
      std::vector<Vec2> pts;
      for (const auto& q : pl.pts) pts.push_back(L.to_px(q));
      c_.path(pts, pl.closed, kNoFill, line(pl.color, pl.line_px, pl.dashed ? std::max(4.0f, pl.line_px * 3) : 0));
    }
    for (const auto& b : p.boxes) {
      std::vector<Vec2> q;
      for (const Vec2& c : box_corners(b)) q.push_back(L.to_px(c));
      if (b.fill.a > 0) c_.path(q, true, b.fill, kNoStroke);
      if (b.halo) c_.path(q, true, kNoFill, line(kHalo, b.line_px + 2));
      c_.path(q, true, kNoFill, line(b.edge, b.line_px, b.dashed ? std::max(4.0f, b.line_px * 3) : 0));
      if (b.heading_tick) {
        const Vec2 c0 = L.to_px(b.c), c1 = L.to_px(box_front(b));
        if (b.halo) c_.path({c0, c1}, false, kNoFill, line(kHalo, b.line_px + 2));
        c_.path({c0, c1}, false, kNoFill, line(b.edge, b.line_px));
      }
    }
    for (const auto& a : p.arrows) arrow(L.to_px(a.from), L.to_px(a.to), a.color, a.line_px, a.head_px);
    for (const auto& mk : p.markers) marker(L.to_px(mk.xy), mk.shape, mk.size_px, mk.yaw, mk.fill, mk.edge, mk.edge_px);
    // Every label after every glyph, where place_labels() put it (as the GL draw list does).
    for (const PlacedLabel& l : place_labels(p, L, tp, fonts_)) {
      const LabelLook look = label_look(p, l);
      text_at(l.px, {l.rect.x, l.rect.y}, Anchor::top_left, *look.text, look.color, look.background);
    }
  }

  void scale_bar(const PanelLayout& L, const TextPixels& tp, float m) {
    const float len_m = nice_step(2 * L.view.half_w, 5), len_px = len_m * L.px_per_m;
    const float ax = L.plot.x + m * 1.5f, ay = L.plot.y + L.plot.h - m * 1.5f, th = tp.small;
    char buf[32];
    std::snprintf(buf, sizeof buf, len_m >= 1 ? "%.0f m" : "%.1f m", double(len_m));
    c_.rect({ax - m * 0.6f, ay - th - m * 1.1f, len_px + m * 1.2f, th + m * 1.8f}, kWhiteBox, kNoStroke, 3);
    c_.rect({ax, ay - 4, len_px, 4}, kInk, kNoStroke);
    c_.path({{ax, ay - 9}, {ax, ay}}, false, kNoFill, line(kInk, 1.5f));
    c_.path({{ax + len_px, ay - 9}, {ax + len_px, ay}}, false, kNoFill, line(kInk, 1.5f));
    text_at(tp.small, {ax + len_px * 0.5f, ay - 8}, Anchor::bottom, buf, kInk, false);
  }

  void side_column(const Panel& p, const PanelLayout& L, const TextPixels& tp) {
    if (L.side.w <= 0) return;
    const float sx = L.side.x, sw = L.side.w;
    float y = L.side.y;
    const float row = std::round(tp.small * 1.55f), sz = std::round(tp.small * 1.1f);
    c_.push_clip({sx - 1, L.panel.y, L.panel.x + L.panel.w - sx + 1, L.panel.h});
    for (const auto& e : p.legend) {
      const Vec2 c{sx + sz * 0.75f, y + row * 0.5f};
      switch (e.swatch) {
        case LegendSwatch::box:
          c_.rect({c[0] - sz * 0.6f, c[1] - sz * 0.42f, sz * 1.2f, sz * 0.84f}, with_alpha(e.color, 60), line(e.color, 2.5f));
          break;
        case LegendSwatch::point: c_.circle(c, sz * 0.3f, e.color, kNoStroke); break;
        case LegendSwatch::line:
          c_.path({{c[0] - sz * 0.7f, c[1]}, {c[0] + sz * 0.7f, c[1]}}, false, kNoFill, line(e.color, 3));
          break;
        case LegendSwatch::ring: c_.circle(c, sz * 0.45f, kNoFill, line(e.color, 2)); break;
        case LegendSwatch::marker: marker(c, e.shape, sz * 1.05f, 1.5707963f, e.color, {255, 255, 255, 255}, 1); break;
      }
      text_at(tp.small, {sx + sz * 1.8f, c[1]}, Anchor::left, e.label, kInk, false, sw - sz * 1.8f);
      y += std::max(row, fonts_.text_height(e.label, tp.small, sw - sz * 1.8f) + tp.small * 0.45f);
    }
    if (!p.legend.empty()) y += row * 0.6f;
    const float bars_h = L.side.y + L.side.h - y;
    const int nbars = int(p.colorbars.size());
    for (int i = 0; i < nbars; ++i) {
      const Colorbar& cb = p.colorbars[size_t(i)];
      const PixelRect lr = text_at(tp.small, {sx, y}, Anchor::top_left, cb.label, kInk, false, sw);
      y = lr.y + lr.h + tp.small * 0.6f;
      const float h = std::min(L.plot.h * 0.42f, bars_h / float(nbars) - lr.h - tp.small * 2.2f);
      if (h < tp.small * 3) break;
      const float bw = std::round(tp.normal * 0.95f);
      const int seg = 64;
      for (int k = 0; k < seg; ++k)  // top = hi
        c_.rect({sx, y + h * k / seg, bw, h / seg + 0.5f}, colormap_color(cb.scale.cmap, 1 - (k + 0.5f) / seg), kNoStroke);
      c_.rect({sx - 0.5f, y - 0.5f, bw + 1, h + 1}, kNoFill, line(kMuted, 1));
      const float lo = cb.scale.lo, hi = cb.scale.hi, tstep = nice_step(std::fabs(hi - lo), 4);
      if (hi > lo && tstep > 0) {
        for (float v = std::ceil(lo / tstep - 1e-4f) * tstep; v <= hi + tstep * 1e-3f; v += tstep) {
          const float ty = y + h * (1 - (v - lo) / (hi - lo));
          c_.path({{sx + bw, ty}, {sx + bw + 4, ty}}, false, kNoFill, line(kMuted, 1));
          text_at(tp.small, {sx + bw + 6, ty}, Anchor::left, fmt_tick(v, tstep), kInk, false);
        }
      }
      y += h + tp.small * 1.6f;
    }
    c_.pop_clip();
  }

  void panel(const Panel& p, const PixelRect& rect) {
    const PanelLayout L = layout_panel(p, rect, fonts_);
    const TextPixels tp = text_pixels_for(L.panel.w, L.panel.h);
    const float m = std::round(tp.normal * 0.6f);
    c_.rect(L.panel, p.background, kNoStroke);
    c_.rect(L.plot, p.plot_background, kNoStroke);
    c_.push_clip(L.plot);
    points(p, L, true);
    if (p.axes) axes(L, tp, m, true);
    for (const auto& c : p.circles)
      if (c.under_points) circle_glyph(c, L, tp);
    points(p, L, false);
    c_.pop_clip();
    if (p.axes) axes(L, tp, m, false);
    c_.push_clip(L.plot);
    plot_layers(p, L, tp);
    if (p.scale_bar) scale_bar(L, tp, m);
    c_.pop_clip();
    c_.rect({L.plot.x - 0.5f, L.plot.y - 0.5f, L.plot.w + 1, L.plot.h + 1}, kNoFill, line(kMuted, 1));
    float ty = L.title.y + m;
    const float wrap = L.panel.w - 2 * m;
    if (!p.title.empty()) {
      const PixelRect r = text_at(tp.large, {L.panel.x + m, ty}, Anchor::top_left, p.title, kInk, false, wrap);
      ty = r.y + r.h + tp.normal * 0.3f;
    }
    if (!p.subtitle.empty()) text_at(tp.normal, {L.panel.x + m, ty}, Anchor::top_left, p.subtitle, kMuted, false, wrap);
    side_column(p, L, tp);
  }

  void figure(const Figure& fig) {
    const float w = float(fig.width), h = float(fig.height);
    c_.rect({0, 0, w, h}, fig.background, kNoStroke);
    const float band = sheet_title_height(fig, fonts_, w);
    for (size_t i = 0; i < fig.panels.size(); ++i) {
      PixelRect r = panel_rect(fig, int(i), w, h - band);
      r.y += band;
      panel(fig.panels[i], r);
    }
    if (!fig.title.empty()) {
      const TextPixels tp = text_pixels_for(w, w);
      text_at(tp.large * 1.15f, {w * 0.5f, tp.normal * 0.5f}, Anchor::top, fig.title, kInk, false, w - 2 * tp.normal);
    }
  }

 private:
  VectorCanvas& c_;
  const FontSet& fonts_;
  float em_;
};

void ensure_fonts(FontSet& fonts, const Figure& fig) {
  std::vector<float> sizes;
  const float w = float(fig.width), h = float(fig.height);
  for (size_t i = 0; i < fig.panels.size(); ++i) {
    const PixelRect r = panel_rect(fig, int(i), w, h);
    const TextPixels tp = text_pixels_for(r.w, r.h);
    sizes.insert(sizes.end(), {tp.small, tp.normal, tp.large});
  }
  if (!fig.title.empty()) sizes.push_back(text_pixels_for(w, w).large * 1.15f);
  fonts.ensure(sizes);
  // Panel sizes depend on the title band, which depends on the fonts: measure once more.
  const float band = sheet_title_height(fig, fonts, w);
  for (size_t i = 0; i < fig.panels.size(); ++i) {
    const PixelRect r = panel_rect(fig, int(i), w, h - band);
    const TextPixels tp = text_pixels_for(r.w, r.h);
    sizes.insert(sizes.end(), {tp.small, tp.normal, tp.large});
  }
  fonts.ensure(sizes);
}

std::string paint(const Figure& fig, std::unique_ptr<VectorCanvas> canvas) {
  FontSet fonts;
  ensure_fonts(fonts, fig);
  Painter(*canvas, fonts).figure(fig);
  return canvas->finish();
}

}  // namespace

std::optional<FigureFormat> figure_format_for(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return std::nullopt;
  std::string ext = path.substr(dot + 1);
  for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  if (ext == "png") return FigureFormat::png;
  if (ext == "svg") return FigureFormat::svg;
  if (ext == "pdf") return FigureFormat::pdf;
  return std::nullopt;
}

std::string figure_svg(const Figure& fig) { return paint(fig, make_svg_canvas(float(fig.width), float(fig.height))); }

std::string figure_pdf(const Figure& fig) { return paint(fig, make_pdf_canvas(float(fig.width), float(fig.height))); }

void write_vector_figure(const std::string& path, const Figure& fig, FigureFormat format) {
  if (format == FigureFormat::png) throw std::invalid_argument(path + ": PNG is the GL renderer's (viz/headless.h)");
  model::write_output(path, format == FigureFormat::svg ? figure_svg(fig) : figure_pdf(fig));
}

}  // namespace viz
