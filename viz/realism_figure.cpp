// Line plots drawn with the BEV primitives: each panel's view is a 140 x 100 canvas, the
// data are mapped into its plot rectangle, and the axes and ticks are polylines and labels.
#include "viz/realism_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace viz {

namespace {

constexpr float kX0 = 16, kX1 = 134, kY0 = 14, kY1 = 92;  // plot rectangle in canvas units
const Rgba kReal{213, 94, 0, 255};                         // Okabe-Ito vermillion
const Rgba kSim{0, 114, 178, 255};                         // Okabe-Ito blue
const Rgba kAxis{60, 60, 60, 255};

std::string fmt(double v) {
  char b[32];
  if (std::fabs(v) >= 10 || v == 0) std::snprintf(b, sizeof b, "%.0f", v);
  else if (std::fabs(v) >= 1) std::snprintf(b, sizeof b, "%.1f", v);
  else std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

// Maps data (x in [x_lo, x_hi], y in [0, y_hi]) onto the plot rectangle; y optionally log1p.
struct Axes {
  double x_lo, x_hi, y_hi;
  bool log_y = false;
  float px(double x) const { return kX0 + float((x - x_lo) / (x_hi - x_lo)) * (kX1 - kX0); }
  float py(double y) const {
    const double t = log_y ? std::log1p(std::max(0.0, y)) / std::log1p(y_hi) : y / y_hi;
    return kY0 + float(std::clamp(t, 0.0, 1.02)) * (kY1 - kY0);
  }
};

TextLabel label(float x, float y, const std::string& s, Anchor a, TextSize size = TextSize::small) {
  TextLabel t;
  t.xy = {x, y}, t.text = s, t.anchor = a, t.size = size, t.background = false, t.offset_px = {0, 0};
  return t;
}

void draw_axes(Panel& p, const Axes& ax, const std::string& x_name, const std::string& y_name,
               const std::vector<double>& x_ticks, const std::vector<std::string>& x_tick_names,
               const std::vector<double>& y_ticks) {
  Polyline frame;
  frame.pts = {{kX0, kY1}, {kX0, kY0}, {kX1, kY0}};
  frame.color = kAxis, frame.line_px = 1.5f;
  p.polylines.push_back(frame);
  for (size_t i = 0; i < x_ticks.size(); ++i) {
    const float x = ax.px(x_ticks[i]);
    Polyline t;
    t.pts = {{x, kY0}, {x, kY0 - 1.5f}};
    t.color = kAxis;
    p.polylines.push_back(t);
    p.texts.push_back(label(x, kY0 - 2.5f, x_tick_names.empty() ? fmt(x_ticks[i]) : x_tick_names[i], Anchor::top));
  }
  for (double yv : y_ticks) {
    const float y = ax.py(yv);
    Polyline g;
    g.pts = {{kX0, y}, {kX1, y}};
    g.color = {215, 215, 215, 255}, g.line_px = 1.0f;
    p.polylines.push_back(g);
    p.texts.push_back(label(kX0 - 1.5f, y, fmt(yv), Anchor::right));
  }
  p.texts.push_back(label(0.5f * (kX0 + kX1), 2.0f, x_name, Anchor::bottom, TextSize::normal));
  p.texts.push_back(label(kX0, kY1 + 3.0f, y_name, Anchor::bottom_left, TextSize::normal));
}

// The simulated 5-95 % band as filled bars of one bin width, its median dashed, the real
// values as a solid line with dots.
void draw_curve(Panel& p, const Axes& ax, const model::RealismCurve& c, double bin_w, Rgba sim, Rgba real,
                float x_shift = 0) {
  Polyline med, line;
  med.color = sim, med.dashed = true, med.line_px = 2.0f;
  line.color = real, line.line_px = 2.5f;
  for (size_t i = 0; i < c.x.size(); ++i) {
    if (c.sim_valid[i]) {
      BoxGlyph b;
      const float x0 = ax.px(c.x[i] - 0.45 * bin_w) + x_shift, x1 = ax.px(c.x[i] + 0.45 * bin_w) + x_shift;
      const float y0 = ax.py(c.p5[i]), y1 = std::max(ax.py(c.p95[i]), y0 + 0.3f);
      b.c = {0.5f * (x0 + x1), 0.5f * (y0 + y1)}, b.l = x1 - x0, b.w = y1 - y0, b.yaw = 0;
      b.edge = with_alpha(sim, 0), b.fill = with_alpha(sim, 70), b.line_px = 0.5f;
      b.heading_tick = false, b.halo = false;
      p.boxes.push_back(b);
      med.pts.push_back({ax.px(c.x[i]) + x_shift, ax.py(c.p50[i])});
    }
    if (c.real_valid[i]) {
      line.pts.push_back({ax.px(c.x[i]) + x_shift, ax.py(c.real[i])});
      Marker m;
      m.xy = line.pts.back(), m.fill = real, m.size_px = 7, m.edge_px = 1;
      p.markers.push_back(m);
    }
  }
  p.polylines.push_back(med);
  p.polylines.push_back(line);
}

Panel base_panel(const std::string& title) {
  Panel p;
  p.title = title;
  p.view.center = {70, 50};
  p.view.half_w = 70, p.view.half_h = 50;
  p.axes = false, p.scale_bar = false;
  p.plot_background = {255, 255, 255, 255};
  return p;
}

void legend(Panel& p, const std::string& real_name, Rgba real, Rgba sim) {
  p.legend.push_back({real_name, real, LegendSwatch::line});
  p.legend.push_back({"sim 5-95 %", with_alpha(sim, 110), LegendSwatch::box});
  p.legend.push_back({"sim median", sim, LegendSwatch::line});
}

double max_of(const model::RealismCurve& c) {
  double m = 1e-9;
  for (size_t i = 0; i < c.x.size(); ++i) {
    if (c.sim_valid[i]) m = std::max(m, c.p95[i]);
    if (c.real_valid[i]) m = std::max(m, c.real[i]);
  }
  return m;
}

std::vector<double> share_ticks(double hi) {
  const double step = hi > 0.2 ? 0.1 : (hi > 0.08 ? 0.04 : (hi > 0.04 ? 0.02 : 0.01));
  std::vector<double> t;
  for (double v = 0; v <= hi * 1.0001; v += step) t.push_back(v);
  return t;
}

}  // namespace

Figure build_realism_figure(const model::RealismReport& r, int width, int height, const std::string& title) {
  Figure f;
  f.width = width, f.height = height, f.rows = 2, f.cols = 2;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s%s%d of %d statistics inside the simulated 5-95 %% band (%d real, %d simulated keyframes)",
                title.c_str(), title.empty() ? "" : ": ", r.inside_count(), r.available_count(), r.real_keyframes,
                r.sim_keyframes);
  f.title = buf;

  {  // points per ring
    Panel p = base_panel("Returns per ring beyond 1.6 m (share of the scan's points)");
    const double hi = max_of(r.rings) * 1.1;
    Axes ax{-0.5, 31.5, hi};
    draw_axes(p, ax, "ring (0 = lowest beam)", "share", {0, 4, 8, 12, 16, 20, 24, 28, 31}, {}, share_ticks(hi));
    draw_curve(p, ax, r.rings, 1.0, kSim, kReal);
    legend(p, "real", kReal, kSim);
    f.panels.push_back(std::move(p));
  }
  {  // height
    Panel p = base_panel("Height histogram (sensor frame)");
    const double hi = max_of(r.height) * 1.1;
    const double lo_x = model::kRealismHeightLo, hi_x = lo_x + model::kRealismHeightStep * model::kRealismHeightBins;
    Axes ax{lo_x, hi_x, hi};
    std::vector<double> xt;
    for (double z = -3; z <= hi_x + 1e-9; z += 1) xt.push_back(z);
    draw_axes(p, ax, "z (m); the ground is near -1.8 m", "share", xt, {}, share_ticks(hi));
    draw_curve(p, ax, r.height, model::kRealismHeightStep, kSim, kReal);
    legend(p, "real", kReal, kSim);
    f.panels.push_back(std::move(p));
  }
  {  // intensity
    Panel p = base_panel("Intensity histogram (log-spaced bins)");
    const double hi = max_of(r.intensity) * 1.1;
    Axes ax{-0.5, model::kRealismIntensityBins - 0.5, hi};
    const auto& e = model::realism_intensity_edges();
    std::vector<double> xt;
    std::vector<std::string> xn;
    for (size_t i = 0; i < e.size(); i += 2) xt.push_back(double(i) - 0.5), xn.push_back(fmt(e[i]));
    draw_axes(p, ax, "intensity (lower bin edge)", "share", xt, xn, share_ticks(hi));
    draw_curve(p, ax, r.intensity, 1.0, kSim, kReal);
    legend(p, "real", kReal, kSim);
    f.panels.push_back(std::move(p));
  }
  {  // points per object against distance
    Panel p = base_panel("Points per object against distance (median per 10 m bin)");
    double hi = 10;
    for (const auto& c : r.object_points) hi = std::max(hi, max_of(c));
    Axes ax{0, 50, hi * 1.2};
    ax.log_y = true;
    std::vector<double> yt;
    for (double v : {0.0, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0, 3000.0})
      if (v <= hi * 1.2) yt.push_back(v);
    draw_axes(p, ax, "distance (m)", "points per box (log)", {0, 10, 20, 30, 40, 50}, {}, yt);
    const Rgba sims[] = {{0, 114, 178, 255}, {0, 158, 115, 255}, {204, 121, 167, 255}};
    const Rgba reals[] = {{213, 94, 0, 255}, {230, 159, 0, 255}, {86, 60, 30, 255}};
    for (size_t g = 0; g < r.object_points.size() && g < 3; ++g) {
      const float shift = (float(g) - 1.0f) * 6.5f;
      draw_curve(p, ax, r.object_points[g], 3.0, sims[g], reals[g], shift);
      p.legend.push_back({"real " + r.object_points[g].name, reals[g], LegendSwatch::line});
      p.legend.push_back({"sim " + r.object_points[g].name + " 5-95 %", with_alpha(sims[g], 110), LegendSwatch::box});
    }
    f.panels.push_back(std::move(p));
  }
  return f;
}

}  // namespace viz
