// Training-time augmentation of a scan's points only: ray dropout, range jitter, intensity
// scale and offset, and thinning of beams. Boxes, QA records and their targets are not
// touched, so a training step sees the original scene's questions and answers. Nothing
// moves the scene's geometry (no flips or rotations): relations are ego-relative and would
// need the QA to be regenerated. Torch-free.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model/scene.h"

namespace model {

struct PointAugment {
  bool enabled = false;
  double dropout = 0.08;          // share of returns removed at random
  double jitter_m = 0.02;         // sigma of an extra range error along each ray (m)
  double intensity_scale_lo = 0.8, intensity_scale_hi = 1.25;  // one gain per scan
  double intensity_offset = 3.0;  // one offset per scan in [-offset, +offset]
  double thin_chance = 0.25;      // chance that a scan loses some beams
  int thin_rings_max = 8;         // ... 1 to this many whole rings
};

// "dropout=0.1,jitter=0.03,scale=0.8:1.2,offset=4,thin=0.3:6" (any subset; "on" = defaults)
// -> enabled options. Throws std::invalid_argument naming the bad field.
PointAugment parse_point_augment(const std::string& spec);

// An augmented copy of `points`, the same for the same seed. Points whose return is kept
// stay in their order; intensities stay in 0..255.
std::vector<LidarPoint> augment_points(const std::vector<LidarPoint>& points, const PointAugment& a, uint64_t seed);

// The points a training step feeds the encoder for `scene` (its points loaded): augmented
// per (seed, scan, step) when `a` is enabled, else the scan itself. The scene, its boxes
// and the questions built from it are left as they are. step < 0: the frozen-encoder cache.
std::vector<LidarPoint> training_points(const Scene& scene, const PointAugment& a, uint64_t seed, int64_t step);

}  // namespace model
