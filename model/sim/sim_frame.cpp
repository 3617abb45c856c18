// Poses the world at a keyframe, moves it into the sensor frame, casts the scan and
// assembles the keyframe's boxes with their point counts and visibility.
#include "model/sim/sim_frame.h"

#include <cmath>
#include <cstdio>

#include "model/sim/sim_build.h"
#include "model/sim/sim_rng.h"

namespace model {

namespace {

constexpr double kPi = 3.14159265358979323846;

double wrap(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}

// Road frame -> sensor frame for the keyframe's sensor pose (su, sv, psi in the road frame).
struct RoadToSensor {
  double su, sv, c, s, psi;
  void point(double u, double v, double& x, double& y) const {
    const double du = u - su, dv = v - sv;
    const double fx = du * c + dv * s, fy = -du * s + dv * c;  // ego axes: forward, left
    x = -fy, y = fx;
  }
  double yaw(double yaw_road) const { return wrap(yaw_road - psi + kPi / 2); }
};

int visibility_token(int seen, int unoccluded) {
  if (unoccluded <= 0) return 1;
  const double r = static_cast<double>(seen) / unoccluded;
  return r < 0.4 ? 1 : (r < 0.6 ? 2 : (r < 0.8 ? 3 : 4));
}

}  // namespace

std::string sim_scene_name(int scene_index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "sim-%04d", scene_index);
  return buf;
}

std::string sim_log_name(uint64_t seed, int scene_index) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "sim-s%llu-%04d", static_cast<unsigned long long>(seed), scene_index);
  return buf;
}

int64_t sim_timestamp(int scene_index, int frame) {
  return 1600000000000000LL + static_cast<int64_t>(scene_index) * 1000000000LL + static_cast<int64_t>(frame) * 500000LL;
}

std::string sim_lidar_filename(uint64_t seed, int scene_index, int frame) {
  return "samples/LIDAR_TOP/" + sim_log_name(seed, scene_index) + "__LIDAR_TOP__" +
         std::to_string(sim_timestamp(scene_index, frame)) + ".pcd.bin";
}

SimFrame render_sim_frame(const SimWorld& w, int frame, uint64_t seed, const LidarSpec& spec) {
  const double t = frame * w.dt;
  const double ego_u = w.ego_u0 + w.ego_speed * t;
  const double psi = w.ego_wobble * std::sin(w.ego_wobble_phase + 1.3 * t);
  RoadToSensor tf{ego_u + kSimLidarX * std::cos(psi), w.ego_v + kSimLidarX * std::sin(psi), std::cos(psi), std::sin(psi),
                  psi};

  SimFrame out;
  out.frame = frame;
  const double ct = std::cos(w.theta0), st = std::sin(w.theta0);
  out.ego = {w.gx0 + ct * ego_u - st * w.ego_v, w.gy0 + st * ego_u + ct * w.ego_v, 0.0, wrap(w.theta0 + psi)};
  Scene& sc = out.scene;
  sc.dataset = "sim";
  sc.sample_token = sim_token(seed, "sample", w.scene_index, frame);
  sc.scene_name = sim_scene_name(w.scene_index);
  sc.timestamp = sim_timestamp(w.scene_index, frame);
  sc.lidar_path = sim_lidar_filename(seed, w.scene_index, frame);

  // Solids in the sensor frame: background first, then the annotated actors' parts.
  std::vector<SimSolid> solids;
  solids.reserve(w.statics.size() + 4 * w.actors.size());
  const double reach = spec.max_range + 1.0;
  for (const SimSolid& s0 : w.statics) {
    SimSolid s = s0;
    tf.point(s0.cx, s0.cy, s.cx, s.cy);
    const double radius = s.shape == SimShape::box ? std::hypot(s.hx, s.hy) : s.hx;
    if (std::hypot(s.cx, s.cy) - radius > reach) continue;
    s.yaw = s.shape == SimShape::box ? tf.yaw(s0.yaw) : 0.0;
    const double curve = sim_vertical_curve(w.road, s0.cx, ego_u);
    s.z0 += curve - kSimLidarZ, s.z1 += curve - kSimLidarZ;
    solids.push_back(s);
  }
  std::vector<SimBoxGeom> geoms;
  for (int i = 0; i < static_cast<int>(w.actors.size()); ++i) {
    const SimActor& a = w.actors[i];
    const double u = a.u0 + a.vu * t, v = a.v0 + a.vv * t;
    SimBoxGeom g;
    tf.point(u, v, g.cx, g.cy);
    if (std::hypot(g.cx, g.cy) > kSimAnnotationRange) continue;
    g.yaw = tf.yaw(a.yaw);
    // Where the actor stands now: its own ground level plus the road's curve seen from the ego.
    const double base = a.z_base + sim_vertical_curve(w.road, u, ego_u);
    g.hl = a.l / 2, g.hw = a.w / 2, g.z0 = base - kSimLidarZ, g.z1 = base + a.h - kSimLidarZ;
    const int owner = static_cast<int>(geoms.size());
    geoms.push_back(g);
    out.actor.push_back(i);
    const double cy = std::cos(a.yaw), sy = std::sin(a.yaw);
    for (const SimPart& p : a.parts) {
      SimSolid s;
      tf.point(u + p.dx * cy - p.dy * sy, v + p.dx * sy + p.dy * cy, s.cx, s.cy);
      s.yaw = g.yaw, s.hx = p.hl, s.hy = p.hw, s.z0 = g.z0 + p.z0, s.z1 = g.z0 + p.z1;
      s.label = a.label, s.reflect = a.reflect, s.owner = owner, s.porosity = p.porosity;
      solids.push_back(s);
    }
  }

  // Ground surfaces: sensor frame -> road frame (inverse of tf).
  const SimRoad& road = w.road;
  auto ground = [&](double x, double y, unsigned char& label, float& reflect, float& lift) {
    const double fx = y, fy = -x;
    const double u = tf.su + fx * tf.c - fy * tf.s, v = tf.sv + fx * tf.s + fy * tf.c;
    label = sim_ground_label(road, u, v);
    reflect = sim_ground_reflect(road, u, v);
    lift = static_cast<float>(sim_ground_lift(road, u, v) + sim_vertical_curve(road, u, ego_u));
  };
  LidarSpec lidar = spec;
  lidar.sensor_height = kSimLidarZ;
  SimScan scan = cast_lidar_scan(lidar, solids, geoms, ground,
                                 sim_mix(sim_mix(seed, sim_tag("lidar")), static_cast<uint64_t>(w.scene_index) * 4096 + frame));
  sc.points = std::move(scan.points);
  out.labels = std::move(scan.labels);

  std::vector<int> actor_of_box;
  actor_of_box.swap(out.actor);
  for (size_t j = 0; j < geoms.size(); ++j) {
    const int ai = actor_of_box[j];
    const SimActor& a = w.actors[ai];
    const SimBoxGeom& g = geoms[j];
    // Annotators label what they can see in some sensor: an object without any return is
    // kept only now and then (seen by a camera), and only within 50 m.
    if (scan.box_points[j] == 0) {
      const double u = (sim_mix(sim_mix(seed, sim_tag("camera")), (static_cast<uint64_t>(w.scene_index) << 40) ^
                                                                      (static_cast<uint64_t>(ai) << 16) ^ frame) >> 11) *
                       0x1.0p-53;
      if (u >= kSimKeepUnseen || std::hypot(g.cx, g.cy) > 50.0) continue;
    }
    out.actor.push_back(ai);
    Box b;
    b.cls = class_from_nuscenes_category(a.category);
    b.category = a.category;
    b.x = g.cx, b.y = g.cy, b.z = g.z0 + a.h / 2;
    b.l = a.l, b.w = a.w, b.h = a.h, b.yaw = g.yaw;
    b.num_lidar_pts = scan.box_points[j];
    b.token = sim_token(seed, "sample_annotation", w.scene_index, ai, frame);
    b.instance_token = sim_token(seed, "instance", w.scene_index, ai);
    sc.boxes.push_back(std::move(b));
    const double u = a.u0 + a.vu * t, v = a.v0 + a.vv * t;
    out.box_global.push_back({w.gx0 + ct * u - st * v, w.gy0 + st * u + ct * v, g.z0 + kSimLidarZ + a.h / 2,
                              wrap(w.theta0 + a.yaw)});
    out.attribute.push_back(a.attribute);
    out.visibility.push_back(visibility_token(scan.box_points[j], scan.box_unoccluded[j]));
  }
  return out;
}

}  // namespace model
