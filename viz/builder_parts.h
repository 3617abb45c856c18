// Internal to viz/: what the figure kinds share besides the layers (bev_layers.h): the
// question and answer text, the views, and the one-panel figure.
#pragma once

#include <string>
#include <vector>

#include "viz/bev_layers.h"
#include "viz/figure_builders.h"

namespace viz::parts {

// "Q: ... " / "A: ..." text of a record; the prediction line of a trace.
std::string question_title(const model::QaRecord& qa);
std::string answer_line(const model::QaRecord& qa, const model::Trace* t);

// Half-width of the whole-scan square in metres, and the range rings' reach over it.
constexpr float kScanHalfExtent = 54.0f;
inline float range_ring_reach(float half) { return half * 1.42f; }

// A square view centred on `c` with half-width `half` (opt.extent_m wins when set).
View square_view(Vec2 c, float half, const FigureOptions& opt);
// A view holding every point of `pts` with `pad` metres around, at least `min_half`.
View fit_view(const std::vector<Vec2>& pts, float pad, float min_half, const FigureOptions& opt);

Figure single(Panel p, const FigureOptions& opt);

// The scan in grey as context (layers.points), and the object-like points over it
// (layers.objectness): the background of the qa, scores, alpha, beta and composite panels.
void add_scan_context(Panel& p, const model::Scene& scene, const FigureOptions& opt, const LayerStyle& st);

}  // namespace viz::parts
