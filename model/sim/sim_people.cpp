// People and cycles of a simulated street: pedestrians alone and in crowded groups on the
// sidewalks and crossings, cyclists on cycle tracks, bicycle racks, workers at a work site.
#include <algorithm>
#include <cmath>

#include "model/sim/sim_build.h"

namespace model {

namespace {

constexpr double kPi = 3.14159265358979323846;

const char* walker_kind(SimRng& rng) {
  const double p = rng.uniform();
  return p < 0.93 ? "pedestrian" : "child";
}

// A group of n people around (u, v) moving with (vu, vv): a loose grid, centres 0.8-1.2 m apart.
void add_group(SimWorld& w, SimRng& rng, double u, double v, int n, double vu, double vv, double across) {
  const bool moving = std::hypot(vu, vv) > 0.1;
  const double yaw_walk = std::atan2(vv, vu);
  const int rows = across >= 2.2 ? 2 : 1;
  for (int i = 0; i < n; ++i) {
    const int col = i / rows, row = i % rows;
    const double du = col * rng.uniform(0.85, 1.2) + rng.normal_clamped(0, 0.08, -0.15, 0.15);
    const double dv = (row - 0.5 * (rows - 1)) * rng.uniform(0.85, 1.1) + rng.normal_clamped(0, 0.08, -0.15, 0.15);
    SimActor p = make_sim_actor(walker_kind(rng), rng);
    const double yaw = moving ? yaw_walk + rng.normal(0, 0.1) : std::atan2(-dv, -du + 0.3) + rng.normal(0, 0.3);
    push_actor(w, p, u + du, v + dv, yaw, vu, vv, moving ? "pedestrian.moving" : "pedestrian.standing");
  }
}

void build_sidewalk(SimWorld& w, SimRng& rng, int side, const SimSpan& span, double T) {
  const SimRoad& r = w.road;
  const double inner = sim_curb(r, side) + side * (side < 0 ? r.track_right : r.track_left);
  const double walk = side < 0 ? r.walk_right : r.walk_left;
  const double lo = inner + side * 0.9, hi = inner + side * (walk - 0.45);  // clear of the curb strip
  auto band_v = [&](double t) { return lo + (hi - lo) * t; };
  const double density = w.quiet ? rng.uniform(0.01, 0.05) : rng.uniform(0.03, 0.12);  // walkers per metre
  const int singles = static_cast<int>(density * (span.u_hi - span.u_lo));
  for (int i = 0; i < singles; ++i) {
    const double t = rng.uniform();
    SimActor p = make_sim_actor(walker_kind(rng), rng);
    if (rng.chance(0.7)) {  // walking: outer half towards -u, inner half towards +u
      const int dir = t < 0.5 ? 1 : -1;
      const double speed = rng.uniform(0.9, 1.6);
      const double u = rng.uniform(span.u_lo - (dir < 0 ? 0 : speed * T), span.u_hi + (dir < 0 ? speed * T : 0));
      push_actor(w, p, u, band_v(t), dir > 0 ? 0.0 : kPi, dir * speed, 0, "pedestrian.moving");
    } else {
      push_actor(w, p, rng.uniform(span.u_lo, span.u_hi), band_v(t), rng.uniform(-kPi, kPi), 0, 0,
                 "pedestrian.standing");
    }
  }
  const int groups = w.quiet ? rng.range(0, 1) : rng.range(1, 4);
  for (int g = 0; g < groups; ++g) {
    const bool moving = rng.chance(0.5);
    const double speed = moving ? rng.uniform(0.8, 1.3) : 0.0;
    const int dir = rng.chance(0.5) ? 1 : -1;
    const double u = w.ego_u0 + rng.uniform(-40, 60);
    add_group(w, rng, u, band_v(rng.uniform(0.2, 0.8)), rng.range(2, 6), dir * speed, 0, std::fabs(hi - lo));
  }
  if (rng.chance(w.quiet ? 0.2 : 0.5)) {  // bicycle rack near the buildings: parked bikes across the sidewalk
    double u = w.ego_u0 + rng.uniform(-30, 50);
    const int n = rng.range(3, 8);
    for (int i = 0; i < n; ++i) {
      SimActor b = make_sim_actor("bicycle", rng, false);
      push_actor(w, b, u, inner + side * (walk - 0.2 - b.l / 2), kPi / 2 + rng.normal(0, 0.05), 0, 0, "");
      u += rng.uniform(0.75, 0.95);
    }
  }
  const double track = side < 0 ? r.track_right : r.track_left;
  if (track > 0) {  // cyclists on the cycle track, one direction per side, common speed
    const int dir = side < 0 ? 1 : -1;
    const double speed = rng.uniform(3, 6.5);
    double u = span.u_lo - speed * T + rng.uniform(0, 20);
    while (u < span.u_hi + speed * T) {
      SimActor c = make_sim_actor(rng.chance(0.85) ? "bicycle" : "motorcycle", rng, true);
      push_actor(w, c, u, sim_curb(r, side) + side * track / 2, dir > 0 ? 0.0 : kPi, dir * speed, 0, "");
      u += c.l + rng.uniform(4, 50);
    }
  }
}

// Pedestrians on the zebra crossings of the junction: across the main road when it has a
// red light, across the cross street (on the sidewalk lines) when it has a green one.
void build_crossings(SimWorld& w, SimRng& rng, double T) {
  const SimRoad& r = w.road;
  if (!r.junction) return;
  if (w.kind == "junction_red") {
    for (int k = -1; k <= 1; k += 2) {
      const double u = r.u_junction + k * (r.half_cross + 2.0);
      const int n = rng.range(1, 6);
      for (int i = 0; i < n; ++i) {
        const int dir = rng.chance(0.5) ? 1 : -1;
        const double speed = rng.uniform(1.0, 1.5);
        const double v = rng.uniform(r.v_right - 2, r.v_left + 2) - dir * speed * T * 0.5;
        if (rng.chance(0.3)) {
          add_group(w, rng, u - 0.5, v, rng.range(2, 4), 0, dir * speed, 2.4);
        } else {
          SimActor p = make_sim_actor(walker_kind(rng), rng);
          push_actor(w, p, u + rng.uniform(-1, 1), v, dir * kPi / 2, 0, dir * speed, "pedestrian.moving");
        }
      }
    }
  } else {
    for (int side = -1; side <= 1; side += 2) {
      const double inner = sim_curb(r, side) + side * (side < 0 ? r.track_right : r.track_left);
      const double walk = side < 0 ? r.walk_right : r.walk_left;
      const int n = rng.range(0, 4);
      for (int i = 0; i < n; ++i) {
        const int dir = rng.chance(0.5) ? 1 : -1;
        const double speed = rng.uniform(1.0, 1.5);
        SimActor p = make_sim_actor(walker_kind(rng), rng);
        push_actor(w, p, r.u_junction + rng.uniform(-r.half_cross, r.half_cross) - dir * speed * T * 0.5,
                   inner + side * rng.uniform(0.6, walk - 0.4), dir > 0 ? 0.0 : kPi, dir * speed, 0,
                   "pedestrian.moving");
      }
    }
  }
}

void build_workers(SimWorld& w, SimRng& rng) {
  std::vector<SimActor> sites;
  for (const SimActor& a : w.actors)
    if (a.category == "vehicle.construction" && a.vu == 0 && a.vv == 0) sites.push_back(a);
  for (const SimActor& c : sites) {
    const int n = rng.range(1, 4);
    for (int i = 0; i < n; ++i) {
      SimActor p = make_sim_actor("worker", rng);
      const double side = c.v0 < 0 ? -1.0 : 1.0;
      push_actor(w, p, c.u0 + rng.uniform(-c.l / 2 - 2, c.l / 2 + 2), c.v0 + side * rng.uniform(c.w / 2 + 0.6, c.w / 2 + 2.0),
                 rng.uniform(-kPi, kPi), 0, 0, "pedestrian.standing");
    }
  }
}

}  // namespace

void build_people(SimWorld& w, SimRng& rng) {
  const SimSpan span = sim_span(w);
  const double T = w.dt * (w.frames > 1 ? w.frames - 1 : 0);
  build_workers(w, rng);
  build_crossings(w, rng, T);
  for (int side = -1; side <= 1; side += 2) build_sidewalk(w, rng, side, span, T);
  // Someone stepping out between parked cars: often hidden behind them.
  for (int i = rng.range(0, 3); i > 0; --i) {
    const int side = rng.chance(0.6) ? -1 : 1;
    if (!(side < 0 ? w.road.park_right : w.road.park_left)) continue;
    SimActor p = make_sim_actor("pedestrian", rng);
    push_actor(w, p, w.ego_u0 + rng.uniform(-20, 50), sim_curb(w.road, side) - side * rng.uniform(0.4, 1.6),
               rng.uniform(-kPi, kPi), 0, 0, "pedestrian.standing");
  }
}

}  // namespace model
