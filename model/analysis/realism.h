// How close a simulated world is to a real one: per-keyframe statistics of a scan and its
// boxes (points per ring, height and intensity histograms, points in boxes, clutter, points
// per object against distance), and the comparison of real keyframes against the 5-95 %
// band of the same numbers over simulated keyframes. Pure functions over Scene; no UI.
#pragma once

#include <string>
#include <vector>

#include "model/scene.h"

namespace model {

// Histogram layouts shared by both worlds.
constexpr int kRealismRings = 32;
constexpr int kRealismHeightBins = 36;        // sensor-frame z from -3 m in 0.25 m bins
constexpr double kRealismHeightLo = -3.0, kRealismHeightStep = 0.25;
constexpr int kRealismIntensityBins = 16;     // log-like edges, see realism_intensity_edges()
constexpr double kRealismGroundLift = 0.3;    // ground: ground_levels() (analysis/ground.h) + 0.3 m
constexpr double kRealismObjectRange = 50.0;  // objects farther than this are not counted
// A keyframe's median intensity of an object group counts when its boxes hold this many points.
constexpr int kRealismMinObjectPoints = 20;
// Points nearer than this (BEV) to the sensor are the ego's body and, on nuScenes scans, the
// placeholders written for rays without a return; "returns" below are the points beyond.
constexpr double kRealismNear = 1.6;

// Object groups of the per-object statistics ("car", "pedestrian", "barrier").
const std::vector<std::string>& realism_object_groups();
// Lower edges of the intensity bins (16 values, the last bin is open to 255).
const std::vector<double>& realism_intensity_edges();
// Upper edges of the distance bins of the points-per-object curves (m).
const std::vector<double>& realism_distance_edges();

struct RealismObject {
  int group = -1;       // index into realism_object_groups()
  double distance = 0;  // BEV distance of the box centre from the sensor (m)
  int points = 0;       // scan points inside the box
};

// What one keyframe's scan looks like, as shares (each histogram sums to 1).
struct KeyframeRealism {
  std::string sample_token;
  int points = 0;
  std::vector<double> ring_share;       // kRealismRings: returns on each ring / points
  std::vector<double> height_share;     // kRealismHeightBins
  std::vector<double> intensity_share;  // kRealismIntensityBins
  double z_median = 0, intensity_median = 0;
  double in_box_share = 0;   // points inside any annotated box (any category)
  double clutter_share = 0;  // points above the ground rule in no box
  double ground_share = 0;   // points at or below the ground rule
  double near_share = 0;     // points within kRealismNear of the sensor
  std::vector<RealismObject> objects;  // boxes of the object groups within kRealismObjectRange
  // Per object group: the median intensity of the points in its boxes within
  // kRealismObjectRange, or -1 when they hold fewer than kRealismMinObjectPoints points. The
  // pooled intensity histogram cannot tell a world whose barriers are all bright plastic from
  // one of dark concrete ones; this can.
  std::vector<double> object_intensity;
};

// Measures a keyframe whose points are loaded. Throws std::invalid_argument (naming the
// sample) when it holds no points.
KeyframeRealism measure_keyframe_realism(const Scene& scene);

// Per point: true when it is at or below the ground rule (5th percentile of z in its 4 m
// BEV cell plus 0.3 m).
std::vector<bool> realism_ground_mask(const std::vector<LidarPoint>& points);

// One summary number of the real world against the simulated band.
struct RealismStat {
  std::string name;         // "clutter_share", ...
  std::string what;         // one line for the report
  double real = 0;          // median over the real keyframes
  double p5 = 0, p50 = 0, p95 = 0;  // over the simulated keyframes that have the number
  int n_sim = 0, n_real = 0;
  bool one_sided = false;   // a distance to the pooled simulated histogram: only p95 bounds it
  bool inside = false;      // real within [p5, p95] (one-sided: real <= p95)
  bool available = false;   // both worlds have the number (enough keyframes)
};

// A curve over bins: the real value and the simulated 5/50/95 % per bin.
struct RealismCurve {
  std::string name;
  std::vector<double> x;  // bin centre (ring, z, intensity bin index, distance)
  std::vector<double> real, p5, p50, p95;
  std::vector<bool> real_valid, sim_valid;  // per bin: the world has a value there
};

struct RealismReport {
  int sim_keyframes = 0, real_keyframes = 0;
  std::vector<RealismStat> stats;
  RealismCurve rings, height, intensity;
  std::vector<RealismCurve> object_points;  // one per object group: median points per distance bin
  int inside_count() const;
  int available_count() const;
};

// Compares real keyframes against simulated ones. Throws std::invalid_argument when either
// list is empty.
RealismReport compare_realism(const std::vector<KeyframeRealism>& sim, const std::vector<KeyframeRealism>& real);

// The report as markdown: the statistics table (real, simulated band, verdict) and the
// points-per-object table. `sim_label` / `real_label` name the two dataroots.
std::string realism_markdown(const RealismReport& report, const std::string& sim_label, const std::string& real_label);

}  // namespace model
