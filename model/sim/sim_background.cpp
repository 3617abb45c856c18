// Street clutter: trees with irregular porous canopies, bushes, hedges, fences, benches,
// bicycle racks, poles, signs and traffic lights, bollards, the raised sidewalks, and the
// annotated barriers and traffic cones. Everything a real street has that is no QA object.
#include <algorithm>
#include <cmath>

#include "model/sim/sim_build.h"

namespace model {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

void add_tree(SimWorld& w, SimRng& rng, double u, double v) {
  const double crown_r = rng.uniform(1.2, 2.8);
  const double crown_bottom = rng.uniform(2.2, 3.6);
  const double cz = crown_bottom + crown_r;
  w.statics.push_back(sim_cylinder(u, v, rng.uniform(0.1, 0.25), 0, cz, kSegVegetation,
                                   static_cast<float>(rng.uniform(8, 18))));
  // The canopy: a few overlapping blobs around the crown centre, each letting rays through.
  const int blobs = rng.range(3, 6);
  const float reflect = static_cast<float>(rng.uniform(5, 15));
  for (int i = 0; i < blobs; ++i) {
    const double a = rng.uniform(0, 2 * kPi), d = crown_r * rng.uniform(0.0, 0.55);
    const double r = crown_r * rng.uniform(0.45, 0.75);
    const double z = std::max(crown_bottom + r, cz + crown_r * rng.uniform(-0.35, 0.35));
    w.statics.push_back(sim_sphere(u + d * std::cos(a), v + d * std::sin(a), z, r, kSegVegetation, reflect,
                                   static_cast<float>(rng.uniform(0.3, 0.55))));
  }
}

void add_bush(SimWorld& w, SimRng& rng, double u, double v) {
  const int blobs = rng.range(1, 3);
  const float reflect = static_cast<float>(rng.uniform(6, 16));
  for (int i = 0; i < blobs; ++i) {
    const double r = rng.uniform(0.35, 0.9);
    w.statics.push_back(sim_sphere(u + rng.uniform(-0.5, 0.5), v + rng.uniform(-0.4, 0.4), 0.6 * r, r, kSegVegetation,
                                   reflect, static_cast<float>(rng.uniform(0.1, 0.3))));
  }
}

void add_hedge(SimWorld& w, SimRng& rng, double u_lo, double u_hi, double v, double half_depth) {
  // Segments of uneven height: clipped hedges are never one box.
  const float reflect = static_cast<float>(rng.uniform(8, 16));
  const double base_h = rng.uniform(0.7, 1.6);
  for (double u = u_lo; u < u_hi - 0.2;) {
    const double len = std::min(u_hi - u, rng.uniform(1.5, 4.0));
    SimSolid s = sim_box(u + len / 2, v + rng.uniform(-0.08, 0.08), 0, len / 2, half_depth, 0,
                         base_h + rng.uniform(-0.15, 0.15), kSegVegetation, reflect);
    s.porosity = 0.12f;
    w.statics.push_back(s);
    u += len;
  }
}

void add_fence(SimWorld& w, SimRng& rng, double u_lo, double u_hi, double v) {
  // A mesh or railing (rays pass between the bars) on posts every 2.5 m.
  const double h = rng.uniform(1.1, 2.2);
  const float reflect = static_cast<float>(rng.uniform(20, 60));
  SimSolid mesh = sim_box(0.5 * (u_lo + u_hi), v, 0, 0.5 * (u_hi - u_lo), 0.03, 0.05, h, kSegManmade, reflect);
  mesh.porosity = static_cast<float>(rng.uniform(0.4, 0.7));
  w.statics.push_back(mesh);
  for (double u = u_lo; u <= u_hi + 1e-6; u += 2.5)
    w.statics.push_back(sim_cylinder(u, v, 0.04, 0, h + 0.05, kSegManmade, reflect));
}

void add_bench(SimWorld& w, SimRng& rng, double u, double v, int side) {
  const double len = rng.uniform(1.4, 2.2);
  const float reflect = static_cast<float>(rng.uniform(15, 40));
  // Seat, and a back rest on the building side.
  w.statics.push_back(sim_box(u, v, 0, len / 2, 0.22, 0.38, 0.48, kSegManmade, reflect));
  w.statics.push_back(sim_box(u, v + side * 0.22, 0, len / 2, 0.04, 0.48, 0.9, kSegManmade, reflect));
  for (int k = -1; k <= 1; k += 2) w.statics.push_back(sim_box(u + k * (len / 2 - 0.1), v, 0, 0.04, 0.2, 0, 0.38, kSegManmade, reflect));
}

void add_bike_rack(SimWorld& w, SimRng& rng, double u, double v) {
  // Inverted-U stands (static_object.bicycle_rack), 0.8-1 m apart, across the sidewalk.
  const int n = rng.range(2, 5);
  for (int i = 0; i < n; ++i)
    w.statics.push_back(sim_box(u + i * rng.uniform(0.8, 1.0), v, 0, 0.03, 0.35, 0, 0.8, kSegBikeRack, 45));
}

void build_curb_strip(SimWorld& w, SimRng& rng, int side, const SimSpan& span) {
  const SimRoad& r = w.road;
  const double track = side < 0 ? r.track_right : r.track_left;
  const double walk = side < 0 ? r.walk_right : r.walk_left;
  const double v = sim_curb(r, side) + side * (track + 0.45);
  double u = span.u_lo + rng.uniform(0, 8);
  while (u < span.u_hi) {
    if (!sim_in_cross_street(r, u, 1.5)) {
      const double p = rng.uniform();
      if (p < 0.30) {  // street light
        const double hgt = rng.uniform(6, 9);
        w.statics.push_back(sim_cylinder(u, v, 0.12, 0, hgt, kSegManmade, static_cast<float>(rng.uniform(30, 60))));
        w.statics.push_back(sim_box(u, v - side * 0.8, 0, 0.3, 0.8, hgt - 0.25, hgt, kSegManmade, 40));
      } else if (p < 0.45) {  // sign post: a plate, sometimes two
        w.statics.push_back(sim_cylinder(u, v, 0.05, 0, 2.8, kSegManmade, 40));
        const float paint = static_cast<float>(rng.uniform(100, 220));
        w.statics.push_back(sim_box(u, v, 0, 0.03, 0.35, 2.0, 2.7, kSegManmade, paint));
        if (rng.chance(0.3)) w.statics.push_back(sim_box(u, v, 0, 0.03, 0.3, 1.4, 1.9, kSegManmade, paint));
      } else if (p < 0.76) {
        add_tree(w, rng, u, v);
      } else if (p < 0.82) {  // bollards at the kerb
        for (int i = 0; i < rng.range(2, 5); ++i)
          w.statics.push_back(sim_cylinder(u + 1.5 * i, v - side * 0.15, 0.08, 0, 0.95, kSegManmade, 60));
      } else if (p < 0.87) {
        add_bush(w, rng, u, v);
      } else if (p < 0.91 && walk > 3.0) {
        add_bench(w, rng, u, v + side * 0.6, side);
      } else if (p < 0.94 && walk > 3.2) {
        add_bike_rack(w, rng, u, v + side * 0.9);
      } else if (p < 0.97) {  // utility pole with a cabinet
        w.statics.push_back(sim_cylinder(u, v, 0.15, 0, rng.uniform(7, 10), kSegManmade, 25));
        w.statics.push_back(sim_box(u + 0.6, v, 0, 0.35, 0.2, 0, 1.3, kSegManmade, 35));
      }
    }
    u += rng.uniform(5, 14);
  }
  if (r.junction) {  // traffic lights at the four corners: a pole, heads and an arm over the road
    for (int k = -1; k <= 1; k += 2) {
      const double uc = r.u_junction + k * (r.half_cross + 0.6);
      w.statics.push_back(sim_cylinder(uc, v, 0.1, 0, 5.5, kSegManmade, 45));
      w.statics.push_back(sim_box(uc, v, 0, 0.2, 0.2, 3.5, 4.5, kSegManmade, 35));
      const double arm = rng.uniform(3, 6);
      w.statics.push_back(sim_box(uc, v - side * arm / 2, 0, 0.06, arm / 2, 5.3, 5.45, kSegManmade, 45));
      w.statics.push_back(sim_box(uc, v - side * arm, 0, 0.2, 0.2, 4.4, 5.3, kSegManmade, 35));
    }
  }
}

void build_walk_slabs(SimWorld& w, const SimSpan& span) {
  const SimRoad& r = w.road;
  auto slab = [&](double u0, double u1, double v0, double v1, unsigned char label, float reflect) {
    if (u1 - u0 < 0.2 || std::fabs(v1 - v0) < 0.05) return;
    SimSolid s = sim_box(0.5 * (u0 + u1), 0.5 * (v0 + v1), 0, 0.5 * (u1 - u0), 0.5 * std::fabs(v1 - v0), 0, kSimKerb,
                         label, reflect);
    s.walkable = true;
    w.statics.push_back(s);
  };
  const double lo = span.u_lo - 25, hi = span.u_hi + 25;
  for (int side = -1; side <= 1; side += 2) {
    const double curb = sim_curb(r, side), track = side < 0 ? r.track_right : r.track_left;
    const double walk = side < 0 ? r.walk_right : r.walk_left, outer = sim_walk_outer(r, side);
    auto both = [&](double u0, double u1) {
      slab(u0, u1, curb, curb + side * track, kSegFlatOther, 20);
      slab(u0, u1, curb + side * track, outer, kSegSidewalk, 26);
    };
    if (!r.junction) {
      both(lo, hi);
      continue;
    }
    const double a = r.u_junction - r.half_cross, b = r.u_junction + r.half_cross;
    both(lo, a), both(b, hi);
    // The corner sidewalks along the cross street.
    slab(a - walk, a, outer, outer + side * 60, kSegSidewalk, 26);
    slab(b, b + walk, outer, outer + side * 60, kSegSidewalk, 26);
  }
}

void build_barriers(SimWorld& w, SimRng& rng) {
  const SimRoad& r = w.road;
  if (rng.chance(0.45)) {  // a row of barriers along a kerb, a median or a closed-off sidewalk
    const int side = rng.chance(0.5) ? -1 : 1;
    const double where = rng.uniform();
    const double v = where < 0.5 ? sim_curb(r, side) + side * rng.uniform(0.3, 1.0)
                                 : (where < 0.75 ? rng.uniform(-0.3, 0.3) : sim_walk_outer(r, side) - side * 0.5);
    const bool curb_side = where < 0.5 || where >= 0.75;
    double u = w.ego_u0 + rng.uniform(-40, 55);
    // Calibrated on the real keyframe (docs/realism.md): its row of 25 jersey barriers stands end
    // to end, and their points are as dark as a car's (median intensity 11 against 61 for the
    // bright plastic barriers this world had alone). Most rows are concrete; a quarter are plastic
    // with reflective stripes. A jersey barrier has a wide foot and a narrow top.
    const bool concrete = rng.chance(0.75);
    const double reflect = sim_barrier_reflect(rng, concrete);
    const int n = rng.range(4, 28);
    const bool end_to_end = rng.chance(0.5);
    const double pitch = end_to_end ? 0.0 : rng.uniform(1.0, 3.0);
    for (int i = 0; i < n; ++i) {
      SimActor b = make_sim_actor("barrier", rng);
      b.reflect = static_cast<float>(reflect * rng.uniform(0.8, 1.25));
      const double step = end_to_end ? b.l + 0.05 : pitch;
      b.l = std::min(b.l, step - 0.05);
      shape_sim_barrier(b, concrete);
      if (!sim_in_cross_street(r, u, 2))
        push_actor(w, b, u, v + (curb_side ? 0.0 : rng.uniform(-0.05, 0.05)), rng.normal(0, 0.03), 0, 0, "");
      u += step;
    }
  }
  for (int i = rng.range(0, 4); i > 0; --i) {  // stray cones at the kerbs
    const int side = rng.chance(0.5) ? -1 : 1;
    SimActor c = make_sim_actor("cone", rng);
    push_actor(w, c, w.ego_u0 + rng.uniform(-20, 50), sim_curb(r, side) - side * rng.uniform(0.3, 1.2), 0, 0, 0, "");
  }
}

void settle_actors(SimWorld& w) {
  for (SimActor& a : w.actors) {
    a.z_base = sim_ground_lift(w.road, a.u0, a.v0);
    // On a sidewalk: on its slab; crossers step down onto the road, so they stay at its level.
    if (a.vv == 0 && sim_on_raised_walk(w.road, a.u0, a.v0)) a.z_base += kSimKerb;
  }
}

}  // namespace model
