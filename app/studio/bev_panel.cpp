#include "app/studio/bev_panel.h"

#include <cmath>
#include <functional>

#include "app/studio/app_state.h"

namespace app {

viz::BevCanvasOptions bev_canvas_options(const BevInputs& in, const Layers& l) {
  viz::BevCanvasOptions o;
  o.layers.points = l.points;
  o.layers.boxes = l.boxes;
  o.layers.proposals = l.proposals;
  o.layers.n_ref = l.n_ref;
  o.layers.relations = l.arrows;
  o.layers.prediction = l.pred_truth;
  o.layers.hit_rings = l.error_rings;
  o.layers.range_rings = l.range_rings;
  o.layers.hops = l.hops;
  o.layers.objectness = l.objectness;
  o.layers.legend = false;
  o.layers.colorbar = false;
  o.layers.axes = false;
  o.layers.scale_bar = true;
  o.coloring = l.colour;
  o.point_range = in.point_range;
  o.score_range = in.score_range;
  return o;
}

viz::Panel build_bev_panel(const BevInputs& in, const Layers& layers) {
  viz::Panel p = viz::build_bev_canvas({in.scene, in.record, in.trace}, bev_canvas_options(in, layers));
  p.background = viz::Rgba{250, 250, 250, 255};
  p.plot_background = viz::Rgba{250, 250, 250, 255};
  return p;
}

std::optional<viz::Colorbar> bev_panel_colorbar(const BevInputs& in, const Layers& layers) {
  return viz::bev_canvas_colorbar({in.scene, in.record, in.trace}, bev_canvas_options(in, layers));
}

uint64_t bev_panel_key(const BevInputs& in, const Layers& l) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&h](uint64_t v) { h = (h ^ v) * 1099511628211ull; };
  mix(in.scene ? std::hash<std::string>{}(in.scene->sample_token) : 0);
  mix(in.scene ? in.scene->points.size() : 0);
  mix(in.scene ? in.scene->boxes.size() : 0);
  mix(in.record ? std::hash<std::string>{}(in.record->id + in.record->question) : 0);
  mix(in.record && in.record->target ? std::hash<std::string>{}(in.record->target->annotation_token) : 0);
  mix(reinterpret_cast<uintptr_t>(in.trace));
  mix(in.trace ? std::hash<std::string>{}(in.trace->answer_text) : 0);
  mix(static_cast<uint64_t>(l.points) | l.boxes << 1 | l.proposals << 2 | l.n_ref << 3 | l.arrows << 4 |
      l.pred_truth << 5 | l.error_rings << 6 | l.range_rings << 7 | static_cast<uint64_t>(l.colour) << 8);
  mix(l.hops);
  mix(l.objectness);
  auto f = [](float x) { return static_cast<uint64_t>(std::llround(x * 1000.0)); };
  mix(f(in.point_range.lo));
  mix(f(in.point_range.hi));
  mix(f(in.score_range.lo));
  mix(f(in.score_range.hi));
  return h;
}

void set_panel_view(viz::Panel& panel, const BevView& v) {
  panel.view.center = {static_cast<float>(v.cx), static_cast<float>(v.cy)};
  panel.view.half_w = static_cast<float>(v.rect.w * 0.5 / v.scale);
  panel.view.half_h = static_cast<float>(v.rect.h * 0.5 / v.scale);
}

}  // namespace app
