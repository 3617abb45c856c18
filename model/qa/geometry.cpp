// BEV geometry of the QA rules (docs/qa_rules.md). Each test is written operation by
// operation as the rules state it (the formulas, their order and tolerances), so that an
// independent implementation of the rules decides boundary cases the same way; the cheap bounding-circle rejections in front of the exact tests are
// conservative by a margin far larger than the tolerances.
#include "model/qa/geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace model {

double quantize_coord(double v) {
  // k = floor(|v| / 0.25 + 0.5): halves away from zero, as C's round().
  double k = std::floor(std::fabs(v) / kQaBin + 0.5);
  double q = std::copysign(k * kQaBin, v);
  q = std::max(-kQaRange, std::min(kQaRange, q));
  return q == 0.0 ? 0.0 : q;  // -0.0 -> 0.0
}

std::string format_coord(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", quantize_coord(v));
  std::string s = buf;
  return s == "-0.00" ? "0.00" : s;
}

std::string format_xy(double x, double y) { return "(" + format_coord(x) + ", " + format_coord(y) + ")"; }

bool relation_holds(QaRelation rel, double dx, double dy) {
  switch (rel) {
    case QaRelation::front: return dy > 0 && dy >= 3 * std::fabs(dx);
    case QaRelation::back: return dy < 0 && -dy >= 3 * std::fabs(dx);
    case QaRelation::right: return dx > 0 && dx >= 3 * std::fabs(dy);
    case QaRelation::left: return dx < 0 && -dx >= 3 * std::fabs(dy);
  }
  return false;
}

double bev_dist(double ax, double ay, double bx, double by) { return std::hypot(ax - bx, ay - by); }

Footprint make_footprint(double x, double y, double l, double w, double yaw) {
  Footprint f;
  f.x = x;
  f.y = y;
  f.c = std::cos(yaw);
  f.s = std::sin(yaw);
  f.hl = l / 2;
  f.hw = w / 2;
  f.radius = std::hypot(f.hl, f.hw);
  return f;
}

bool segment_hits_footprint(double x0, double y0, double x1, double y1, const Footprint& f) {
  // The slab test below accepts up to kQaEps of slack in the segment parameter, i.e. at most
  // ~3 kQaEps |p1 - p0| metres; a centre farther than radius + that margin from the segment
  // cannot hit. Squared distances only: this runs for every (pair, obstacle).
  const double sx = x1 - x0, sy = y1 - y0;
  const double len2 = sx * sx + sy * sy;
  const double reach = f.radius + 1e-3 + 4 * kQaEps * std::sqrt(len2);
  if (f.x < std::min(x0, x1) - reach || f.x > std::max(x0, x1) + reach || f.y < std::min(y0, y1) - reach ||
      f.y > std::max(y0, y1) + reach)
    return false;
  double u = len2 > 0 ? ((f.x - x0) * sx + (f.y - y0) * sy) / len2 : 0.0;
  u = std::max(0.0, std::min(1.0, u));
  const double ex = f.x - (x0 + u * sx), ey = f.y - (y0 + u * sy);
  if (ex * ex + ey * ey > reach * reach) return false;

  const double c = f.c, s = f.s;
  auto local = [&](double px, double py, double* lx, double* ly) {
    const double dx = px - f.x, dy = py - f.y;
    *lx = dx * c + dy * s;
    *ly = -dx * s + dy * c;
  };
  double a[2], b[2];
  local(x0, y0, &a[0], &a[1]);
  local(x1, y1, &b[0], &b[1]);
  const double d[2] = {b[0] - a[0], b[1] - a[1]};
  const double half[2] = {f.hl, f.hw};
  double t0 = 0.0, t1 = 1.0;
  for (int axis = 0; axis < 2; ++axis) {
    if (std::fabs(d[axis]) < 1e-12) {
      if (a[axis] < -half[axis] - kQaEps || a[axis] > half[axis] + kQaEps) return false;
      continue;
    }
    double ta = (-half[axis] - a[axis]) / d[axis];
    double tb = (half[axis] - a[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1 + kQaEps) return false;
  }
  return true;
}

bool footprint_hits_rect(const Footprint& f, const Corridor& r) {
  // Quick rejection: the centre's distance to the rectangle exceeds the half diagonal.
  const double ex = std::max({r.xmin - f.x, 0.0, f.x - r.xmax});
  const double ey = std::max({r.ymin - f.y, 0.0, f.y - r.ymax});
  const double reach = f.radius + 1e-3;
  if (ex * ex + ey * ey > reach * reach) return false;

  const double c = f.c, s = f.s;
  double corners[4][2];
  const double ab[4][2] = {{f.hl, f.hw}, {-f.hl, f.hw}, {-f.hl, -f.hw}, {f.hl, -f.hw}};
  for (int i = 0; i < 4; ++i) {
    corners[i][0] = f.x + ab[i][0] * c - ab[i][1] * s;
    corners[i][1] = f.y + ab[i][0] * s + ab[i][1] * c;
  }
  const double box[4][2] = {{r.xmin, r.ymin}, {r.xmax, r.ymin}, {r.xmax, r.ymax}, {r.xmin, r.ymax}};
  const double axes[4][2] = {{1.0, 0.0}, {0.0, 1.0}, {c, s}, {-s, c}};
  for (const auto& ax : axes) {
    double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
    for (int i = 0; i < 4; ++i) {
      const double pa = corners[i][0] * ax[0] + corners[i][1] * ax[1];
      const double pb = box[i][0] * ax[0] + box[i][1] * ax[1];
      amin = std::min(amin, pa);
      amax = std::max(amax, pa);
      bmin = std::min(bmin, pb);
      bmax = std::max(bmax, pb);
    }
    if (amax < bmin - kQaEps || bmax < amin - kQaEps) return false;
  }
  return true;
}

}  // namespace model
