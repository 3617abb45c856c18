// Grid sampling and grid pooling of a scan into the voxel hierarchy the encoder runs on,
// with each level's 3x3x3 neighbourhood (for the conditional positional encoding) and its
// four serialized orders. Plain C++: built once per scan, then handed to the encoder.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "model/scene.h"

namespace model {

struct VoxelLevel {
  float voxel_size = 0;                          // metres
  std::vector<std::array<int32_t, 3>> grid;      // (V,3) voxel coordinates, >= 0
  std::vector<int64_t> from_prev;                // (V_prev) voxel of this level for each voxel
                                                 // of the level below (level 0: for each kept point)
  std::vector<int64_t> neighbours;               // (V,27) flat; -1 where the voxel is empty
  std::vector<std::vector<int64_t>> orders;      // 4 x (V): serialized order per CurveOrder
  int64_t size() const { return static_cast<int64_t>(grid.size()); }
};

struct VoxelHierarchy {
  std::vector<int64_t> kept_points;  // (N_kept) indices into scene.points inside the range
  std::vector<float> point_feats;    // (N_kept,5) x/R, y/R, h/4, intensity/255, 1 (flat); h = z or
                                     // the height above ground (build_voxel_hierarchy)
  std::vector<float> point_xyz;      // (N_kept,3) metres (flat)
  std::vector<VoxelLevel> levels;    // level s has voxel size grid_size * 2^s
};

// Builds `num_levels` levels from points with |x|,|y| <= range_xy, z in [z_min, z_max] and a
// horizontal distance from the sensor of at least `near_range`. A point's input features are
// (x/range_xy, y/range_xy, h/4, intensity/255, 1) with h its z, or z - ground[i] when `ground`
// (one level per point of `points`) is given; the grid itself is always built on z.
VoxelHierarchy build_voxel_hierarchy(const std::vector<LidarPoint>& points, float grid_size,
                                     int num_levels, float range_xy, float z_min, float z_max, float near_range = 0.0f,
                                     const std::vector<float>* ground = nullptr);

}  // namespace model
