// Helpers shared by the simulator tests: temporary dataroots and sensor-frame geometry.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "model/scene.h"

namespace sim_test {

// A fresh empty folder under the system temp dir, removed when the object dies.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag) {
    std::random_device rd;
    path = std::filesystem::temp_directory_path() / ("sl_sim_" + tag + "_" + std::to_string(rd()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string str() const { return path.string(); }
};

inline std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

// Is a sensor-frame point inside box b (footprint and z range), as check_qa.py --recount counts?
inline bool point_in_box(const model::Box& b, double x, double y, double z) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const double dx = x - b.x, dy = y - b.y;
  const double lx = dx * c + dy * s, ly = -dx * s + dy * c;
  return std::fabs(lx) <= b.l / 2 && std::fabs(ly) <= b.w / 2 && z >= b.z - b.h / 2 && z <= b.z + b.h / 2;
}

// docs/qa_rules.md section 5: does b's footprint intersect the axis-aligned corridor? (touching counts)
inline bool footprint_hits_rect(const model::Box& b, double xmin, double xmax, double ymin, double ymax) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  double px[4], py[4];
  const double hl = b.l / 2, hw = b.w / 2;
  const double sa[4][2] = {{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}};
  for (int i = 0; i < 4; ++i) px[i] = b.x + sa[i][0] * c - sa[i][1] * s, py[i] = b.y + sa[i][0] * s + sa[i][1] * c;
  const double qx[4] = {xmin, xmax, xmax, xmin}, qy[4] = {ymin, ymin, ymax, ymax};
  const double axes[4][2] = {{1, 0}, {0, 1}, {c, s}, {-s, c}};
  for (const auto& ax : axes) {
    double amin = 1e30, amax = -1e30, bmin = 1e30, bmax = -1e30;
    for (int i = 0; i < 4; ++i) {
      const double pa = px[i] * ax[0] + py[i] * ax[1], pb = qx[i] * ax[0] + qy[i] * ax[1];
      amin = std::min(amin, pa), amax = std::max(amax, pa), bmin = std::min(bmin, pb), bmax = std::max(bmax, pb);
    }
    if (amax < bmin - 1e-6 || bmax < amin - 1e-6) return false;
  }
  return true;
}

// docs/qa_rules.md section 1 eligibility.
inline bool eligible(const model::Box& b) {
  return b.cls != model::ObjectClass::none && b.num_lidar_pts >= 5 && std::fabs(b.x) <= 54 && std::fabs(b.y) <= 54;
}

}  // namespace sim_test
