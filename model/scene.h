// A LiDAR keyframe in the sensor frame: its points and its annotated boxes.
// Frame (docs/qa_rules.md section 1): origin at the LiDAR, +x right, +y forward, +z up, metres.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "model/classes.h"

namespace model {

struct LidarPoint {
  float x, y, z;
  float intensity;
  float ring;  // beam index 0..31 (nuScenes stores it as the 5th float)
};

struct Box {
  ObjectClass cls = ObjectClass::none;  // none: a category the QA ignores
  std::string category;                 // original name, e.g. "vehicle.car" or "Van"
  double x = 0, y = 0, z = 0;           // centre, sensor frame
  double l = 0, w = 0, h = 0;           // length along yaw, width across, height
  double yaw = 0;                       // about +z, counter-clockwise from +x to the length axis
  int num_lidar_pts = 0;
  std::string token;           // sample_annotation token (or the dataset's own box id)
  std::string instance_token;  // same object across keyframes

  // Whether the BEV footprint, enlarged by `margin` along each horizontal axis, holds (px, py).
  bool contains_xy(double px, double py, double margin = 0) const {
    const double dx = px - x, dy = py - y, c = std::cos(yaw), s = std::sin(yaw);
    const double u = c * dx + s * dy, v = -s * dx + c * dy;  // along the length axis, across it
    return std::fabs(u) <= l / 2 + margin && std::fabs(v) <= w / 2 + margin;
  }
  // ... and the height range holds pz.
  bool contains(double px, double py, double pz) const {
    return pz >= z - h / 2 && pz <= z + h / 2 && contains_xy(px, py);
  }
};

struct Scene {
  std::string dataset;       // "nuscenes" | "kitti" | "sim"
  std::string sample_token;  // keyframe id
  std::string scene_name;    // e.g. "scene-0061"; KITTI: the frame id
  std::string split;         // "train" | "val" | "mini_train" | ... | "" when unknown
  int64_t timestamp = 0;     // microseconds
  std::string lidar_path;    // relative to the dataroot, as in sample_data.filename
  std::string scan_path;     // absolute path of the scan file
  std::string lidarseg_path; // absolute path of the per-point label file ("" when none),
                             // nuScenes lidarseg layout: one uint8 category index per point
  std::vector<Box> boxes;
  std::vector<LidarPoint> points;  // empty until load_points() is called
};

}  // namespace model
