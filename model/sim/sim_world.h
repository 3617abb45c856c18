// The simulator's world: a procedural street in a "road frame" (u along the road in the
// ego's driving direction, v to the left, z up from the ground), its background solids,
// its actors with constant-velocity trajectories, and the road -> global transform.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace model {

enum class SimShape : unsigned char { box, cylinder, sphere };

// A solid the LiDAR can hit. Box: upright, centre (cx, cy), half length hx along yaw,
// half width hy across, z in [z0, z1]. Cylinder: vertical, radius hx, z in [z0, z1].
// Sphere: centre (cx, cy, (z0 + z1) / 2), radius hx.
// Facade: a box whose vertical faces carry a grid of windows (glass: most rays give no
// return, some return from the room behind) and, on the ground floor, doors and shop fronts.
enum class SimSurface : unsigned char { plain, facade };

struct SimSolid {
  SimShape shape = SimShape::box;
  double cx = 0, cy = 0, yaw = 0;
  double hx = 0, hy = 0;
  double z0 = 0, z1 = 0;
  unsigned char label = 0;  // nuScenes lidarseg category index
  float reflect = 0;        // base intensity, 0..255
  int owner = -1;           // annotated box index within the frame; -1 = background
  float porosity = 0;       // share of rays that pass through (foliage, fences)
  bool walkable = false;    // a raised ground slab (sidewalk): actors stand on it, not in it
  SimSurface surface = SimSurface::plain;
  float cell_u = 3.0f, cell_z = 3.2f;  // facade: window pitch along the face and floor height
};

// One solid of an actor's body in the actor frame (x along its length, y left, z up).
struct SimPart {
  double dx = 0, dy = 0, hl = 0, hw = 0, z0 = 0, z1 = 0;
  float porosity = 0;  // share of rays that pass (a car's glass cabin)
};

// An annotated object. Road-frame pose at time t: (u0 + vu t, v0 + vv t), heading yaw.
struct SimActor {
  std::string category;   // nuScenes category name, e.g. "vehicle.car"
  std::string attribute;  // nuScenes attribute name ("vehicle.moving"), "" for none
  unsigned char label = 0;
  float reflect = 20;
  double l = 0, w = 0, h = 0;
  double u0 = 0, v0 = 0, yaw = 0;
  double vu = 0, vv = 0;
  double z_base = 0;           // ground height under the actor (a raised sidewalk)
  std::vector<SimPart> parts;  // inside the box l x w x h
};

// Where the ground is road, sidewalk, cycle track or terrain (road frame).
struct SimRoad {
  double lane_width = 3.5;
  int lanes_same = 2, lanes_opp = 1;  // same direction lanes at v < 0, opposite at v > 0
  bool park_right = false, park_left = false;  // 2.5 m parking lane inside the driveable edge
  double v_right = -7, v_left = 3.5;  // driveable edges (parking lanes included)
  double track_right = 0, track_left = 0;  // cycle track width (0 = none), outside the curb
  double walk_right = 3, walk_left = 3;    // sidewalk widths outside the cycle track
  bool junction = false;
  double u_junction = 0, half_cross = 0;  // cross street u in [u_junction +- half_cross]
  std::vector<double> dashed_v;           // lane lines (dashed) at these v
  double verge_slope = 0;                 // terrain beyond the sidewalks rises this much per metre
  double roughness = 0;                   // amplitude of the terrain's bumps (m)
  double crown = 0;                       // cross slope: the road falls this much per metre from v = 0
  double crown_ref = 0;                   // v where the ground is at z = 0 (the ego's lane)
  double sag = 0;                         // vertical curve: + sag (valley), - crest (1/m)
};

struct SimWorld {
  int scene_index = 0;
  int frames = 0;
  double dt = 0.5;  // keyframes are 0.5 s apart, as in nuScenes
  std::string kind;  // "street" | "junction_red" | "junction_green"
  bool quiet = false;  // light traffic: lanes empty or sparse, few parked cars, no close leader
  SimRoad road;
  std::vector<SimSolid> statics;  // background, road frame
  std::vector<SimActor> actors;
  // Ego (rear axle) in the road frame: u = ego_u0 + ego_speed t, v = ego_v; heading wobble.
  double ego_u0 = 0, ego_v = 0, ego_speed = 0, ego_wobble = 0, ego_wobble_phase = 0;
  // Road frame -> global: rotate by theta0, then translate by (gx0, gy0).
  double theta0 = 0, gx0 = 0, gy0 = 0;
};

// Builds scene `scene_index` of the dataset with this seed (deterministic).
SimWorld build_sim_world(uint64_t seed, int scene_index, int frames);

// Actor of a catalogue kind with a size drawn from its class distribution; defined in
// sim_catalog.cpp. Kinds: car, truck, bus, trailer, construction, pedestrian, child,
// worker, bicycle, motorcycle, barrier, cone.
class SimRng;
SimActor make_sim_actor(const std::string& kind, SimRng& rng, bool with_rider = true);

// Barrier materials, calibrated on the real keyframe (docs/realism.md): the reflectance of a
// concrete barrier (as dark as a car body) or of a plastic one with reflective stripes.
double sim_barrier_reflect(SimRng& rng, bool concrete);
// A barrier's solid for its current l, w, h: a jersey profile (a wide foot, a narrow top) when
// concrete, else one box.
void shape_sim_barrier(SimActor& barrier, bool concrete);

// Lidarseg category names by index 0..31 (the nuScenes-lidarseg list).
const std::vector<std::string>& lidarseg_category_names();

}  // namespace model
