// Internal steps of build_sim_world, shared by the simulator's source files.
#pragma once

#include <cmath>

#include "model/sim/sim_rng.h"
#include "model/sim/sim_world.h"

namespace model {

// u range the scene must cover so that the ego sees a populated street in every frame.
struct SimSpan {
  double u_lo = -90, u_hi = 90;
};

SimSpan sim_span(const SimWorld& w);
// Buildings, walls, poles, trees and hedges along both sides of the road.
void build_background(SimWorld& w, SimRng& rng);
// Moving traffic, queues, parked rows, cyclists, pedestrians, work sites.
void build_traffic(SimWorld& w, SimRng& rng);
// Drops actors whose footprint overlaps the ego, an earlier actor or a background solid
// in any frame (so every box holds only its own returns).
void remove_overlaps(SimWorld& w);

// Appends actor `a` posed at road-frame (u, v, yaw) with velocity (vu, vv).
inline SimActor& push_actor(SimWorld& w, SimActor a, double u, double v, double yaw, double vu, double vv,
                            const char* attribute) {
  a.u0 = u, a.v0 = v, a.yaw = yaw, a.vu = vu, a.vv = vv;
  // Cycles keep their cycle.with_rider / without_rider attribute, as in nuScenes.
  if (attribute && *attribute && a.attribute.rfind("cycle.", 0) != 0) a.attribute = attribute;
  w.actors.push_back(std::move(a));
  return w.actors.back();
}

// Builders of the actor groups (sim_traffic.cpp, sim_people.cpp).
void build_vehicles(SimWorld& w, SimRng& rng);
void build_people(SimWorld& w, SimRng& rng);

// Lidarseg indices of the background.
constexpr unsigned char kSegBikeRack = 13, kSegDriveable = 24, kSegFlatOther = 25, kSegSidewalk = 26,
                        kSegTerrain = 27, kSegManmade = 28, kSegVegetation = 30;

inline SimSolid sim_box(double cx, double cy, double yaw, double hx, double hy, double z0, double z1,
                        unsigned char label, float reflect) {
  SimSolid s;
  s.shape = SimShape::box;
  s.cx = cx, s.cy = cy, s.yaw = yaw, s.hx = hx, s.hy = hy, s.z0 = z0, s.z1 = z1;
  s.label = label, s.reflect = reflect;
  return s;
}
inline SimSolid sim_cylinder(double cx, double cy, double r, double z0, double z1, unsigned char label, float reflect) {
  SimSolid s = sim_box(cx, cy, 0, r, r, z0, z1, label, reflect);
  s.shape = SimShape::cylinder;
  return s;
}
inline SimSolid sim_sphere(double cx, double cy, double cz, double r, unsigned char label, float reflect,
                           float porosity) {
  SimSolid s = sim_box(cx, cy, 0, r, r, cz - r, cz + r, label, reflect);
  s.shape = SimShape::sphere;
  s.porosity = porosity;
  return s;
}
inline bool sim_in_cross_street(const SimRoad& r, double u, double margin) {
  return r.junction && std::fabs(u - r.u_junction) < r.half_cross + margin;
}

// Background elements (sim_background.cpp, sim_furniture.cpp), road frame.
void add_tree(SimWorld& w, SimRng& rng, double u, double v);
void add_bush(SimWorld& w, SimRng& rng, double u, double v);
void add_hedge(SimWorld& w, SimRng& rng, double u_lo, double u_hi, double v, double half_depth);
void add_fence(SimWorld& w, SimRng& rng, double u_lo, double u_hi, double v);
void add_bench(SimWorld& w, SimRng& rng, double u, double v, int side);
void add_bike_rack(SimWorld& w, SimRng& rng, double u, double v);
// Poles, signs, lights, trees, benches and bollards on the sidewalk's curb strip.
void build_curb_strip(SimWorld& w, SimRng& rng, int side, const SimSpan& span);
// Raised sidewalk and cycle-track slabs (the curb is their face).
void build_walk_slabs(SimWorld& w, const SimSpan& span);
// Rows of barriers and scattered traffic cones (annotated movable objects).
void build_barriers(SimWorld& w, SimRng& rng);
// Lifts actors standing on a raised sidewalk onto it.
void settle_actors(SimWorld& w);

// Ground surface at road-frame (u, v): lidarseg index and base intensity.
unsigned char sim_ground_label(const SimRoad& road, double u, double v);
float sim_ground_reflect(const SimRoad& road, double u, double v);
// Height of the ground above the road plane at (u, v): rough terrain and verges that rise
// away from the street (the road and the sidewalks are flat; sidewalks are raised slabs).
double sim_ground_lift(const SimRoad& road, double u, double v);
// The road's vertical curve (a sag or a crest) as the ego at u_ego sees it: the ground at u
// is this much above the plane the ego stands on.
inline double sim_vertical_curve(const SimRoad& road, double u, double u_ego) {
  return road.sag * (u - u_ego) * (u - u_ego);
}
// Height of the raised sidewalks (kerb height) and whether (u, v) is on one.
constexpr double kSimKerb = 0.14;
bool sim_on_raised_walk(const SimRoad& road, double u, double v);

// Curb position of a side (-1 right, +1 left) and the outer edge of its sidewalk.
inline double sim_curb(const SimRoad& r, int side) { return side < 0 ? r.v_right : r.v_left; }
inline double sim_walk_outer(const SimRoad& r, int side) {
  return side < 0 ? r.v_right - r.track_right - r.walk_right : r.v_left + r.track_left + r.walk_left;
}

}  // namespace model
