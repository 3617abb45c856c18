// Procedural street layout (lanes, parking, cycle tracks, sidewalks, junction), the
// buildings and yards along it, and the ground surfaces (labels, intensity, terrain height).
#include <algorithm>
#include <cmath>

#include "model/sim/sim_build.h"

namespace model {

namespace {

constexpr double kPi = 3.14159265358979323846;

// A building's street face: 1-4 segments with their own setback (recesses, entrances),
// each a facade box (windows, doors, shop fronts), with an occasional low wall or fence.
void add_building(SimWorld& w, SimRng& rng, double u_mid, double width, double front, int side, double setback) {
  const double depth = rng.uniform(8, 20);
  const double height = rng.chance(0.3) ? rng.uniform(20, 45) : rng.uniform(5, 22);
  const float reflect = static_cast<float>(rng.uniform(8, 55));
  const float cell_u = static_cast<float>(rng.uniform(2.4, 4.2)), cell_z = static_cast<float>(rng.uniform(3.0, 3.8));
  const int segments = width < 10 ? 1 : rng.range(1, 4);
  const double seg_w = width / segments;
  for (int k = 0; k < segments; ++k) {
    const double recess = (k > 0 && rng.chance(0.5)) ? rng.uniform(0.4, 2.0) : 0.0;
    const double seg_h = rng.chance(0.3) ? height * rng.uniform(0.5, 1.0) : height;
    const double uc = u_mid - width / 2 + seg_w * (k + 0.5);
    const double d0 = setback + recess;
    SimSolid f = sim_box(uc, front + side * (d0 + (depth - recess) / 2), 0, seg_w / 2 - 0.03, (depth - recess) / 2, 0,
                         seg_h, kSegManmade, reflect);
    f.surface = SimSurface::facade, f.cell_u = cell_u, f.cell_z = cell_z;
    w.statics.push_back(f);
  }
}

// Buildings, yards with walls or fences, hedges, open lots and alleys behind the sidewalk.
void build_frontage(SimWorld& w, SimRng& rng, int side, const SimSpan& span) {
  const SimRoad& r = w.road;
  const double front = sim_walk_outer(r, side) + side * (rng.chance(0.5) ? rng.uniform(0.0, 2.5) : rng.uniform(2.5, 8.0));
  double u = span.u_lo - 20;
  while (u < span.u_hi + 20) {
    double width = rng.uniform(8, 30);
    double u_mid = u + width / 2;
    u += width;
    if (r.junction) {  // keep the corner plots clear of the cross street and its sidewalks
      const double cut_lo = r.u_junction - r.half_cross - std::max(r.walk_right, r.walk_left) - 1.0;
      const double cut_hi = 2 * r.u_junction - cut_lo;
      double lo = u_mid - width / 2, hi = u_mid + width / 2;
      if (hi > cut_lo && lo < cut_hi) {
        if (cut_lo - lo >= hi - cut_hi) hi = cut_lo;
        else lo = cut_hi;
        if (hi - lo < 4) continue;
        width = hi - lo, u_mid = (lo + hi) / 2;
      }
    }
    const double lo = u_mid - width / 2, hi = u_mid + width / 2;
    const double kind = rng.uniform();
    if (kind < 0.10) {  // alley
      u += rng.uniform(2, 8) - width;
      continue;
    }
    if (kind < 0.28) {  // open lot: rough terrain, bushes and a few trees, often fenced
      if (rng.chance(0.6)) add_fence(w, rng, lo + 0.3, hi - 0.3, front + side * 0.1);
      for (double t = lo + rng.uniform(1, 4); t < hi - 1; t += rng.uniform(2, 7)) {
        const double dv = rng.uniform(1.5, 14);
        if (rng.chance(0.3)) add_tree(w, rng, t, front + side * dv);
        else add_bush(w, rng, t, front + side * dv);
      }
      continue;
    }
    double setback = 0;
    if (kind < 0.45) {  // yard: a wall or a fence on the frontage, trees or a hedge, house set back
      setback = rng.uniform(4, 9);
      if (rng.chance(0.5)) {
        const double wall_h = rng.chance(0.5) ? rng.uniform(0.4, 0.9) : rng.uniform(0.9, 2.4);
        w.statics.push_back(sim_box(u_mid, front + side * 0.15, 0, width / 2 - 0.1, 0.15, 0, wall_h, kSegManmade,
                                    static_cast<float>(rng.uniform(15, 40))));
      } else {
        add_fence(w, rng, lo + 0.1, hi - 0.1, front + side * 0.1);
      }
      if (rng.chance(0.6)) {
        for (double t = lo + 2; t < hi - 1; t += rng.uniform(4, 8)) {
          if (rng.chance(0.6)) add_tree(w, rng, t, front + side * (setback * 0.5 + 0.3));
          else add_bush(w, rng, t, front + side * rng.uniform(1.0, setback - 1.0));
        }
      } else {
        add_hedge(w, rng, lo + 0.5, hi - 0.5, front + side * 1.2, 0.5);
      }
    } else if (kind < 0.57) {  // hedge or low wall in front of the building
      setback = rng.uniform(1.2, 2.5);
      if (rng.chance(0.7)) {
        add_hedge(w, rng, lo + 0.3, hi - 0.3, front + side * 0.45, 0.4);
      } else {
        w.statics.push_back(sim_box(u_mid, front + side * 0.2, 0, width / 2 - 0.3, 0.2, 0, rng.uniform(0.4, 0.8),
                                    kSegManmade, static_cast<float>(rng.uniform(15, 40))));
      }
    } else if (rng.chance(0.25)) {  // bushes along the facade
      setback = rng.uniform(0.8, 2.0);
      for (double t = lo + 1; t < hi - 1; t += rng.uniform(1.5, 4)) add_bush(w, rng, t, front + side * 0.5);
    }
    const double gap = rng.chance(0.3) ? rng.uniform(0.5, 3) : 0.05;
    add_building(w, rng, u_mid, width - gap, front, side, setback);
  }
}

}  // namespace

SimSpan sim_span(const SimWorld& w) {
  SimSpan s;
  s.u_lo = w.ego_u0 - 95;
  s.u_hi = w.ego_u0 + 95 + w.ego_speed * w.dt * (w.frames > 0 ? w.frames - 1 : 0);
  return s;
}

void build_background(SimWorld& w, SimRng& rng) {
  const SimSpan span = sim_span(w);
  for (int side = -1; side <= 1; side += 2) {
    build_curb_strip(w, rng, side, span);
    build_frontage(w, rng, side, span);
  }
  build_walk_slabs(w, span);
  // Everything stands on the ground where it is (the crown, a rising verge).
  for (SimSolid& s : w.statics) {
    const double lift = sim_ground_lift(w.road, s.cx, s.cy);
    s.z0 += lift, s.z1 += lift;
  }
}

unsigned char sim_ground_label(const SimRoad& r, double u, double v) {
  if (v >= r.v_right && v <= r.v_left) return kSegDriveable;
  if (sim_in_cross_street(r, u, 0)) return kSegDriveable;
  const int side = v < 0 ? -1 : 1;
  const double d = (v - sim_curb(r, side)) * side;
  const double track = side < 0 ? r.track_right : r.track_left;
  const double walk = side < 0 ? r.walk_right : r.walk_left;
  if (d <= track) return kSegFlatOther;
  if (d <= track + walk) return kSegSidewalk;
  if (sim_in_cross_street(r, u, walk)) return kSegSidewalk;
  return kSegTerrain;
}

float sim_ground_reflect(const SimRoad& r, double u, double v) {
  const unsigned char label = sim_ground_label(r, u, v);
  if (label != kSegDriveable) return label == kSegSidewalk ? 26.f : (label == kSegFlatOther ? 20.f : 14.f);
  // Paint: lane lines dashed 3 m in 9 m, a double centre line, stop lines and zebra stripes.
  for (double dv : r.dashed_v)
    if (std::fabs(v - dv) < 0.08 && std::fmod(std::fabs(u) + 1000.0, 9.0) < 3.0) return 70.f;
  if (std::fabs(v) < 0.22 && std::fabs(v) > 0.06) return 70.f;
  if (r.junction) {
    const double du = std::fabs(u - r.u_junction) - r.half_cross;
    if (du > 0.5 && du < 3.5 && v > r.v_right && v < r.v_left && std::fmod(v + 1000.0, 1.0) < 0.5) return 80.f;
    if (du > 4.0 && du < 4.4) return 75.f;
  }
  return 14.f;
}

bool sim_on_raised_walk(const SimRoad& r, double u, double v) {
  const unsigned char label = sim_ground_label(r, u, v);
  return label == kSegSidewalk || label == kSegFlatOther;
}

double sim_ground_lift(const SimRoad& r, double u, double v) {
  // The road's crown: it falls from the centre line to the curbs (drainage), measured from
  // the ego's lane; beyond the curbs the ground keeps the curb's level.
  const double vc = std::clamp(v, r.v_right, r.v_left);
  const double crown = -r.crown * (std::fabs(vc) - std::fabs(r.crown_ref));
  if (sim_ground_label(r, u, v) != kSegTerrain) return crown;
  const int side = v < 0 ? -1 : 1;
  const double beyond = std::max(0.0, (v - sim_walk_outer(r, side)) * side);
  // Bumps: a few incommensurate waves, smooth over a metre, zero mean.
  const double bumps = r.roughness * (0.6 * std::sin(1.7 * u + 0.3 * v) * std::sin(1.3 * v - 0.4 * u) +
                                      0.4 * std::sin(0.53 * u + 2.1) * std::cos(0.71 * v + 0.7));
  return crown + std::min(1.2, r.verge_slope * beyond) + bumps;
}

SimWorld build_sim_world(uint64_t seed, int scene_index, int frames) {
  SimRng rng(sim_mix(sim_mix(seed, sim_tag("scene")), static_cast<uint64_t>(scene_index)));
  SimWorld w;
  w.scene_index = scene_index;
  w.frames = frames;
  const double pk = rng.uniform();
  w.kind = pk < 0.45 ? "street" : (pk < 0.75 ? "junction_red" : "junction_green");

  SimRoad& r = w.road;
  const double pl = rng.uniform();
  r.lanes_same = pl < 0.12 ? 1 : (pl < 0.65 ? 2 : 3);
  const double po = rng.uniform();
  r.lanes_opp = po < 0.5 ? 1 : (po < 0.9 ? 2 : 3);
  r.park_right = rng.chance(0.65);
  r.park_left = rng.chance(0.4);
  r.v_right = -r.lanes_same * r.lane_width - (r.park_right ? 2.5 : 0.0);
  r.v_left = r.lanes_opp * r.lane_width + (r.park_left ? 2.5 : 0.0);
  r.track_right = rng.chance(0.4) ? 1.8 : 0.0;
  r.track_left = rng.chance(0.3) ? 1.8 : 0.0;
  r.walk_right = rng.uniform(2.5, 5.0);
  r.walk_left = rng.uniform(2.5, 5.0);
  for (int j = 1; j < r.lanes_same; ++j) r.dashed_v.push_back(-j * r.lane_width);
  for (int j = 1; j < r.lanes_opp; ++j) r.dashed_v.push_back(j * r.lane_width);
  if (w.kind != "street") {
    r.junction = true;
    r.u_junction = rng.uniform(24, 55);
    r.half_cross = rng.uniform(6.0, 8.5);
  }

  // Lane 0 is next to the centre line, lanes_same - 1 along the curb; the ego keeps off the
  // curb lane more often than not, as through traffic does.
  const int ego_lane = r.lanes_same == 1 || rng.chance(0.65) ? rng.range(0, std::max(0, r.lanes_same - 2))
                                                             : r.lanes_same - 1;
  w.ego_v = -(ego_lane + 0.5) * r.lane_width + rng.normal_clamped(0, 0.12, -0.3, 0.3);
  w.ego_u0 = 0;
  w.ego_speed = w.kind == "junction_red" ? rng.uniform(0.0, 4.0) : rng.uniform(3.0, 12.5);
  w.ego_wobble = rng.uniform(0.0, 0.006);
  w.ego_wobble_phase = rng.uniform(0, 2 * kPi);
  w.theta0 = rng.uniform(-kPi, kPi);
  w.gx0 = rng.uniform(300, 2000);
  w.gy0 = rng.uniform(600, 1800);

  w.quiet = rng.chance(0.25);
  r.crown = rng.uniform(0.0, 0.05);
  r.sag = rng.chance(0.7) ? rng.uniform(-6e-4, 6e-4) : 0.0;
  r.crown_ref = std::clamp(w.ego_v, r.v_right, r.v_left);
  r.verge_slope = rng.chance(0.4) ? rng.uniform(0.02, 0.15) : 0.0;
  r.roughness = rng.uniform(0.01, 0.08);

  build_background(w, rng);
  build_traffic(w, rng);
  build_barriers(w, rng);
  remove_overlaps(w);
  settle_actors(w);
  return w;
}

}  // namespace model
