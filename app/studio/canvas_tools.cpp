// Hover readout and picking on the BEV canvas: what lies under a world point.
#include <cmath>
#include <cstdio>

#include "app/studio/panels.h"
#include "app/studio/studio_actions.h"

namespace app {

namespace {
std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}
}  // namespace

const model::Box* box_at(const model::Scene& scene, double wx, double wy) {
  const model::Box* best = nullptr;
  double best_area = 1e18;
  for (const auto& b : scene.boxes) {
    if (b.contains_xy(wx, wy) && b.l * b.w < best_area) {
      best = &b;
      best_area = b.l * b.w;  // the smallest box wins where boxes overlap
    }
  }
  return best;
}

HoverInfo hover_at(const AppState& s, int side, double wx, double wy, double px_per_m) {
  HoverInfo h;
  h.valid = true;
  h.x = wx;
  h.y = wy;
  if (const model::Box* b = box_at(s.data.scene, wx, wy)) {
    h.box_text = std::string(model::class_name(b->cls)) + " (" + b->category + ")  token " + b->token +
                 fmt("  pts %.0f", b->num_lidar_pts);
  }
  const model::Trace* t = side_trace(s, side);
  if (!t) return h;
  const double pick = 8.0 / px_per_m;  // 8 pixels in metres
  int best_i = -1;
  double best_d = pick;
  for (size_t i = 0; i < t->token_c.size(); ++i) {
    const double d = std::hypot(t->token_c[i][0] - wx, t->token_c[i][1] - wy);
    if (d < best_d) {
      best_d = d;
      best_i = static_cast<int>(i);
    }
  }
  if (best_i >= 0) {
    const float a = best_i < static_cast<int>(t->token_a.size()) ? t->token_a[best_i] : 0.f;
    h.token_text = "token " + std::to_string(best_i) + fmt("  a_i = %.3f", a);
    for (size_t k = 0; k < t->beta_index.size(); ++k)
      if (t->beta_index[k] == best_i && k < t->beta.size()) h.beta_text = fmt("beta_i = %.3f (in N_ref)", t->beta[k]);
  }
  int best_j = -1;
  best_d = pick * 1.5;
  for (size_t j = 0; j < t->proposals.size(); ++j) {
    const double d = std::hypot(t->proposals[j].p[0] - wx, t->proposals[j].p[1] - wy);
    if (d < best_d) {
      best_d = d;
      best_j = static_cast<int>(j);
    }
  }
  if (best_j >= 0) {
    const auto& p = t->proposals[best_j];
    h.proposal_text = "proposal j=" + std::to_string(best_j) + fmt("  alpha_j = %.3f  s_j = %.2f", p.alpha, p.s) +
                      "  |N(j)| = " + std::to_string(p.members) + (best_j == t->j_star ? "  (j*)" : "");
  }
  return h;
}

}  // namespace app
