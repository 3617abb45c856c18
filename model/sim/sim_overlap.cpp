// Keeps the simulated world physical: an actor whose footprint overlaps the ego, an
// earlier actor or a background solid in any keyframe is dropped, so that every box
// holds only its own LiDAR returns.
#include <cmath>
#include <vector>

#include "model/sim/sim_build.h"

namespace model {

namespace {

struct Rect {  // oriented BEV rectangle
  double cx, cy, c, s, hl, hw, radius;
};

Rect make_rect(double cx, double cy, double yaw, double hl, double hw) {
  return {cx, cy, std::cos(yaw), std::sin(yaw), hl, hw, std::hypot(hl, hw)};
}

// Separating-axis test of two oriented rectangles, each grown by `margin`.
bool rects_overlap(const Rect& a, const Rect& b, double margin) {
  const double dx = b.cx - a.cx, dy = b.cy - a.cy;
  if (dx * dx + dy * dy > (a.radius + b.radius + 2 * margin) * (a.radius + b.radius + 2 * margin)) return false;
  const double axes[4][2] = {{a.c, a.s}, {-a.s, a.c}, {b.c, b.s}, {-b.s, b.c}};
  for (const auto& ax : axes) {
    const double ra = a.hl * std::fabs(a.c * ax[0] + a.s * ax[1]) + a.hw * std::fabs(-a.s * ax[0] + a.c * ax[1]);
    const double rb = b.hl * std::fabs(b.c * ax[0] + b.s * ax[1]) + b.hw * std::fabs(-b.s * ax[0] + b.c * ax[1]);
    if (std::fabs(dx * ax[0] + dy * ax[1]) > ra + rb + 2 * margin) return false;
  }
  return true;
}

Rect actor_rect(const SimActor& a, double t) {
  return make_rect(a.u0 + a.vu * t, a.v0 + a.vv * t, a.yaw, a.l / 2, a.w / 2);
}

// Background solids that stand on the ground where an actor could be; tree crowns are
// above head height and sidewalk slabs are walked on, so both are left out.
bool solid_blocks(const SimSolid& s) { return !s.walkable && s.z0 < 0.5; }

Rect solid_rect(const SimSolid& s) {
  return make_rect(s.cx, s.cy, s.shape == SimShape::box ? s.yaw : 0.0, s.hx, s.shape == SimShape::box ? s.hy : s.hx);
}

}  // namespace

void remove_overlaps(SimWorld& w) {
  constexpr double kMargin = 0.05;
  const int frames = w.frames > 0 ? w.frames : 1;
  std::vector<Rect> statics;
  for (const SimSolid& s : w.statics)
    if (solid_blocks(s)) statics.push_back(solid_rect(s));
  std::vector<std::vector<Rect>> kept;  // per kept actor, its rectangle per frame
  std::vector<SimActor> out;
  std::vector<Rect> ego(frames);
  for (int f = 0; f < frames; ++f)
    ego[f] = make_rect(w.ego_u0 + w.ego_speed * f * w.dt + 1.5, w.ego_v, 0.0, 2.55, 1.1);
  for (SimActor& a : w.actors) {
    std::vector<Rect> rects(frames);
    for (int f = 0; f < frames; ++f) rects[f] = actor_rect(a, f * w.dt);
    bool ok = true;
    for (int f = 0; ok && f < frames; ++f) ok = !rects_overlap(rects[f], ego[f], 0.2);
    const bool moving = a.vu != 0 || a.vv != 0;
    for (size_t k = 0; ok && k < statics.size(); ++k) {
      if (!moving) {
        ok = !rects_overlap(rects[0], statics[k], kMargin);
        continue;
      }
      for (int f = 0; ok && f < frames; ++f) ok = !rects_overlap(rects[f], statics[k], kMargin);
    }
    for (size_t k = 0; ok && k < kept.size(); ++k)
      for (int f = 0; ok && f < frames; ++f) ok = !rects_overlap(rects[f], kept[k][f], kMargin);
    if (!ok) continue;
    kept.push_back(std::move(rects));
    out.push_back(std::move(a));
  }
  w.actors = std::move(out);
}

}  // namespace model
