// What the figure kinds share besides the layers: the question and answer text, the views and
// the one-panel figure.
#include "viz/builder_parts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "model/analysis/query_metrics.h"

namespace viz::parts {

std::string question_title(const model::QaRecord& qa) { return "Q: " + qa.question; }

std::string answer_line(const model::QaRecord& qa, const model::Trace* t) {
  std::string s = "A (truth): " + qa.answer;
  if (t) {
    s += "\nModel" + (t->model.empty() ? std::string() : " [" + t->model + "]") + ": " +
         (t->answer_text.empty() ? std::string("(no answer)") : t->answer_text);
    if (t->pred_class && qa.target) {
      s += "  |  class " + *t->pred_class + (*t->pred_class == qa.target->cls ? " (correct)" : " (true: " + qa.target->cls + ")");
    }
    if (t->pred_xy && qa.target) {
      const double e = std::hypot((*t->pred_xy)[0] - qa.target->xy[0], (*t->pred_xy)[1] - qa.target->xy[1]);
      char buf[96];
      std::snprintf(buf, sizeof buf, "  |  error %.2f m", e);
      s += buf;
      // The smallest hit radius the error is within, else beyond the largest.
      const auto& radii = model::kHitRadii;
      const double* hit = std::find_if(std::begin(radii), std::end(radii), [&](double r) { return e <= r; });
      if (hit != std::end(radii)) std::snprintf(buf, sizeof buf, " (within %g m)", *hit);
      else std::snprintf(buf, sizeof buf, " (> %g m)", radii[std::size(radii) - 1]);
      s += buf;
    }
  }
  return s;
}

View square_view(Vec2 c, float half, const FigureOptions& opt) {
  View v;
  v.center = opt.center ? *opt.center : c;
  v.half_w = v.half_h = opt.extent_m > 0 ? opt.extent_m : half;
  return v;
}

View fit_view(const std::vector<Vec2>& pts, float pad, float min_half, const FigureOptions& opt) {
  if (pts.empty()) return square_view({0, 0}, kScanHalfExtent, opt);
  float x0 = pts[0][0], x1 = x0, y0 = pts[0][1], y1 = y0;
  for (const auto& q : pts) {
    x0 = std::min(x0, q[0]);
    x1 = std::max(x1, q[0]);
    y0 = std::min(y0, q[1]);
    y1 = std::max(y1, q[1]);
  }
  const float half = std::max(min_half, 0.5f * std::max(x1 - x0, y1 - y0) + pad);
  return square_view({0.5f * (x0 + x1), 0.5f * (y0 + y1)}, half, opt);
}

Figure single(Panel p, const FigureOptions& opt) {
  Figure f;
  f.width = opt.width;
  f.height = opt.height;
  p.axes = opt.layers.axes;
  p.scale_bar = opt.layers.scale_bar;
  if (!opt.layers.legend) p.legend.clear();
  if (!opt.layers.colorbar) p.colorbars.clear();
  if (!opt.title.empty()) p.title = opt.title;
  f.panels.push_back(std::move(p));
  return f;
}

void add_scan_context(Panel& p, const model::Scene& scene, const FigureOptions& opt, const LayerStyle& st) {
  if (opt.layers.points) add_context_points(p, scene, opt.point_size_px * 0.8f, st);
  if (opt.layers.objectness) add_object_like_points(p, scene, opt.point_size_px, st);
}

}  // namespace viz::parts
