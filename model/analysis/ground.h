// The ground level under each point of a scan, by one rule that needs no map and no labels:
// the 5th percentile of z in the point's square BEV cell. Realism counts "ground" points with
// it; the network can feed each point's height above it instead of the sensor-frame z
// (NetConfig::height_above_ground), so that an object on a road that falls away from the
// sensor looks like one on flat ground. Torch-free.
#pragma once

#include <vector>

#include "model/scene.h"

namespace model {

constexpr double kGroundCell = 4.0;        // m, side of the BEV cells
constexpr double kGroundQuantile = 0.05;   // of the z of a cell's points

// The q-quantile of `v` (linear between order statistics; 0 when empty).
double quantile(std::vector<double> v, double q);

// Per point: the ground level of its cell (kGroundQuantile of the cell's z). With reach > 0,
// the lowest level over the cell and the cells within `reach` cells of it, so that a cell
// holding only a wall, a canopy or the roof of a car takes the ground beside it.
std::vector<float> ground_levels(const std::vector<LidarPoint>& points, int reach = 0);

}  // namespace model
