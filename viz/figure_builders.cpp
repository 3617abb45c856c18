// The scene and QA figures, the 2x2 composite, the kind names, and the check that a
// trace belongs to the scan and record it is drawn with.
#include "viz/figure_builders.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <unordered_set>

#include "viz/builder_parts.h"

namespace viz {

using namespace parts;

const char* figure_kind_name(FigureKind k) {
  switch (k) {
    case FigureKind::scene: return "scene";
    case FigureKind::qa: return "qa";
    case FigureKind::scores: return "scores";
    case FigureKind::alpha: return "alpha";
    case FigureKind::beta: return "beta";
    case FigureKind::composite: return "composite";
  }
  return "scene";
}

const char* point_coloring_name(PointColoring c) {
  switch (c) {
    case PointColoring::height: return "height";
    case PointColoring::intensity: return "intensity";
    case PointColoring::a_i: return "a_i";
    case PointColoring::beta: return "beta";
  }
  return "height";
}

std::optional<PointColoring> point_coloring_from_name(const std::string& name) {
  for (int c = 0; c < kNumPointColorings; ++c)
    if (name == point_coloring_name(PointColoring(c))) return PointColoring(c);
  return std::nullopt;
}

std::optional<FigureKind> figure_kind_from_name(const std::string& name) {
  for (FigureKind k : {FigureKind::scene, FigureKind::qa, FigureKind::scores, FigureKind::alpha, FigureKind::beta,
                       FigureKind::composite})
    if (name == figure_kind_name(k)) return k;
  return std::nullopt;
}

void check_trace(const model::Trace& t, const model::Scene& scene, const model::QaRecord* qa) {
  const std::string where = "trace " + (t.qa_id.empty() ? std::string("(no qa_id)") : t.qa_id);
  if (qa && t.qa_id != qa->id)
    throw std::invalid_argument(where + ": qa_id does not match the QA record '" + qa->id + "'");
  const std::string prefix = scene.sample_token + "/";
  if (!scene.sample_token.empty() && t.qa_id.compare(0, prefix.size(), prefix) != 0)
    throw std::invalid_argument(where + ": qa_id does not start with the scan's sample token '" + scene.sample_token +
                                "/'");
  if (t.token_a.size() != t.token_c.size())
    throw std::invalid_argument(where + ": tokens.a has " + std::to_string(t.token_a.size()) +
                                " values but tokens.c has " + std::to_string(t.token_c.size()) + " points");
  if (t.beta.size() != t.beta_index.size())
    throw std::invalid_argument(where + ": beta has " + std::to_string(t.beta.size()) + " values for " +
                                std::to_string(t.beta_index.size()) + " indices");
  for (int i : t.beta_index)
    if (i < 0 || size_t(i) >= t.token_c.size())
      throw std::invalid_argument(where + ": beta index " + std::to_string(i) + " outside the " +
                                  std::to_string(t.token_c.size()) + " point tokens");
  if (t.j_star >= int(t.proposals.size()) || t.j_star < -1)
    throw std::invalid_argument(where + ": j_star " + std::to_string(t.j_star) + " outside the " +
                                std::to_string(t.proposals.size()) + " proposals");
  for (size_t i = 0; i < t.token_c.size(); ++i)
    if (!std::isfinite(t.token_c[i][0]) || !std::isfinite(t.token_c[i][1]) || !std::isfinite(t.token_a[i]))
      throw std::invalid_argument(where + ": token " + std::to_string(i) + " is not finite");
  // Point tokens come from the scan (grid-sampled and pooled points): nearly all of them
  // lie near a scan point. A trace of another scan, or of this scan in another frame,
  // fails here even when its qa_id was made to match.
  if (!scene.points.empty() && !t.token_c.empty()) {
    constexpr float kCell = 2.0f;  // metres: farther than any pooled token from its points
    // Cell indices clamped to +-1e6 cells (2000 km), so no finite coordinate overflows an int.
    auto cell = [](float v) { return static_cast<int>(std::clamp(std::floor(double(v) / kCell), -1e6, 1e6)); };
    std::unordered_set<long long> occupied;
    auto key = [](int x, int y) { return (long long)(x) * 1000003LL + y; };
    for (const auto& p : scene.points) occupied.insert(key(cell(p.x), cell(p.y)));
    size_t near = 0;
    for (const auto& c : t.token_c) {
      const int cx = cell(c[0]), cy = cell(c[1]);
      bool hit = false;
      for (int dx = -1; dx <= 1 && !hit; ++dx)
        for (int dy = -1; dy <= 1 && !hit; ++dy) hit = occupied.count(key(cx + dx, cy + dy)) > 0;
      near += hit;
    }
    if (near < t.token_c.size() * 9 / 10) {
      char buf[200];
      std::snprintf(buf, sizeof buf, ": only %zu of %zu point tokens lie near a point of scan %s (a trace of another scan?)",
                    near, t.token_c.size(), scene.sample_token.c_str());
      throw std::invalid_argument(where + buf);
    }
  }
}

Figure build_scene_figure(const model::Scene& scene, const model::QaRecord* qa, const model::Trace* trace,
                          const FigureOptions& opt) {
  (void)qa;
  (void)trace;
  Panel p;
  const float half = opt.extent_m > 0 ? opt.extent_m : kScanHalfExtent;
  p.view = square_view({0, 0}, half, opt);
  p.title = "Scan " + scene.sample_token;
  std::string sub = scene.scene_name.empty() ? std::string() : scene.scene_name;
  if (!scene.split.empty()) sub += (sub.empty() ? "" : ", ") + scene.split + " split";
  const PointColoring c = opt.coloring == PointColoring::intensity ? PointColoring::intensity : PointColoring::height;
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s%zu points, %zu boxes; points coloured by %s", sub.empty() ? "" : " - ",
                scene.points.size(), scene.boxes.size(), point_coloring_name(c));
  p.subtitle = sub + buf;
  const LayerStyle st = layer_style(opt);
  if (opt.layers.range_rings) add_range_rings(p, range_ring_reach(half));
  if (opt.layers.points) {
    const ScalarRange r = opt.point_range ? *opt.point_range : scan_range(scene.points, c);
    add_scan_points(p, scene, c, {opt.point_cmap, r.lo, r.hi}, opt.point_size_px, st);
  }
  if (opt.layers.objectness) add_object_like_points(p, scene, opt.point_size_px, st);
  if (opt.layers.boxes) add_class_boxes(p, scene, 255, opt.layers.box_labels, true, st);
  if (opt.layers.ego) add_ego(p, st);
  return single(std::move(p), opt);
}

Figure build_qa_figure(const model::Scene& scene, const model::QaRecord* qa, const model::Trace* trace,
                       const FigureOptions& opt) {
  if (!qa) throw std::invalid_argument("figure 'qa' needs a QA record (--qa FILE --id ID)");
  if (trace) check_trace(*trace, scene, qa);
  Panel p;
  std::vector<Vec2> focus;
  for (const auto* o : {&qa->reference, &qa->intermediate, &qa->target})
    if (*o) focus.push_back({float((*o)->xy[0]), float((*o)->xy[1])});
  if (qa->query_xy) focus.push_back({float((*qa->query_xy)[0]), float((*qa->query_xy)[1])});
  if (trace && trace->pred_xy) focus.push_back(*trace->pred_xy);
  if (trace && opt.layers.hops)
    for (size_t k = 0; k < trace->hops.size(); ++k)
      if (const auto at = hop_position(*trace, k)) focus.push_back(*at);
  if (focus.empty()) focus.push_back({0, 0});
  p.view = fit_view(focus, 6.0f, 10.0f, opt);
  p.title = question_title(*qa);
  p.subtitle = answer_line(*qa, trace);
  const LayerStyle st = layer_style(opt);
  const FigureLayers& L = opt.layers;
  add_scan_context(p, scene, opt, st);
  if (L.boxes) {
    add_class_boxes(p, scene, 110, L.box_labels, false, st);
    if (st.legend) p.legend.push_back({"other boxes (class colour)", {120, 120, 120, 255}, LegendSwatch::box});
    add_role_boxes(p, scene, *qa, st);
  }
  if (L.relations) add_relations(p, *qa, st);
  if (L.prediction) add_truth(p, *qa, st);
  if (L.hit_rings) add_hit_rings(p, *qa, st);
  if (L.hops && trace) add_hops(p, *trace, st);
  if (L.prediction && trace) add_prediction(p, qa, *trace, st);
  if (L.ego) add_ego(p, st);
  return single(std::move(p), opt);
}

Figure build_composite(const model::Scene& scene, const model::QaRecord* qa, const model::Trace* trace,
                       const FigureOptions& opt) {
  if (!qa || !trace)
    throw std::invalid_argument("figure 'composite' needs a QA record and its trace (--qa, --id, --traces)");
  check_trace(*trace, scene, qa);
  // Each panel is built at its own size so text and markers scale with it.
  FigureOptions sub = opt;
  sub.width = opt.width / 2;
  sub.height = opt.height / 2;
  sub.title.clear();
  // One colour scale per quantity, shared by every panel that shows it.
  if (!sub.score_range && !trace->token_a.empty()) sub.score_range = token_score_range(*trace);
  if (!sub.point_range && !scene.points.empty()) sub.point_range = scan_range(scene.points, sub.coloring);
  Figure f;
  f.width = opt.width;
  f.height = opt.height;
  f.rows = f.cols = 2;
  f.title = opt.title.empty() ? question_title(*qa) : opt.title;
  const char* names[4] = {"(a) question, truth and prediction", "(b) proposal scores a_i",
                          "(c) proposal attention alpha_j", "(d) point attention beta_i on N_ref"};
  Figure parts_[4] = {build_qa_figure(scene, qa, trace, sub), build_scores_figure(scene, qa, trace, sub),
                      build_alpha_figure(scene, qa, trace, sub), build_beta_figure(scene, qa, trace, sub)};
  for (int i = 0; i < 4; ++i) {
    Panel p = std::move(parts_[i].panels.at(0));
    p.subtitle = i == 0 ? answer_line(*qa, trace) : p.subtitle;
    p.title = names[i];
    f.panels.push_back(std::move(p));
  }
  return f;
}

Figure build_figure(FigureKind kind, const model::Scene& scene, const model::QaRecord* qa, const model::Trace* trace,
                    const FigureOptions& opt) {
  switch (kind) {
    case FigureKind::scene: return build_scene_figure(scene, qa, trace, opt);
    case FigureKind::qa: return build_qa_figure(scene, qa, trace, opt);
    case FigureKind::scores: return build_scores_figure(scene, qa, trace, opt);
    case FigureKind::alpha: return build_alpha_figure(scene, qa, trace, opt);
    case FigureKind::beta: return build_beta_figure(scene, qa, trace, opt);
    case FigureKind::composite: return build_composite(scene, qa, trace, opt);
  }
  return build_scene_figure(scene, qa, trace, opt);
}

}  // namespace viz
