// Vehicles of a simulated street: lane flows in both directions (the ego's lane keeps a
// fixed headway), queues at a red light, cross traffic, parked rows, bus stops, work sites.
#include <algorithm>
#include <cmath>

#include "model/sim/sim_build.h"

namespace model {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEgoFront = 3.9, kEgoRear = 0.9;  // bumpers from the rear axle

// A lane's density: gap range between consecutive vehicles (m), or none at all.
struct Density {
  bool empty = false;
  double gap_lo = 10, gap_hi = 30;
};

Density draw_density(SimRng& rng, bool quiet) {
  const double p = rng.uniform();
  if (quiet) return p < 0.5 ? Density{true, 0, 0} : Density{false, 60, 160};
  if (p < 0.20) return {true, 0, 0};
  if (p < 0.40) return {false, 5, 18};
  if (p < 0.65) return {false, 18, 50};
  return {false, 50, 140};
}

// One moving-lane vehicle kind; trailer combos come back as "truck+trailer".
std::string draw_flow_kind(SimRng& rng, bool curb_lane) {
  const double p = rng.uniform();
  if (p < 0.68) return "car";
  if (p < 0.77) return "truck";
  if (p < 0.82) return "bus";
  if (p < 0.88) return "truck+trailer";
  if (p < 0.94) return "motorcycle";
  if (p < 0.96) return "construction";
  return curb_lane ? "bicycle" : "car";
}

// Places a vehicle (or a tractor with its trailer) whose body starts at u = lo and extends
// towards +u; returns the length used. dir = +1 drives along +u, -1 against it.
double place_vehicle(SimWorld& w, SimRng& rng, const std::string& kind, double lo, double v, int dir, double speed,
                     const char* attribute) {
  const double yaw = (dir > 0 ? 0.0 : kPi) + rng.normal_clamped(0, 0.012, -0.03, 0.03);
  const double vu = dir * speed;
  if (kind == "truck+trailer") {
    SimActor trailer = make_sim_actor("trailer", rng);
    SimActor tractor = make_sim_actor("truck", rng);
    tractor.l = rng.uniform(5.2, 6.4);
    tractor.parts = {SimPart{0, 0, tractor.l / 2, tractor.w / 2, 0, tractor.h}};
    const double gap = 0.4;
    // The trailer is behind the tractor: at low u when driving along +u.
    const SimActor& first = dir > 0 ? trailer : tractor;
    const SimActor& second = dir > 0 ? tractor : trailer;
    push_actor(w, first, lo + first.l / 2, v, yaw, vu, 0, attribute);
    push_actor(w, second, lo + first.l + gap + second.l / 2, v, yaw, vu, 0, attribute);
    return trailer.l + gap + tractor.l;
  }
  SimActor a = make_sim_actor(kind, rng);
  double dv = rng.normal_clamped(0, 0.15, -0.35, 0.35);
  if (kind == "bicycle" || kind == "motorcycle") dv = -dir * rng.uniform(0.4, 1.0);  // keeps to the right
  push_actor(w, a, lo + a.l / 2, v + dv, yaw, vu, 0, attribute);
  return a.l;
}

// Fills a lane with moving vehicles whose bodies start (t = 0) in [u_a, u_b]; the first
// one starts exactly at u_a when first_exact, else after a random gap.
void fill_lane(SimWorld& w, SimRng& rng, double v, int dir, double speed, double u_a, double u_b, const Density& d,
               bool curb_lane, bool first_exact = false) {
  if (d.empty) return;
  double u = u_a + (first_exact ? 0.0 : rng.uniform(0, d.gap_hi));
  const char* attribute = speed > 0.2 ? "vehicle.moving" : "vehicle.stopped";
  while (u < u_b) {
    const double len = place_vehicle(w, rng, draw_flow_kind(rng, curb_lane), u, v, dir, speed, attribute);
    u += len + rng.uniform(d.gap_lo, d.gap_hi);
  }
}

// A stopped queue behind a stop line: first front at `front`, extending against dir.
// Returns the rear of the last vehicle (the queue tail), or `front` when it is empty.
double fill_queue(SimWorld& w, SimRng& rng, double v, int dir, double front, int count, double limit) {
  double u = front;
  for (int i = 0; i < count; ++i) {
    const double p = rng.uniform();
    const std::string kind = p < 0.78 ? "car" : (p < 0.88 ? "truck" : (p < 0.94 ? "bus" : "motorcycle"));
    SimActor a = make_sim_actor(kind, rng);
    const double rear = u - dir * a.l;
    if ((rear - limit) * dir < 0) break;
    const double yaw = (dir > 0 ? 0.0 : kPi) + rng.normal_clamped(0, 0.01, -0.03, 0.03);
    push_actor(w, a, u - dir * a.l / 2, v + rng.normal_clamped(0, 0.12, -0.3, 0.3), yaw, 0, 0, "vehicle.stopped");
    u = rear - dir * rng.uniform(1.2, 3.2);
  }
  return u;
}

void build_parked_rows(SimWorld& w, SimRng& rng, int side, const SimSpan& span) {
  const SimRoad& r = w.road;
  if (!(side < 0 ? r.park_right : r.park_left)) return;
  const double v = sim_curb(r, side) - side * 1.25;
  const double yaw0 = side < 0 ? 0.0 : kPi;
  double u = span.u_lo + rng.uniform(0, 6);
  const double p_empty = w.quiet ? rng.uniform(0.85, 0.98) : rng.uniform(0.1, 0.7);
  // A no-parking stretch (driveway, hydrant, loading zone) near the ego now and then.
  const bool clear_zone = rng.chance(0.45);
  const double clear_lo = w.ego_u0 + rng.uniform(-30, -10);
  const double clear_hi = span.u_hi - 95 + rng.uniform(25, 60);  // past where the ego will be
  while (u < span.u_hi) {
    if (r.junction && std::fabs(u - r.u_junction) < r.half_cross + 8) {
      u += 2;
      continue;
    }
    if (clear_zone && u + 6 > clear_lo && u < clear_hi) {
      u = clear_hi;
      continue;
    }
    if (rng.chance(p_empty)) {
      u += rng.uniform(3, 10);
      continue;
    }
    const double p = rng.uniform();
    const std::string kind =
        p < 0.78 ? "car" : (p < 0.87 ? "truck" : (p < 0.92 ? "trailer" : (p < 0.95 ? "bus" : "motorcycle")));
    SimActor a = make_sim_actor(kind, rng, false);
    const double dv = (kind == "motorcycle" ? 0.6 : 0.0) * side + rng.normal_clamped(0, 0.1, -0.25, 0.25);
    push_actor(w, a, u + a.l / 2, v + dv, yaw0 + rng.normal_clamped(0, 0.03, -0.08, 0.08), 0, 0,
               kind == "bus" ? "vehicle.stopped" : "vehicle.parked");
    u += a.l + rng.uniform(0.6, 2.8);
  }
}

// Construction vehicle with barriers, cones and (in sim_people.cpp) workers nearby.
void build_work_site(SimWorld& w, SimRng& rng) {
  const SimRoad& r = w.road;
  const int side = rng.chance(0.6) ? -1 : 1;
  const bool park = side < 0 ? r.park_right : r.park_left;
  const double v = park ? sim_curb(r, side) - side * 1.3 : sim_curb(r, side) - side * 1.75;
  double u = w.ego_u0 + rng.uniform(-15, 45);
  if (r.junction && std::fabs(u - r.u_junction) < r.half_cross + 14) u = r.u_junction - r.half_cross - 16 - rng.uniform(0, 10);
  SimActor c = make_sim_actor("construction", rng);
  push_actor(w, c, u, v, (side < 0 ? 0.0 : kPi) + rng.normal(0, 0.05), 0, 0, "vehicle.parked");
  // Barriers along the lane side of the site, cones at both ends.
  const double vb = v + side * (c.w / 2 + 0.9);
  for (double ub = u - c.l / 2 - 2; ub < u + c.l / 2 + 2; ub += 2.6) {
    SimActor b = make_sim_actor("barrier", rng);
    push_actor(w, b, ub, vb, rng.normal(0, 0.03), 0, 0, "");
  }
  for (int k = -1; k <= 1; k += 2) {
    for (int i = 0; i < 3; ++i) {
      SimActor cone = make_sim_actor("cone", rng);
      push_actor(w, cone, u + k * (c.l / 2 + 4 + 1.5 * i), v + side * (0.4 * i), 0, 0, 0, "");
    }
  }
}

}  // namespace

void build_vehicles(SimWorld& w, SimRng& rng) {
  SimRoad& r = w.road;
  const SimSpan span = sim_span(w);
  const double T = w.dt * (w.frames > 1 ? w.frames - 1 : 0);
  const int ego_lane = std::clamp(static_cast<int>(std::floor(-w.ego_v / r.lane_width)), 0, r.lanes_same - 1);
  const bool red = w.kind == "junction_red";

  if (red) {  // Queues on the ego's side, stopped before the stop line; the ego rolls up behind.
    const double stop_front = r.u_junction - r.half_cross - 4.6;
    for (int j = 0; j < r.lanes_same; ++j) {
      const double v = -(j + 0.5) * r.lane_width;
      const int count = rng.chance(0.15) ? 0 : rng.range(1, 7);
      const double limit = j == ego_lane ? w.ego_u0 + kEgoFront + 2.0 : span.u_lo;
      const double tail = fill_queue(w, rng, v, +1, stop_front, count, limit);
      if (j == ego_lane) {
        const double room = tail - (w.ego_u0 + kEgoFront + 1.5);
        w.ego_speed = std::max(0.0, std::min(w.ego_speed, T > 0 ? room / T : w.ego_speed));
      } else if (rng.chance(0.3)) {  // stopped vehicles behind the ego too
        fill_queue(w, rng, v, +1, w.ego_u0 - rng.uniform(6, 30), rng.range(1, 4), span.u_lo);
      }
    }
    for (int j = 0; j < r.lanes_opp; ++j) {  // waiting on the far side, and leaving ones that already crossed
      const double v = (j + 0.5) * r.lane_width;
      fill_queue(w, rng, v, -1, r.u_junction + r.half_cross + 4.6, rng.range(0, 6), span.u_hi + 40);
      const double speed = rng.uniform(5, 12);
      fill_lane(w, rng, v, -1, speed, span.u_lo - speed * T, r.u_junction - r.half_cross - 8 - speed * T,
                draw_density(rng, w.quiet), false);
    }
    const int cross_lanes = r.half_cross >= 7.2 ? 2 : 1;  // cross traffic flows through the junction
    for (int dir = -1; dir <= 1; dir += 2) {
      for (int k = 0; k < cross_lanes; ++k) {
        const double u = r.u_junction + dir * (k + 0.5) * r.lane_width;
        const double speed = rng.uniform(5, 12);
        double vv = -95 - (dir > 0 ? speed * T : 0);
        while (vv < 95 + speed * T) {
          SimActor a = make_sim_actor(rng.chance(0.85) ? "car" : "truck", rng);
          push_actor(w, a, u + rng.normal_clamped(0, 0.12, -0.3, 0.3), vv + a.l / 2, dir * kPi / 2, 0, dir * speed,
                     "vehicle.moving");
          vv += a.l + rng.uniform(8, 40);
        }
      }
    }
  } else {
    for (int j = 0; j < r.lanes_same; ++j) {
      const double v = -(j + 0.5) * r.lane_width;
      const bool curb = j == r.lanes_same - 1;
      if (j == ego_lane) {  // same speed as the ego: a fixed headway ahead and behind
        const double speed = w.ego_speed;
        const Density d = draw_density(rng, w.quiet);
        if (rng.chance(w.quiet ? 0.6 : 0.88)) {
          const double lead = w.ego_u0 + kEgoFront + (w.quiet ? rng.uniform(4, 50) : rng.uniform(2, 34));
          const Density ahead{false, d.empty ? 30 : d.gap_lo, d.empty ? 90 : d.gap_hi};
          fill_lane(w, rng, v, +1, speed, lead, span.u_hi + 20, ahead, curb, true);
        }
        if (rng.chance(w.quiet ? 0.3 : 0.7)) {
          const double back = w.ego_u0 - kEgoRear - (w.quiet ? rng.uniform(15, 40) : rng.uniform(3, 25));
          double u = back;
          while (u > span.u_lo - 20) {
            SimActor a = make_sim_actor(rng.chance(0.85) ? "car" : "truck", rng);
            push_actor(w, a, u - a.l / 2, v + rng.normal_clamped(0, 0.12, -0.3, 0.3), rng.normal(0, 0.01), speed, 0,
                       speed > 0.2 ? "vehicle.moving" : "vehicle.stopped");
            u -= a.l + rng.uniform(6, 40);
          }
        }
        continue;
      }
      const double speed = std::max(0.0, w.ego_speed + rng.uniform(-4, 4));
      fill_lane(w, rng, v, +1, speed, span.u_lo - 20 - speed * T, span.u_hi + 20, draw_density(rng, w.quiet), curb);
    }
    for (int j = 0; j < r.lanes_opp; ++j) {
      const double v = (j + 0.5) * r.lane_width;
      const double speed = rng.uniform(4, 13);
      fill_lane(w, rng, v, -1, speed, span.u_lo - 20, span.u_hi + 20 + speed * T, draw_density(rng, w.quiet), false);
    }
    if (r.junction) {  // green for the main road: cross traffic waits beyond the crossings
      const int cross_lanes = r.half_cross >= 7.2 ? 2 : 1;
      for (int dir = -1; dir <= 1; dir += 2) {
        const int side = -dir;  // +v drivers come from the right (v < 0) side
        const double stop = sim_walk_outer(r, side) + side * 1.5;
        for (int k = 0; k < cross_lanes; ++k) {
          const double u = r.u_junction + dir * (k + 0.5) * r.lane_width;
          double vv = stop;
          const int count = rng.range(0, 5);
          for (int i = 0; i < count; ++i) {
            SimActor a = make_sim_actor(rng.chance(0.85) ? "car" : "truck", rng);
            push_actor(w, a, u + rng.normal_clamped(0, 0.1, -0.3, 0.3), vv + side * a.l / 2, dir * kPi / 2, 0, 0,
                       "vehicle.stopped");
            vv += side * (a.l + rng.uniform(1.2, 3.0));
          }
        }
      }
    }
  }
  // The work site first: parked cars that would overlap it are the ones dropped.
  if (rng.chance(w.quiet ? 0.25 : 0.6)) build_work_site(w, rng);
  for (int side = -1; side <= 1; side += 2) build_parked_rows(w, rng, side, span);
}

void build_traffic(SimWorld& w, SimRng& rng) {
  build_vehicles(w, rng);
  build_people(w, rng);
}

}  // namespace model
