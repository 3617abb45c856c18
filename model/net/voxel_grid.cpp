// Grid sampling / pooling with hashed voxel keys; neighbourhoods by hash look-up.
#include "model/net/voxel_grid.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "model/net/serialization.h"

namespace model {

namespace {

uint64_t key_of(int32_t x, int32_t y, int32_t z) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(x)) << 42) |
         (static_cast<uint64_t>(static_cast<uint32_t>(y)) << 21) | static_cast<uint32_t>(z);
}

// Fills neighbours and orders of a level whose grid is set.
void finish_level(VoxelLevel& lv, const std::unordered_map<uint64_t, int64_t>& index) {
  const int64_t V = lv.size();
  lv.neighbours.assign(static_cast<size_t>(V) * 27, -1);
  for (int64_t v = 0; v < V; ++v) {
    const auto& g = lv.grid[v];
    int k = 0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz, ++k) {
          int32_t x = g[0] + dx, y = g[1] + dy, z = g[2] + dz;
          if (x < 0 || y < 0 || z < 0) continue;
          auto it = index.find(key_of(x, y, z));
          if (it != index.end()) lv.neighbours[v * 27 + k] = it->second;
        }
  }
  lv.orders.clear();
  for (int o = 0; o < kNumCurveOrders; ++o) lv.orders.push_back(serialize_order(lv.grid, static_cast<CurveOrder>(o)));
}

}  // namespace

VoxelHierarchy build_voxel_hierarchy(const std::vector<LidarPoint>& points, float grid_size,
                                     int num_levels, float range_xy, float z_min, float z_max, float near_range,
                                     const std::vector<float>* ground) {
  if (ground && ground->size() != points.size())
    throw std::invalid_argument("build_voxel_hierarchy: " + std::to_string(ground->size()) + " ground levels for " +
                                std::to_string(points.size()) + " points");
  VoxelHierarchy h;
  VoxelLevel lv0;
  lv0.voxel_size = grid_size;
  std::unordered_map<uint64_t, int64_t> index;
  index.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    if (!(std::fabs(p.x) <= range_xy && std::fabs(p.y) <= range_xy && p.z >= z_min && p.z <= z_max)) continue;
    if (p.x * p.x + p.y * p.y < near_range * near_range) continue;
    int32_t gx = static_cast<int32_t>(std::floor((p.x + range_xy) / grid_size));
    int32_t gy = static_cast<int32_t>(std::floor((p.y + range_xy) / grid_size));
    int32_t gz = static_cast<int32_t>(std::floor((p.z - z_min) / grid_size));
    auto [it, fresh] = index.emplace(key_of(gx, gy, gz), lv0.size());
    if (fresh) lv0.grid.push_back({gx, gy, gz});
    lv0.from_prev.push_back(it->second);
    h.kept_points.push_back(static_cast<int64_t>(i));
    float inten = std::min(std::max(p.intensity, 0.0f), 255.0f) / 255.0f;
    h.point_feats.insert(h.point_feats.end(), {p.x / range_xy, p.y / range_xy, (ground ? p.z - (*ground)[i] : p.z) / 4.0f, inten, 1.0f});
    h.point_xyz.insert(h.point_xyz.end(), {p.x, p.y, p.z});
  }
  finish_level(lv0, index);
  h.levels.push_back(std::move(lv0));
  for (int s = 1; s < num_levels; ++s) {
    const VoxelLevel& prev = h.levels.back();
    VoxelLevel lv;
    lv.voxel_size = prev.voxel_size * 2;
    std::unordered_map<uint64_t, int64_t> idx;
    idx.reserve(prev.grid.size());
    for (const auto& g : prev.grid) {
      int32_t x = g[0] / 2, y = g[1] / 2, z = g[2] / 2;
      auto [it, fresh] = idx.emplace(key_of(x, y, z), lv.size());
      if (fresh) lv.grid.push_back({x, y, z});
      lv.from_prev.push_back(it->second);
    }
    finish_level(lv, idx);
    h.levels.push_back(std::move(lv));
  }
  return h;
}

}  // namespace model
