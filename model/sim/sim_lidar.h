// Ray-cast model of nuScenes' 32-beam LIDAR_TOP: every ray keeps its nearest hit over the
// ground plane and all solids (true occlusion), found through per-azimuth bins of solids
// sorted by distance. Sensor frame (docs/qa_rules.md section 1): +x right, +y forward, +z up.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "model/scene.h"
#include "model/sim/sim_world.h"

namespace model {

struct LidarSpec {
  int beams = 32;
  double elevation_lo_deg = -30.67, elevation_hi_deg = 10.67;  // beam 0 (ring 0) is the lowest
  int azimuth_steps = 1084;     // nuScenes LIDAR_TOP: 1084 points per ring
  double max_range = 70.0, min_range = 0.05;
  double sensor_height = 1.84;  // ground plane at z = -sensor_height
  double range_noise = 0.02;    // sigma of the range error (m)
  double dropout = 0.004;       // returns lost at random
  // The ego's roof under the sensor (lidarseg vehicle.ego), as the low beams see it.
  bool ego_body = true;
  // Every ray gives a point, as nuScenes scans do: a ray without a return is written just
  // behind the sensor (x = 0, y in -0.37..-0.07 m), lidarseg noise.
  bool no_return_points = true;
};

// Is this sensor-frame point one of the no-return placeholders (see LidarSpec)?
inline bool is_no_return_point(const LidarPoint& p) {
  return p.x == 0.0f && p.y < 0.0f && p.y > -0.4f && p.z > -0.02f && p.z <= 0.0f;
}

// An annotated box in the sensor frame: centre (cx, cy), yaw, half length/width, z range.
struct SimBoxGeom {
  double cx = 0, cy = 0, yaw = 0, hl = 0, hw = 0, z0 = 0, z1 = 0;
};

// Ground surface under sensor-frame (x, y): lidarseg label, base intensity and the height of
// the ground above the flat ground plane there (uneven terrain, slopes; 0 on the road).
using SimGroundFn = std::function<void(double x, double y, unsigned char& label, float& reflect, float& lift)>;

struct SimScan {
  std::vector<LidarPoint> points;
  std::vector<unsigned char> labels;  // nuScenes lidarseg index per point
  std::vector<int> box_points;        // per box: returns inside it (all of them hit it)
  std::vector<int> box_unoccluded;    // per box: returns it would get with nothing in front
};

// Casts one scan. `solids` are in the sensor frame; a solid's owner indexes `boxes`
// (-1: background). Hits on a box's solids are kept inside that box; any other return that
// would fall inside a box is dropped, so box_points equals a recount of points in each box.
SimScan cast_lidar_scan(const LidarSpec& spec, const std::vector<SimSolid>& solids,
                        const std::vector<SimBoxGeom>& boxes, const SimGroundFn& ground, uint64_t seed);

}  // namespace model
