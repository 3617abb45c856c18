// Per-class size distributions (nuScenes-like means and spreads), body parts and surface
// reflectance of the simulator's objects, and the nuScenes-lidarseg category list.
#include <algorithm>
#include <stdexcept>

#include "model/sim/sim_rng.h"
#include "model/sim/sim_world.h"

namespace model {

namespace {

// Lidarseg indices of the categories the simulator writes.
constexpr unsigned char kSegAdult = 2, kSegChild = 3, kSegWorker = 4, kSegBarrier = 9, kSegCone = 12,
                        kSegBicycle = 14, kSegBusRigid = 16, kSegCar = 17, kSegConstruction = 18,
                        kSegMotorcycle = 21, kSegTrailer = 22, kSegTruck = 23;

struct SizeDist {
  double l, sl, l_lo, l_hi;
  double w, sw, w_lo, w_hi;
  double h, sh, h_lo, h_hi;
};

// What nuScenes would annotate the actor as (category), its lidarseg label, and the
// reflectivity its surfaces return.
void annotate_as(SimActor& a, const char* category, unsigned char label, double reflect) {
  a.category = category;
  a.label = label;
  a.reflect = static_cast<float>(reflect);
}

void draw_size(SimActor& a, SimRng& rng, const SizeDist& d) {
  a.l = rng.normal_clamped(d.l, d.sl, d.l_lo, d.l_hi);
  a.w = rng.normal_clamped(d.w, d.sw, d.w_lo, d.w_hi);
  a.h = rng.normal_clamped(d.h, d.sh, d.h_lo, d.h_hi);
}

SimPart part(double dx, double dy, double hl, double hw, double z0, double z1) { return {dx, dy, hl, hw, z0, z1, 0.0f}; }

}  // namespace

const std::vector<std::string>& lidarseg_category_names() {
  static const std::vector<std::string> names = {
      "noise",
      "animal",
      "human.pedestrian.adult",
      "human.pedestrian.child",
      "human.pedestrian.construction_worker",
      "human.pedestrian.personal_mobility",
      "human.pedestrian.police_officer",
      "human.pedestrian.stroller",
      "human.pedestrian.wheelchair",
      "movable_object.barrier",
      "movable_object.debris",
      "movable_object.pushable_pullable",
      "movable_object.trafficcone",
      "static_object.bicycle_rack",
      "vehicle.bicycle",
      "vehicle.bus.bendy",
      "vehicle.bus.rigid",
      "vehicle.car",
      "vehicle.construction",
      "vehicle.emergency.ambulance",
      "vehicle.emergency.police",
      "vehicle.motorcycle",
      "vehicle.trailer",
      "vehicle.truck",
      "flat.driveable_surface",
      "flat.other",
      "flat.sidewalk",
      "flat.terrain",
      "static.manmade",
      "static.other",
      "static.vegetation",
      "vehicle.ego",
  };
  return names;
}

SimActor make_sim_actor(const std::string& kind, SimRng& rng, bool with_rider) {
  SimActor a;
  if (kind == "car") {
    draw_size(a, rng, {4.63, 0.42, 3.6, 5.6, 1.95, 0.14, 1.62, 2.25, 1.72, 0.2, 1.38, 2.3});
    annotate_as(a, "vehicle.car", kSegCar, rng.uniform(8, 45));
    // Body a little narrower than the box, mirrors reaching its sides, and a cabin whose
    // shape tells a saloon, an estate / van and a pickup with its open bed apart.
    const double zb = 0.5 * a.h, hw = 0.46 * a.w;
    const double shape = rng.uniform();
    a.parts = {part(0, 0, a.l / 2, hw, 0.12 * a.h, zb)};
    if (shape < 0.55) {  // saloon / hatchback
      a.parts.push_back(part(-0.06 * a.l, 0, 0.27 * a.l, 0.42 * a.w, zb, a.h));
    } else if (shape < 0.85) {  // estate, SUV, van: the cabin runs to the rear
      a.parts.push_back(part(-0.12 * a.l, 0, 0.36 * a.l, 0.44 * a.w, zb, a.h));
    } else {  // pickup: cab, then an open bed (two side walls and a tailgate)
      a.parts.push_back(part(0.05 * a.l, 0, 0.17 * a.l, 0.43 * a.w, zb, a.h));
      const double bed_c = -0.3 * a.l, bed_h = 0.16 * a.l;
      for (int k = -1; k <= 1; k += 2) a.parts.push_back(part(bed_c, k * (hw - 0.04), bed_h, 0.04, zb, zb + 0.3));
      a.parts.push_back(part(-a.l / 2 + 0.04, 0, 0.04, hw, zb, zb + 0.3));
    }
    for (int k = -1; k <= 1; k += 2)  // wing mirrors
      a.parts.push_back(part(0.12 * a.l, k * (0.5 * a.w - 0.05), 0.06, 0.05, zb + 0.05, zb + 0.2));
    a.parts[1].porosity = static_cast<float>(rng.uniform(0.3, 0.6));  // the cabin is mostly glass
  } else if (kind == "truck") {
    draw_size(a, rng, {6.9, 1.5, 4.8, 10.5, 2.5, 0.2, 2.0, 2.95, 2.85, 0.45, 2.0, 3.9});
    annotate_as(a, "vehicle.truck", kSegTruck, rng.uniform(15, 50));
    const double cab = 2.1;
    a.parts = {part(a.l / 2 - cab / 2, 0, cab / 2, a.w / 2 - 0.08, 0.3, 0.85 * a.h)};
    for (int k = -1; k <= 1; k += 2)  // mirrors on arms
      a.parts.push_back(part(a.l / 2 - 0.4, k * (a.w / 2 - 0.05), 0.05, 0.05, 0.55 * a.h, 0.75 * a.h));
    const double cargo_hl = (a.l - cab) / 2 - 0.05, cargo_c = -cab / 2 - 0.05;
    if (rng.chance(0.65)) {  // box body
      a.parts.push_back(part(cargo_c, 0, cargo_hl, a.w / 2, 0.35, a.h));
    } else {  // flatbed with side boards and a low load
      a.parts.push_back(part(cargo_c, 0, cargo_hl, a.w / 2, 0.6, 1.0));
      a.parts.push_back(part(cargo_c, 0, cargo_hl * rng.uniform(0.3, 0.9), 0.4 * a.w, 1.0, rng.uniform(1.4, 0.9 * a.h)));
    }
  } else if (kind == "bus") {
    draw_size(a, rng, {11.1, 0.9, 9.0, 13.2, 2.95, 0.1, 2.65, 3.2, 3.45, 0.2, 3.0, 3.9});
    annotate_as(a, "vehicle.bus.rigid", kSegBusRigid, rng.uniform(20, 55));
    a.parts = {part(0, 0, a.l / 2, a.w / 2, 0.25, a.h)};
  } else if (kind == "trailer") {
    draw_size(a, rng, {12.3, 1.8, 7.5, 15.5, 2.9, 0.12, 2.5, 3.1, 3.85, 0.3, 2.8, 4.3});
    annotate_as(a, "vehicle.trailer", kSegTrailer, rng.uniform(20, 60));
    if (rng.chance(0.7)) {  // box trailer on its wheels
      a.parts = {part(0, 0, a.l / 2, a.w / 2, 1.05, a.h), part(-a.l / 2 + 1.6, 0, 1.5, a.w / 2 - 0.1, 0.0, 1.05)};
    } else {  // flatbed trailer with a container or a stack of goods on part of the deck
      a.parts = {part(0, 0, a.l / 2, a.w / 2, 1.0, 1.35), part(-a.l / 2 + 1.6, 0, 1.5, a.w / 2 - 0.1, 0.0, 1.0),
                 part(rng.uniform(-0.2, 0.2) * a.l, 0, a.l * rng.uniform(0.15, 0.4), a.w / 2 - 0.05, 1.35, a.h)};
    }
  } else if (kind == "construction") {
    draw_size(a, rng, {6.4, 1.1, 4.2, 9.0, 2.85, 0.25, 2.2, 3.4, 3.2, 0.4, 2.3, 4.0});
    annotate_as(a, "vehicle.construction", kSegConstruction, rng.uniform(30, 70));
    a.parts = {part(0, 0, a.l / 2, a.w / 2, 0, 0.45 * a.h), part(-0.2 * a.l, 0, 0.22 * a.l, 0.42 * a.w, 0.45 * a.h, a.h),
               part(0.3 * a.l, 0, 0.18 * a.l, 0.15 * a.w, 0.45 * a.h, 0.8 * a.h)};
  } else if (kind == "pedestrian" || kind == "child" || kind == "worker") {
    if (kind == "child") {
      draw_size(a, rng, {0.5, 0.08, 0.35, 0.7, 0.5, 0.07, 0.35, 0.7, 1.2, 0.12, 0.95, 1.45});
      a.category = "human.pedestrian.child";
      a.label = kSegChild;
    } else {
      draw_size(a, rng, {0.73, 0.11, 0.5, 1.0, 0.67, 0.09, 0.48, 0.95, 1.76, 0.1, 1.5, 2.0});
      a.category = kind == "worker" ? "human.pedestrian.construction_worker" : "human.pedestrian.adult";
      a.label = kind == "worker" ? kSegWorker : kSegAdult;
    }
    // Clothing: the real keyframe's pedestrians return a median intensity of 22 (realism's
    // object_intensity_pedestrian); 5-25 gave 10.
    a.reflect = static_cast<float>(kind == "worker" ? rng.uniform(50, 90) : rng.uniform(10, 45));
    // Two legs (apart in the stride when walking), torso, two arms, head.
    const double hl = a.l / 2, hw = a.w / 2;
    const double stride = rng.uniform(0.0, 0.5) * hl;
    a.parts = {part(stride, 0.3 * hw, 0.22 * hl, 0.22 * hw, 0, 0.48 * a.h),
               part(-stride, -0.3 * hw, 0.22 * hl, 0.22 * hw, 0, 0.48 * a.h),
               part(0, 0, 0.45 * hl, 0.62 * hw, 0.46 * a.h, 0.82 * a.h),
               part(0.1 * hl, 0.8 * hw, 0.2 * hl, 0.16 * hw, 0.5 * a.h, 0.8 * a.h),
               part(-0.1 * hl, -0.8 * hw, 0.2 * hl, 0.16 * hw, 0.5 * a.h, 0.8 * a.h),
               part(0, 0, 0.3 * hl, 0.28 * hw, 0.85 * a.h, a.h)};
  } else if (kind == "bicycle") {
    draw_size(a, rng, {1.76, 0.12, 1.45, 2.05, 0.6, 0.07, 0.45, 0.8, with_rider ? 1.7 : 1.1, 0.1, 0.95, 1.95});
    annotate_as(a, "vehicle.bicycle", kSegBicycle, rng.uniform(10, 40));
    // Two wheels, the frame between them, and the rider (legs and torso) when ridden.
    const double wheel = std::min(0.36, 0.2 * a.l), top = (with_rider ? 0.6 : 0.9) * a.h;
    a.parts = {part(a.l / 2 - wheel, 0, wheel, 0.03, 0.02, 2 * wheel), part(-a.l / 2 + wheel, 0, wheel, 0.03, 0.02, 2 * wheel),
               part(0, 0, a.l / 2 - wheel, 0.05, 0.45 * top, 0.95 * top)};
    if (with_rider) {
      a.parts.push_back(part(-0.05 * a.l, 0, 0.12 * a.l, 0.35 * a.w, 0.35 * a.h, 0.6 * a.h));
      a.parts.push_back(part(-0.08 * a.l, 0, 0.16 * a.l, 0.42 * a.w, 0.6 * a.h, a.h));
    }
    a.attribute = with_rider ? "cycle.with_rider" : "cycle.without_rider";
  } else if (kind == "motorcycle") {
    draw_size(a, rng, {2.11, 0.17, 1.7, 2.5, 0.77, 0.09, 0.6, 1.0, with_rider ? 1.55 : 1.2, 0.12, 1.0, 1.8});
    annotate_as(a, "vehicle.motorcycle", kSegMotorcycle, rng.uniform(15, 50));
    const double zb = with_rider ? 0.6 * a.h : 0.85 * a.h;
    a.parts = {part(0, 0, a.l / 2, 0.3 * a.w, 0.05, zb)};
    if (with_rider) a.parts.push_back(part(-0.1 * a.l, 0, 0.15 * a.l, 0.45 * a.w, zb, a.h));
    a.attribute = with_rider ? "cycle.with_rider" : "cycle.without_rider";
  } else if (kind == "barrier") {
    draw_size(a, rng, {2.2, 0.4, 1.2, 3.0, 0.5, 0.08, 0.3, 0.7, 1.0, 0.08, 0.8, 1.2});
    // Concrete or plastic; build_barriers gives a whole row one material and its profile.
    annotate_as(a, "movable_object.barrier", kSegBarrier, sim_barrier_reflect(rng, rng.chance(0.6)));
    shape_sim_barrier(a, false);
  } else if (kind == "cone") {
    draw_size(a, rng, {0.41, 0.05, 0.3, 0.55, 0.41, 0.05, 0.3, 0.55, 0.9, 0.1, 0.6, 1.1});
    annotate_as(a, "movable_object.trafficcone", kSegCone, rng.uniform(90, 160));
    a.parts = {part(0, 0, 0.3 * a.l, 0.3 * a.w, 0, a.h)};
  } else {
    throw std::invalid_argument("make_sim_actor: unknown kind '" + kind + "'");
  }
  return a;
}

double sim_barrier_reflect(SimRng& rng, bool concrete) { return concrete ? rng.uniform(6, 30) : rng.uniform(60, 120); }

void shape_sim_barrier(SimActor& b, bool concrete) {
  if (!concrete) {
    b.parts = {part(0, 0, b.l / 2, b.w / 2, 0, b.h)};
    return;
  }
  const double foot = 0.3 * b.h;
  b.parts = {part(0, 0, b.l / 2, b.w / 2, 0, foot), part(0, 0, b.l / 2, 0.25 * b.w, foot, b.h)};
}

}  // namespace model
