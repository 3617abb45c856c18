// Object-like clusters of a scan, by one geometric rule that needs no labels and no training
// [ours]. The LiDAR sees an object of the 8 QA classes (or a barrier or cone) as a compact
// blob standing on the ground; a wall, a fence, a hedge or a facade as a long or tall one, and
// a tree trunk as a thin stem under a canopy. The rule clusters the points of a low height
// slice in the BEV and keeps the clusters whose footprint and height fit nuScenes' object
// sizes. The network may seed its PRL proposals only there (NetConfig::seed_objectness), so
// that the street's clutter, which the simulator cannot render the way every real city looks,
// does not take the proposals. Torch-free.
#pragma once

#include <vector>

#include "model/scene.h"

namespace model {

// The size priors are those of nuScenes' classes, not fitted to any scan: the longest object
// a keyframe annotates is a bus or a truck with its trailer of up to about 16 m, the widest
// about 3-3.5 m, and the tallest (a truck, a bus, a construction vehicle) about 4-4.5 m; the
// lowest, a traffic cone, stands about 0.7 m, so a cluster that reaches no higher than a curb
// is not an object. The cell and the slice's floor were chosen on simulated keyframes (recall
// of annotated boxes against the share of clusters on them; docs/model.md), never on a real one.
struct ObjectnessRule {
  float cell = 0.2f;          // m, BEV cell of the clustering (8-connected)
  float min_range = 1.6f;     // m from the sensor (BEV): nearer points are the ego's own roof
                              // and the no-return placeholders (NetConfig::near_range)
  float slice_lo = 0.4f;      // m above the ground: the slice that is clustered (above the
                              // ground's own relief within a 12 m neighbourhood)
  float slice_hi = 2.0f;
  float max_length = 16.0f;   // m, extent of a cluster along its principal axis
  float max_width = 4.0f;     // m, across it
  float max_height = 4.5f;    // m above the ground that the cluster's columns reach at most
  float min_height = 0.6f;    // m above the ground that some column of the cluster reaches
  // A cell's column rises from the slice through its points while no gap between them is wider
  // than overhead_gap + overhead_gap_per_m * its range; what lies above a wider gap (a canopy,
  // a sign, a roof over a parked car) is not part of what stands there. The beams' vertical
  // spacing, 1.33 degrees, is 0.023 m per metre of range.
  float overhead_gap = 0.6f;
  float overhead_gap_per_m = 0.03f;
};

// One 8-connected cluster of the slice's cells.
struct BevCluster {
  double x = 0, y = 0;          // centroid of its slice points, m
  double length = 0, width = 0; // m, along and across its principal axis
  float top = 0;                // m above the ground, the highest of its cells' columns
  int points = 0;               // slice points
  bool object_like = false;     // fits every bound of the rule
};

struct BevClusters {
  std::vector<BevCluster> clusters;
  std::vector<int> of_point;    // per point: its cluster, -1 where none (ground, over a column,
                                // far)
};

// Throws std::invalid_argument when ground.size() != points.size().
BevClusters bev_clusters(const std::vector<LidarPoint>& points, const std::vector<float>& ground,
                         const ObjectnessRule& rule = {});

// Per point of `points`: whether it lies in the columns of an object-like cluster, at a height
// above the ground (`ground`, one level per point: ground_levels) of at least rule.slice_lo.
std::vector<char> object_like_points(const std::vector<LidarPoint>& points, const std::vector<float>& ground,
                                     const ObjectnessRule& rule = {});

}  // namespace model
