// Panel layout: title band on top, metre axes left and below, legend and colour bars in a
// right-hand column sized to their text, and the plot filling the rest at equal scale.
#include "viz/figure_layout.h"

#include <algorithm>
#include <cmath>

#include "viz/fonts.h"

namespace viz {

TextPixels text_pixels_for(float panel_w, float panel_h) {
  const float s = std::pow(std::max(1.0f, std::min(panel_w, panel_h)) / 1024.0f, 0.6f);
  TextPixels t;
  t.small = std::max(11.0f, std::round(14.0f * s));
  t.normal = std::max(13.0f, std::round(17.0f * s));
  t.large = std::max(15.0f, std::round(22.0f * s));
  return t;
}

float sheet_title_height(const Figure& fig, const FontSet& fonts, float w) {
  if (fig.title.empty()) return 0;
  const TextPixels tp = text_pixels_for(w, w);
  const float px = tp.large * 1.15f;
  return std::round(fonts.text_height(fig.title, px, w - 2 * tp.normal) + tp.normal);
}

PixelRect panel_rect(const Figure& fig, int index, float w, float h) {
  const int cols = std::max(1, fig.cols), rows = std::max(1, fig.rows);
  // The sheet title height needs the fonts; the renderer passes the full rect minus it.
  const float cw = w / float(cols), ch = h / float(rows);
  const int r = index / cols, c = index % cols;
  return {std::round(c * cw), std::round(r * ch), std::round((c + 1) * cw) - std::round(c * cw),
          std::round((r + 1) * ch) - std::round(r * ch)};
}

namespace {

// Width the side column needs for the legend and colour bars.
float side_width(const Panel& p, const FontSet& fonts, const TextPixels& tp, float panel_w) {
  if (p.legend.empty() && p.colorbars.empty()) return 0;
  const float m = std::round(tp.normal * 0.6f);
  float need = 0;
  for (const auto& e : p.legend)
    need = std::max(need, tp.normal * 1.6f + m * 0.5f + fonts.text_width(e.label, tp.small));
  for (const auto& cb : p.colorbars) {
    (void)cb;
    need = std::max(need, tp.normal + m * 0.5f + fonts.text_width("-0.000", tp.small));
  }
  need += 2 * m;
  return std::round(std::clamp(need, 0.16f * panel_w, 0.30f * panel_w));
}

}  // namespace

PanelLayout layout_panel(const Panel& p, const PixelRect& rect, const FontSet& fonts) {
  const TextPixels tp = text_pixels_for(rect.w, rect.h);
  const float m = std::round(tp.normal * 0.6f);
  PanelLayout L;
  L.panel = rect;

  // Title band: title (large) and subtitle (normal), wrapped to the panel width.
  const float wrap = rect.w - 2 * m;
  float th = 0;
  if (!p.title.empty()) th += fonts.text_height(p.title, tp.large, wrap);
  if (!p.subtitle.empty()) th += (th > 0 ? tp.normal * 0.3f : 0) + fonts.text_height(p.subtitle, tp.normal, wrap);
  L.title = {rect.x, rect.y, rect.w, th > 0 ? std::round(th + 1.5f * m) : m};

  const float sw = side_width(p, fonts, tp, rect.w);
  const float axis_left = p.axes ? fonts.text_width("-100", tp.small) + m * 0.6f : 0;
  const float axis_top = p.axes ? tp.small * 1.3f : 0;        // "y (m)" above the plot
  const float axis_bottom = p.axes ? tp.small * 1.4f + m * 0.3f : 0;

  const float x0 = rect.x + m + axis_left;
  const float x1 = rect.x + rect.w - m - (sw > 0 ? sw : 0);
  const float y0 = L.title.y + L.title.h + axis_top;
  const float y1 = rect.y + rect.h - m - axis_bottom;
  L.plot = {std::round(x0), std::round(y0), std::max(1.0f, std::round(x1 - x0)), std::max(1.0f, std::round(y1 - y0))};
  L.side = {L.plot.x + L.plot.w + m, L.plot.y, std::max(0.0f, sw - m), L.plot.h};

  // Equal metres per pixel; widen the view along the axis with room to spare. A view that is
  // not finite, or wider than any scan, is clipped to what a figure can show.
  auto sane = [](float v, float lo, float fallback) {
    const float max_half = 1e4f;  // metres; no scan is wider
    return std::isfinite(v) ? std::clamp(v, lo, max_half) : fallback;
  };
  const float hw = sane(p.view.half_w, 1e-3f, 54.0f), hh = sane(p.view.half_h, 1e-3f, 54.0f);
  L.px_per_m = std::min(L.plot.w / (2 * hw), L.plot.h / (2 * hh));
  L.view = p.view;
  for (float& c : L.view.center) c = sane(c, -1e4f, 0.0f);
  L.view.half_w = L.plot.w / (2 * L.px_per_m);
  L.view.half_h = L.plot.h / (2 * L.px_per_m);
  return L;
}

}  // namespace viz
