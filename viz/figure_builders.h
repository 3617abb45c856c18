// Builds each figure kind as plain data from a scene, a QA record and a trace (docs/model.md
// section 6), out of the layers of bev_layers.h. No GL here: the result goes to GlRenderer
// (PNG) or to vector_export.h (SVG, PDF).
#pragma once

#include <optional>
#include <string>

#include "model/qa_record.h"
#include "model/scene.h"
#include "model/trace.h"
#include "viz/figure.h"

namespace viz {

enum class FigureKind { scene, qa, scores, alpha, beta, composite };

const char* figure_kind_name(FigureKind k);
std::optional<FigureKind> figure_kind_from_name(const std::string& name);

// What colours the scan: its height or intensity, or (drawn on the point tokens over a grey
// scan) the proposal score a_i or the point attention beta_i. Figures colour their scan by
// height or intensity; the token colourings belong to the scores and beta kinds.
enum class PointColoring { height, intensity, a_i, beta };
constexpr int kNumPointColorings = 4;
const char* point_coloring_name(PointColoring c);  // "height", "intensity", "a_i", "beta"
std::optional<PointColoring> point_coloring_from_name(const std::string& name);

// Which layers a figure (or the studio canvas) shows; a recipe can switch each off.
struct FigureLayers {
  bool points = true;
  bool boxes = true;         // class boxes, the QA objects' role boxes, the target box
  bool box_labels = false;   // class name beside every box (scene); highlighted boxes are always labelled
  bool range_rings = true;
  bool ego = true;
  bool relations = true;     // relation arrows reference -> (intermediate ->) target, the query point
  bool prediction = true;    // the true centre and the prediction p^
  bool hit_rings = true;     // the hit radii around the true centre
  bool proposals = true;     // seeds o_j, centres p_j by alpha_j, j*, r_NMS, p~
  bool n_ref = true;         // the r_agg circle around p_j* that holds N_ref
  bool hops = true;          // where each retrieval hop of a multi-hop model landed (trace hops)
  bool objectness = false;   // the points the objectness seed gate calls object-like
                             // (model/analysis/objectness.h), over the scan
  bool legend = true;
  bool colorbar = true;
  bool scale_bar = true;
  bool axes = true;
};

// A scalar colour range (lo maps to the start of the colour map, hi to its end).
struct ScalarRange {
  float lo = 0, hi = 1;
};

struct FigureOptions {
  int width = 1024, height = 1024;
  // Half-width of the shown square in metres; 0 = the kind's default (54 m for the
  // whole scan, a zoom around the answer for qa / beta).
  float extent_m = 0;
  Colormap point_cmap = Colormap::viridis;   // height / intensity
  Colormap score_cmap = Colormap::turbo;     // a_i, alpha_j, beta_i
  PointColoring coloring = PointColoring::height;
  std::optional<ScalarRange> point_range;    // height or intensity; unset = per sample
  std::optional<ScalarRange> score_range;    // a_i
  std::optional<ScalarRange> alpha_range;    // alpha_j
  std::optional<ScalarRange> beta_range;     // beta_i
  int label_top_k = 5;    // alpha: the k proposals with the highest alpha_j are labelled
  int mask_top_k = 0;     // scores / beta: only the k highest values in colour, the rest grey (0 = all)
  float point_size_px = 0;   // 0 = from the figure size
  FigureLayers layers;
  std::string title;      // replaces the kind's title ("" = the default one)
  std::optional<Vec2> center;  // view centre; default: ego (0,0) or the kind's zoom centre
};

// Each kind is one panel unless it is the composite. Requirements, checked with a
// std::invalid_argument that says what is missing:
//   scene: a scene; qa: + a QA record; scores / alpha: + a trace; beta: + a trace with
//   PRL output (j_star >= 0 or p_coarse). Traces are checked against the record
//   (qa_id) and carry their own token positions, so they need no scan points.
Figure build_scene_figure(const model::Scene& scene, const model::QaRecord* qa,
                          const model::Trace* trace, const FigureOptions& opt);
Figure build_qa_figure(const model::Scene& scene, const model::QaRecord* qa,
                       const model::Trace* trace, const FigureOptions& opt);
Figure build_scores_figure(const model::Scene& scene, const model::QaRecord* qa,
                           const model::Trace* trace, const FigureOptions& opt);
Figure build_alpha_figure(const model::Scene& scene, const model::QaRecord* qa,
                          const model::Trace* trace, const FigureOptions& opt);
Figure build_beta_figure(const model::Scene& scene, const model::QaRecord* qa,
                         const model::Trace* trace, const FigureOptions& opt);
// scene | qa / scores | alpha... as a 2x2 sheet: qa, scores, alpha, beta, with one colour
// scale per quantity shared by all panels that show it.
Figure build_composite(const model::Scene& scene, const model::QaRecord* qa,
                       const model::Trace* trace, const FigureOptions& opt);

// Dispatch on the kind.
Figure build_figure(FigureKind kind, const model::Scene& scene, const model::QaRecord* qa,
                    const model::Trace* trace, const FigureOptions& opt);

// Throws std::invalid_argument when `trace` does not belong to this scan and record (its
// qa_id is not "<scene.sample_token>/..." or differs from qa->id) or is malformed
// (token_c / token_a lengths, beta_index or j_star out of range, non-finite values).
void check_trace(const model::Trace& trace, const model::Scene& scene, const model::QaRecord* qa);

}  // namespace viz
