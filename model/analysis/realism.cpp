// Realism statistics of a keyframe and the comparison of two worlds. Every number is
// computed by one rule for both worlds (the scan and its boxes as loaded), so a difference
// is a difference of the worlds, not of the bookkeeping.
#include "model/analysis/realism.h"

#include "model/analysis/ground.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace model {

namespace {

double median(const std::vector<double>& v) { return quantile(v, 0.5); }

// Half the L1 distance between two share histograms: 0 = equal, 1 = disjoint.
double total_variation(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += std::fabs(a[i] - b[i]);
  return 0.5 * s;
}

int object_group(const Box& b) {
  if (b.cls == ObjectClass::car) return 0;
  if (b.cls == ObjectClass::pedestrian) return 1;
  if (b.category == "movable_object.barrier") return 2;
  return -1;
}

int intensity_bin(double v) {
  const auto& e = realism_intensity_edges();
  int k = 0;
  while (k + 1 < static_cast<int>(e.size()) && v >= e[k + 1]) ++k;
  return k;
}

void normalise(std::vector<double>& h, double n) {
  if (n > 0)
    for (double& x : h) x /= n;
}

// An annotated box ready for point tests.
// Box::contains behind a bounding-circle rejection: most points are far from most boxes.
struct BoxTest {
  const Box* box;
  double r2;  // squared radius of the footprint's circumcircle
  bool contains(const LidarPoint& p) const {
    const double dx = p.x - box->x, dy = p.y - box->y;
    return dx * dx + dy * dy <= r2 && box->contains(p.x, p.y, p.z);
  }
};

}  // namespace

const std::vector<std::string>& realism_object_groups() {
  static const std::vector<std::string> g = {"car", "pedestrian", "barrier"};
  return g;
}

const std::vector<double>& realism_intensity_edges() {
  static const std::vector<double> e = {0, 1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192};
  return e;
}

const std::vector<double>& realism_distance_edges() {
  static const std::vector<double> e = {10, 20, 30, 40, 50};
  return e;
}

std::vector<bool> realism_ground_mask(const std::vector<LidarPoint>& points) {
  const std::vector<float> level = ground_levels(points);
  std::vector<bool> ground(points.size());
  for (size_t i = 0; i < points.size(); ++i) ground[i] = points[i].z <= level[i] + kRealismGroundLift;
  return ground;
}

KeyframeRealism measure_keyframe_realism(const Scene& scene) {
  if (scene.points.empty())
    throw std::invalid_argument("sample " + scene.sample_token + ": no points (realism needs a loaded, non-empty scan)");
  KeyframeRealism k;
  k.sample_token = scene.sample_token;
  const auto& pts = scene.points;
  k.points = static_cast<int>(pts.size());
  k.ring_share.assign(kRealismRings, 0);
  k.height_share.assign(kRealismHeightBins, 0);
  k.intensity_share.assign(kRealismIntensityBins, 0);

  std::vector<BoxTest> tests;
  std::vector<int> box_group;  // per box: its object group when within kRealismObjectRange, else -1
  for (const Box& b : scene.boxes) {
    const double r = 0.5 * std::hypot(b.l, b.w) + 1e-6;
    tests.push_back({&b, r * r});
    box_group.push_back(std::hypot(b.x, b.y) <= kRealismObjectRange ? object_group(b) : -1);
  }
  std::vector<int> box_points(tests.size(), 0);
  std::vector<std::vector<double>> group_intensity(realism_object_groups().size());
  const std::vector<bool> ground = realism_ground_mask(pts);
  std::vector<double> zs, is;
  zs.reserve(pts.size()), is.reserve(pts.size());
  int in_box = 0, clutter = 0, on_ground = 0, near = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const LidarPoint& p = pts[i];
    const int ring = std::clamp(static_cast<int>(std::lround(p.ring)), 0, kRealismRings - 1);
    if (p.x * p.x + p.y * p.y < kRealismNear * kRealismNear) ++near;
    else k.ring_share[ring] += 1;
    const int hb = std::clamp(static_cast<int>(std::floor((p.z - kRealismHeightLo) / kRealismHeightStep)), 0,
                              kRealismHeightBins - 1);
    k.height_share[hb] += 1;
    k.intensity_share[intensity_bin(p.intensity)] += 1;
    zs.push_back(p.z), is.push_back(p.intensity);
    bool any = false, counted = false;
    for (size_t j = 0; j < tests.size(); ++j)
      if (tests[j].contains(p)) {
        ++box_points[j], any = true;
        if (box_group[j] >= 0 && !counted) group_intensity[box_group[j]].push_back(p.intensity), counted = true;
      }
    if (any) ++in_box;
    if (ground[i]) ++on_ground;
    else if (!any) ++clutter;
  }
  const double n = static_cast<double>(pts.size());
  normalise(k.ring_share, n), normalise(k.height_share, n), normalise(k.intensity_share, n);
  k.z_median = median(zs), k.intensity_median = median(is);
  k.in_box_share = in_box / n, k.clutter_share = clutter / n, k.ground_share = on_ground / n, k.near_share = near / n;
  for (size_t j = 0; j < tests.size(); ++j)
    if (box_group[j] >= 0) k.objects.push_back({box_group[j], std::hypot(tests[j].box->x, tests[j].box->y), box_points[j]});
  for (const auto& v : group_intensity)
    k.object_intensity.push_back(v.size() >= size_t(kRealismMinObjectPoints) ? median(v) : -1.0);
  return k;
}

int RealismReport::inside_count() const {
  int n = 0;
  for (const auto& s : stats) n += s.available && s.inside;
  return n;
}

int RealismReport::available_count() const {
  int n = 0;
  for (const auto& s : stats) n += s.available;
  return n;
}

namespace {

using Getter = double (*)(const KeyframeRealism&);

// Mean share histogram of a set of keyframes.
std::vector<double> pooled(const std::vector<KeyframeRealism>& ks, const std::vector<double> KeyframeRealism::*field) {
  std::vector<double> m((ks.front().*field).size(), 0);
  for (const auto& k : ks)
    for (size_t i = 0; i < m.size(); ++i) m[i] += (k.*field)[i];
  for (double& x : m) x /= static_cast<double>(ks.size());
  return m;
}

// Distance of each simulated keyframe's histogram to the pool of the others, and of each
// real keyframe's to the pool of all simulated ones.
void histogram_distance(const std::vector<KeyframeRealism>& sim, const std::vector<KeyframeRealism>& real,
                        const std::vector<double> KeyframeRealism::*field, std::vector<double>& sim_d,
                        std::vector<double>& real_d) {
  const std::vector<double> pool = pooled(sim, field);
  const double n = static_cast<double>(sim.size());
  for (const auto& k : sim) {
    if (sim.size() < 2) {
      sim_d.push_back(0);
      continue;
    }
    std::vector<double> others(pool.size());
    for (size_t i = 0; i < pool.size(); ++i) others[i] = (n * pool[i] - (k.*field)[i]) / (n - 1);
    sim_d.push_back(total_variation(k.*field, others));
  }
  for (const auto& k : real) real_d.push_back(total_variation(k.*field, pool));
}

RealismStat make_stat(const std::string& name, const std::string& what, const std::vector<double>& sim,
                      const std::vector<double>& real, bool one_sided, size_t min_sim) {
  RealismStat s;
  s.name = name, s.what = what, s.one_sided = one_sided;
  s.n_sim = static_cast<int>(sim.size()), s.n_real = static_cast<int>(real.size());
  s.available = sim.size() >= min_sim && !real.empty();
  if (!sim.empty()) s.p5 = quantile(sim, 0.05), s.p50 = quantile(sim, 0.5), s.p95 = quantile(sim, 0.95);
  if (!real.empty()) s.real = median(real);
  s.inside = s.available && s.real <= s.p95 && (one_sided || s.real >= s.p5);
  return s;
}

RealismCurve share_curve(const std::string& name, const std::vector<KeyframeRealism>& sim,
                         const std::vector<KeyframeRealism>& real, const std::vector<double> KeyframeRealism::*field,
                         double x0, double dx) {
  RealismCurve c;
  c.name = name;
  const size_t n = (sim.front().*field).size();
  const std::vector<double> real_pool = pooled(real, field);
  for (size_t i = 0; i < n; ++i) {
    std::vector<double> v;
    for (const auto& k : sim) v.push_back((k.*field)[i]);
    c.x.push_back(x0 + dx * static_cast<double>(i));
    c.real.push_back(real_pool[i]);
    c.p5.push_back(quantile(v, 0.05)), c.p50.push_back(quantile(v, 0.5)), c.p95.push_back(quantile(v, 0.95));
    c.real_valid.push_back(true), c.sim_valid.push_back(true);
  }
  return c;
}

// Points at a 10 m equivalent: a box's count scales with 1 / distance^2.
double points_at_10m(const RealismObject& o) { return o.points * (o.distance / 10.0) * (o.distance / 10.0); }

}  // namespace

RealismReport compare_realism(const std::vector<KeyframeRealism>& sim, const std::vector<KeyframeRealism>& real) {
  if (sim.empty()) throw std::invalid_argument("realism: no simulated keyframes to compare against");
  if (real.empty()) throw std::invalid_argument("realism: no real keyframes to compare");
  RealismReport r;
  r.sim_keyframes = static_cast<int>(sim.size()), r.real_keyframes = static_cast<int>(real.size());
  const size_t min_sim = std::min<size_t>(10, sim.size());
  auto scalar = [&](const std::string& name, const std::string& what, Getter get) {
    std::vector<double> s, q;
    for (const auto& k : sim) s.push_back(get(k));
    for (const auto& k : real) q.push_back(get(k));
    r.stats.push_back(make_stat(name, what, s, q, false, min_sim));
  };
  auto distance = [&](const std::string& name, const std::string& what, const std::vector<double> KeyframeRealism::*f) {
    std::vector<double> s, q;
    histogram_distance(sim, real, f, s, q);
    r.stats.push_back(make_stat(name, what, s, q, true, min_sim));
  };
  scalar("points", "points per keyframe", [](const KeyframeRealism& k) { return double(k.points); });
  scalar("near_share", "share of points within 1.6 m of the sensor (ego body, no-return placeholders)",
         [](const KeyframeRealism& k) { return k.near_share; });
  distance("ring_distance", "returns (beyond 1.6 m) per ring: distance (half L1) to the pooled simulated profile",
           &KeyframeRealism::ring_share);
  scalar("upper_ring_share", "share of points that are returns on rings 16-31 (the upper half of the beams)",
         [](const KeyframeRealism& k) {
           double s = 0;
           for (int i = kRealismRings / 2; i < kRealismRings; ++i) s += k.ring_share[i];
           return s;
         });
  distance("height_distance", "height histogram: distance (TV) to the pooled simulated histogram",
           &KeyframeRealism::height_share);
  scalar("z_median", "median point height z (m, sensor frame)", [](const KeyframeRealism& k) { return k.z_median; });
  distance("intensity_distance", "intensity histogram: distance (TV) to the pooled simulated histogram",
           &KeyframeRealism::intensity_share);
  scalar("intensity_median", "median intensity (0-255)", [](const KeyframeRealism& k) { return k.intensity_median; });
  scalar("in_box_share", "share of points inside annotated boxes (any category)",
         [](const KeyframeRealism& k) { return k.in_box_share; });
  scalar("clutter_share", "share of points above the ground rule in no box",
         [](const KeyframeRealism& k) { return k.clutter_share; });
  scalar("ground_share", "share of points at or below the ground rule", [](const KeyframeRealism& k) { return k.ground_share; });
  const auto& groups = realism_object_groups();
  for (int g = 0; g < static_cast<int>(groups.size()); ++g) {
    std::vector<double> s, q;
    auto per_keyframe = [&](const std::vector<KeyframeRealism>& ks, std::vector<double>& out) {
      for (const auto& k : ks) {
        std::vector<double> v;
        for (const auto& o : k.objects)
          if (o.group == g) v.push_back(points_at_10m(o));
        if (!v.empty()) out.push_back(median(v));
      }
    };
    per_keyframe(sim, s), per_keyframe(real, q);
    r.stats.push_back(make_stat("object_points_" + groups[g],
                                groups[g] + " boxes within 50 m: median points x (distance / 10 m)^2", s, q, false,
                                min_sim));
  }
  for (int g = 0; g < static_cast<int>(groups.size()); ++g) {
    std::vector<double> s, q;
    auto have = [g](const KeyframeRealism& k) { return size_t(g) < k.object_intensity.size() && k.object_intensity[g] >= 0; };
    for (const auto& k : sim)
      if (have(k)) s.push_back(k.object_intensity[g]);
    for (const auto& k : real)
      if (have(k)) q.push_back(k.object_intensity[g]);
    r.stats.push_back(make_stat("object_intensity_" + groups[g],
                                "median intensity of the points in " + groups[g] + " boxes within 50 m (keyframes with >= " +
                                    std::to_string(kRealismMinObjectPoints) + " of them)",
                                s, q, false, min_sim));
  }

  r.rings = share_curve("returns per ring", sim, real, &KeyframeRealism::ring_share, 0, 1);
  r.height = share_curve("height z (m)", sim, real, &KeyframeRealism::height_share,
                         kRealismHeightLo + kRealismHeightStep / 2, kRealismHeightStep);
  r.intensity = share_curve("intensity bin", sim, real, &KeyframeRealism::intensity_share, 0, 1);
  const auto& edges = realism_distance_edges();
  for (int g = 0; g < static_cast<int>(groups.size()); ++g) {
    RealismCurve c;
    c.name = groups[g];
    double lo = 0;
    for (double hi : edges) {
      std::vector<double> s, q;
      for (const auto& k : sim)
        for (const auto& o : k.objects)
          if (o.group == g && o.distance >= lo && o.distance < hi) s.push_back(o.points);
      for (const auto& k : real)
        for (const auto& o : k.objects)
          if (o.group == g && o.distance >= lo && o.distance < hi) q.push_back(o.points);
      c.x.push_back(0.5 * (lo + hi));
      c.sim_valid.push_back(s.size() >= 3), c.real_valid.push_back(!q.empty());
      c.p5.push_back(quantile(s, 0.05)), c.p50.push_back(quantile(s, 0.5)), c.p95.push_back(quantile(s, 0.95));
      c.real.push_back(median(q));
      lo = hi;
    }
    r.object_points.push_back(std::move(c));
  }
  return r;
}

std::string realism_markdown(const RealismReport& r, const std::string& sim_label, const std::string& real_label) {
  std::ostringstream o;
  char buf[512];
  o << "# Realism: " << real_label << " against " << sim_label << "\n\n";
  o << r.real_keyframes << " real keyframe(s) against " << r.sim_keyframes
    << " simulated keyframes. Each real number (the median over the real keyframes) is compared with the 5-95 % band "
       "of the same number over the simulated keyframes. Ground: the 5th percentile of z in each 4 m BEV cell plus "
       "0.3 m. Distances (TV, half the L1 distance of two share histograms) compare a keyframe with the pooled "
       "simulated histogram (a simulated keyframe: with the pool of the others); they are bounded above only.\n\n";
  std::snprintf(buf, sizeof buf, "**%d of %d statistics inside the band.**\n\n", r.inside_count(), r.available_count());
  o << buf;
  o << "| statistic | real | sim 5 % | sim median | sim 95 % | n sim | verdict | what |\n";
  o << "|---|---:|---:|---:|---:|---:|---|---|\n";
  for (const auto& s : r.stats) {
    const char* verdict = !s.available ? "n/a" : (s.inside ? "inside" : (s.real > s.p95 ? "above" : "below"));
    const char* fmt = std::fabs(s.p95) >= 100 || std::fabs(s.real) >= 100 ? "| %s | %.0f | %.0f | %.0f | %.0f | %d | %s | %s |\n"
                                                                          : "| %s | %.3f | %.3f | %.3f | %.3f | %d | %s | %s |\n";
    std::snprintf(buf, sizeof buf, fmt, s.name.c_str(), s.real, s.p5, s.p50, s.p95, s.n_sim, verdict, s.what.c_str());
    o << buf;
  }
  o << "\n## Points per object against distance\n\n"
       "Median points per box in each distance bin (real), against the 5 / 50 / 95 % of the simulated boxes in the bin.\n\n";
  o << "| group | distance (m) | real median | sim 5 % | sim median | sim 95 % |\n|---|---|---:|---:|---:|---:|\n";
  const auto& edges = realism_distance_edges();
  for (const auto& c : r.object_points) {
    double lo = 0;
    for (size_t i = 0; i < c.x.size(); ++i) {
      std::string real_s = c.real_valid[i] ? std::to_string(static_cast<long>(std::lround(c.real[i]))) : "-";
      if (c.sim_valid[i])
        std::snprintf(buf, sizeof buf, "| %s | %.0f-%.0f | %s | %.0f | %.0f | %.0f |\n", c.name.c_str(), lo, edges[i],
                      real_s.c_str(), c.p5[i], c.p50[i], c.p95[i]);
      else
        std::snprintf(buf, sizeof buf, "| %s | %.0f-%.0f | %s | - | - | - |\n", c.name.c_str(), lo, edges[i], real_s.c_str());
      o << buf;
      lo = edges[i];
    }
  }
  return o.str();
}

}  // namespace model
