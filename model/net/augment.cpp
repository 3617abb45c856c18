// Point augmentation with its own splitmix64 stream (same bytes on every standard library).
#include "model/net/augment.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "model/sim/sim_rng.h"

namespace model {

namespace {

double parse_number(const std::string& field, const std::string& text) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v))
    throw std::invalid_argument("augment: field '" + field + "': expected a number, got '" + text + "'");
  return v;
}

void check_range(const std::string& field, double v, double lo, double hi) {
  if (v < lo || v > hi) {
    std::ostringstream o;
    o << "augment: field '" << field << "': " << v << " is outside [" << lo << ", " << hi << "]";
    throw std::invalid_argument(o.str());
  }
}

}  // namespace

PointAugment parse_point_augment(const std::string& spec) {
  PointAugment a;
  a.enabled = true;
  if (spec.empty() || spec == "on") return a;
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("augment: '" + item + "' is not key=value");
    const std::string key = item.substr(0, eq), val = item.substr(eq + 1);
    auto pair = [&](double& lo, double& hi) {
      const auto colon = val.find(':');
      if (colon == std::string::npos) {
        lo = hi = parse_number(key, val);
      } else {
        lo = parse_number(key, val.substr(0, colon)), hi = parse_number(key, val.substr(colon + 1));
      }
      if (lo > hi) throw std::invalid_argument("augment: field '" + key + "': low end above high end");
    };
    if (key == "dropout") {
      a.dropout = parse_number(key, val), check_range(key, a.dropout, 0, 0.9);
    } else if (key == "jitter") {
      a.jitter_m = parse_number(key, val), check_range(key, a.jitter_m, 0, 0.5);
    } else if (key == "scale") {
      pair(a.intensity_scale_lo, a.intensity_scale_hi);
      check_range(key, a.intensity_scale_lo, 0.1, 10), check_range(key, a.intensity_scale_hi, 0.1, 10);
    } else if (key == "offset") {
      a.intensity_offset = parse_number(key, val), check_range(key, a.intensity_offset, 0, 100);
    } else if (key == "thin") {
      double chance = 0, rings = 0;
      pair(chance, rings);
      if (val.find(':') == std::string::npos) rings = a.thin_rings_max;
      check_range(key, chance, 0, 1), check_range(key, rings, 1, 31);
      a.thin_chance = chance, a.thin_rings_max = static_cast<int>(rings);
    } else {
      throw std::invalid_argument("augment: unknown field '" + key + "' (dropout, jitter, scale, offset, thin)");
    }
  }
  return a;
}

std::vector<LidarPoint> augment_points(const std::vector<LidarPoint>& points, const PointAugment& a, uint64_t seed,
                                       std::vector<uint32_t>* kept) {
  if (kept) kept->clear();
  if (!a.enabled) {
    if (kept)
      for (size_t i = 0; i < points.size(); ++i) kept->push_back(static_cast<uint32_t>(i));
    return points;
  }
  SimRng rng(sim_mix(seed, sim_tag("augment")));
  const double scale = rng.uniform(a.intensity_scale_lo, a.intensity_scale_hi);
  const double offset = rng.uniform(-a.intensity_offset, a.intensity_offset);
  bool drop_ring[64] = {};
  if (rng.chance(a.thin_chance)) {  // whole beams lost, as on a sensor with fewer lasers
    const int n = rng.range(1, std::max(1, a.thin_rings_max));
    for (int i = 0; i < n; ++i) drop_ring[rng.range(0, 31)] = true;
  }
  std::vector<LidarPoint> out;
  out.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const LidarPoint& p = points[i];
    const int ring = std::clamp(static_cast<int>(std::lround(p.ring)), 0, 63);
    if (drop_ring[ring] || rng.chance(a.dropout)) continue;
    LidarPoint q = p;
    const double r = std::sqrt(double(p.x) * p.x + double(p.y) * p.y + double(p.z) * p.z);
    if (r > 0.5 && a.jitter_m > 0) {  // along the ray, as a range error would be
      const double f = std::max(0.0, r + rng.normal(0, a.jitter_m)) / r;
      q.x = static_cast<float>(p.x * f), q.y = static_cast<float>(p.y * f), q.z = static_cast<float>(p.z * f);
    }
    q.intensity = static_cast<float>(std::round(std::clamp(p.intensity * scale + offset, 0.0, 255.0)));
    out.push_back(q);
    if (kept) kept->push_back(static_cast<uint32_t>(i));
  }
  return out;
}

std::vector<LidarPoint> training_points(const Scene& scene, const PointAugment& a, uint64_t seed, int64_t step,
                                        std::vector<uint32_t>* kept) {
  uint64_t key = sim_mix(seed, sim_tag(scene.sample_token.c_str()));
  key = sim_mix(key, static_cast<uint64_t>(step + 1));
  return augment_points(scene.points, a, key, kept);
}

std::vector<unsigned char> labels_of_kept(const std::vector<unsigned char>& labels, const std::vector<uint32_t>& kept) {
  std::vector<unsigned char> out;
  out.reserve(kept.size());
  for (uint32_t i : kept) out.push_back(labels.at(i));
  return out;
}

std::vector<LidarPoint> turn_points(const std::vector<LidarPoint>& points, double yaw, bool mirror) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  std::vector<LidarPoint> out(points);
  for (LidarPoint& p : out) {
    const double x = p.x, y = mirror ? -double(p.y) : double(p.y);
    p.x = static_cast<float>(c * x - s * y);
    p.y = static_cast<float>(s * x + c * y);
  }
  return out;
}

ScanTurn scan_turn(uint64_t seed, int64_t step) {
  SimRng rng(sim_mix(sim_mix(seed, sim_tag("turn")), static_cast<uint64_t>(step)));
  ScanTurn t;
  t.yaw = rng.uniform(0.0, 2.0 * M_PI);
  t.mirror = rng.chance(0.5);
  return t;
}

LabelledPoints pretraining_points(const Scene& scene, const std::vector<unsigned char>& labels, const PointAugment& a,
                                  bool turn, uint64_t seed, int64_t step) {
  if (labels.size() != scene.points.size())
    throw std::invalid_argument(scene.sample_token + ": " + std::to_string(labels.size()) + " labels for " +
                                std::to_string(scene.points.size()) + " points");
  LabelledPoints out;
  std::vector<uint32_t> kept;
  out.points = training_points(scene, a, seed, step, &kept);
  out.labels = labels_of_kept(labels, kept);
  if (turn) {
    const ScanTurn t = scan_turn(seed, step);
    out.points = turn_points(out.points, t.yaw, t.mirror);
  }
  return out;
}

}  // namespace model
