#include "model/analysis/prl_ceiling.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace model {

namespace {

using V2 = Eigen::Vector2d;

double cross(const V2& o, const V2& a, const V2& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Andrew's monotone chain: the hull's vertices counter-clockwise, collinear points dropped.
std::vector<V2> convex_hull(std::vector<V2> p) {
  std::sort(p.begin(), p.end(), [](const V2& a, const V2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<V2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {  // lower chain
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {  // upper chain
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

double distance_to_segment(const V2& q, const V2& a, const V2& b) {
  const V2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (q - (a + t * ab)).norm();
}

}  // namespace

double distance_to_convex_hull(const std::vector<Vec2f>& pts, const std::array<double, 2>& q_xy) {
  if (pts.empty()) return kNoHull;
  std::vector<V2> p;
  p.reserve(pts.size());
  for (const auto& c : pts) p.emplace_back(c[0], c[1]);
  const std::vector<V2> h = convex_hull(std::move(p));
  const V2 q(q_xy[0], q_xy[1]);
  if (h.size() == 1) return (q - h[0]).norm();
  if (h.size() == 2) return distance_to_segment(q, h[0], h[1]);
  bool inside = true;  // counter-clockwise hull: inside means left of (or on) every edge
  double d = kNoHull;
  for (size_t i = 0; i < h.size(); ++i) {
    const V2& a = h[i];
    const V2& b = h[(i + 1) % h.size()];
    if (cross(a, b, q) < 0) inside = false;
    d = std::min(d, distance_to_segment(q, a, b));
  }
  return inside ? 0.0 : d;
}

PrlCeiling prl_ceiling(const Trace& trace, const std::array<double, 2>& target, double r_agg) {
  PrlCeiling c;
  if (trace.j_star < 0) return c;
  const int P = static_cast<int>(trace.token_c.size());
  std::vector<Vec2f> ref;
  for (int i : trace.beta_index) {
    if (i < 0 || i >= P)
      throw std::runtime_error("trace of " + trace.qa_id + ": field 'beta.index': expected indices below the " +
                               std::to_string(P) + " tokens (got " + std::to_string(i) + ")");
    ref.push_back(trace.token_c[static_cast<size_t>(i)]);
  }
  c.given_j_star = distance_to_convex_hull(ref, target);
  const double r2 = r_agg * r_agg;
  for (size_t j = 0; j < trace.proposals.size(); ++j) {
    const Vec2f& pj = trace.proposals[j].p;
    std::vector<Vec2f> nj;
    for (const Vec2f& ci : trace.token_c) {
      const double dx = static_cast<double>(ci[0]) - pj[0], dy = static_cast<double>(ci[1]) - pj[1];
      if (dx * dx + dy * dy <= r2) nj.push_back(ci);
    }
    const double d = distance_to_convex_hull(nj, target);
    if (d < c.best_proposal) c.best_proposal = d, c.best_proposal_j = static_cast<int>(j);
  }
  return c;
}

}  // namespace model
