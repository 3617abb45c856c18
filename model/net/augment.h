// Training-time augmentation of a scan's points only: ray dropout, range jitter, intensity
// scale and offset, and thinning of beams. Boxes, QA records and their targets are not
// touched, so a training step sees the original scene's questions and answers. Nothing
// moves the scene's geometry (no flips or rotations): relations are ego-relative and would
// need the QA to be regenerated (turn_points below is for per-point labels only). Torch-free.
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
// stay in their order; intensities stay in 0..255. `kept` (optional) receives, for each output
// point, the index of the input point it came from, so per-point labels can follow the drop.
std::vector<LidarPoint> augment_points(const std::vector<LidarPoint>& points, const PointAugment& a, uint64_t seed,
                                       std::vector<uint32_t>* kept = nullptr);

// The points a training step feeds the encoder for `scene` (its points loaded): augmented
// per (seed, scan, step) when `a` is enabled, else the scan itself. The scene, its boxes
// and the questions built from it are left as they are. step < 0: the frozen-encoder cache.
// `kept` as for augment_points (every index when `a` is off).
std::vector<LidarPoint> training_points(const Scene& scene, const PointAugment& a, uint64_t seed, int64_t step,
                                        std::vector<uint32_t>* kept = nullptr);

// For training on per-point labels only (encoder pretraining): the scan turned about the
// sensor's z axis by `yaw` (radians, counter-clockwise), after mirroring it across the x axis
// (y -> -y) when `mirror`. Count, order, z, intensity and ring are kept, so per-point labels
// stay aligned. It teaches the segmentation head that a car is a car wherever it stands,
// instead of where the simulator's roads put cars. Never for QA training: the relations are
// ego-relative, and a turned scan would change "left" and "in front".
std::vector<LidarPoint> turn_points(const std::vector<LidarPoint>& points, double yaw, bool mirror);

// The turn of pretraining step `step`: a yaw uniform in [0, 2 pi) and a mirror half the time,
// the same for the same (seed, step).
struct ScanTurn {
  double yaw = 0;
  bool mirror = false;
};
ScanTurn scan_turn(uint64_t seed, int64_t step);

// labels[kept[k]] for every k: the per-point labels of an augmented scan. Throws
// std::out_of_range when an index is past the labels.
std::vector<unsigned char> labels_of_kept(const std::vector<unsigned char>& labels, const std::vector<uint32_t>& kept);

// A scan and its per-point labels, one label per point.
struct LabelledPoints {
  std::vector<LidarPoint> points;
  std::vector<unsigned char> labels;
};

// What encoder pretraining step `step` trains on: the scene's points augmented as in
// training_points (the labels of dropped points dropped with them), then turned by
// scan_turn(seed, step) when `turn`. `labels` has one entry per scene point, else
// std::invalid_argument.
LabelledPoints pretraining_points(const Scene& scene, const std::vector<unsigned char>& labels, const PointAugment& a,
                                  bool turn, uint64_t seed, int64_t step);

}  // namespace model
