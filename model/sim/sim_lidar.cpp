// The ray caster: per-azimuth bins of solids sorted by their nearest BEV distance, so a ray
// tests only the few solids in its column and stops once nothing closer can follow.
#include "model/sim/sim_lidar.h"

#include <algorithm>
#include <cmath>

#include "model/sim/sim_rng.h"

namespace model {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2 * kPi;
constexpr double kInside = 0.003;  // owned returns are kept this far inside their box (m)
constexpr double kGrow = 0.003;    // other returns this close to a box are dropped (m)

// The ego's roof in the sensor frame (the sensor sits 0.37 m above it, 0.6 m behind the
// windscreen), fitted to the ego returns per low ring of a real nuScenes scan (746, 673,
// ... 24 on rings 0-10); a share of the rays passes its rounded edges to the ground.
constexpr double kEgoRoofZ = -0.37, kEgoRoofHalfWidth = 0.8, kEgoRoofBack = -0.9, kEgoRoofFront = 0.6;
constexpr double kEgoRoofHit = 0.7;
constexpr float kEgoReflect = 30.0f;
constexpr unsigned char kSegEgo = 31;  // lidarseg vehicle.ego
// Glass: the share of rays that return from the room behind (the rest give no return).
constexpr double kGlassInterior = 0.3;
// Dark objects (base reflectance under kDarkReflect: black paint, tyres) lose returns,
// more at long range; the ground does not (it is seen at steep angles up close).
constexpr float kDarkReflect = 12.0f;
constexpr double kDarkDropout = 0.35;
// Overall intensity scale, set so that the median intensity of simulated scans matches the
// real keyframe's (12).
constexpr double kIntensityGain = 0.88;

// Azimuth interval of a shape seen from the sensor, and its nearest BEV distance.
struct Span {
  double lo = 0, hi = 0, dmin = 0;
  bool full = false;
};

double wrap_pi(double a) {
  while (a > kPi) a -= kTwoPi;
  while (a <= -kPi) a += kTwoPi;
  return a;
}

Span rect_span(double cx, double cy, double yaw, double hl, double hw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double ox = -cx * c - cy * s, oy = cx * s - cy * c;  // sensor origin in the box frame
  Span sp;
  sp.dmin = std::hypot(std::max(std::fabs(ox) - hl, 0.0), std::max(std::fabs(oy) - hw, 0.0));
  if (sp.dmin < 0.05) {
    sp.full = true;
    sp.dmin = 0;
    return sp;
  }
  const double ac = std::atan2(cy, cx);
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < 4; ++i) {
    const double a = (i & 1) ? hl : -hl, b = (i & 2) ? hw : -hw;
    const double rel = wrap_pi(std::atan2(cy + a * s + b * c, cx + a * c - b * s) - ac);
    lo = std::min(lo, rel), hi = std::max(hi, rel);
  }
  sp.lo = ac + lo - 1e-4, sp.hi = ac + hi + 1e-4;
  return sp;
}

Span circle_span(double cx, double cy, double r) {
  Span sp;
  const double d = std::hypot(cx, cy);
  if (d <= r + 0.05) {
    sp.full = true;
    return sp;
  }
  const double half = std::asin(r / d), ac = std::atan2(cy, cx);
  sp.lo = ac - half - 1e-4, sp.hi = ac + half + 1e-4, sp.dmin = d - r;
  return sp;
}

Span solid_span(const SimSolid& s) {
  return s.shape == SimShape::box ? rect_span(s.cx, s.cy, s.yaw, s.hx, s.hy) : circle_span(s.cx, s.cy, s.hx);
}

// Column k holds items [start[k], start[k+1]) sorted by dmin.
struct Bins {
  std::vector<int> start, item;
  std::vector<float> dmin;
};

Bins make_bins(const std::vector<Span>& spans, int n, double az0, double step) {
  Bins b;
  b.start.assign(n + 1, 0);
  auto for_each_bin = [&](const Span& sp, auto&& fn) {
    if (sp.full) {
      for (int k = 0; k < n; ++k) fn(k);
      return;
    }
    const int k_lo = static_cast<int>(std::ceil((sp.lo - az0) / step));
    const int k_hi = static_cast<int>(std::floor((sp.hi - az0) / step));
    for (int k = k_lo; k <= k_hi && k < k_lo + n; ++k) fn(((k % n) + n) % n);
  };
  for (const Span& sp : spans) for_each_bin(sp, [&](int k) { ++b.start[k + 1]; });
  for (int k = 0; k < n; ++k) b.start[k + 1] += b.start[k];
  b.item.resize(b.start[n]);
  b.dmin.resize(b.start[n]);
  std::vector<int> fill(b.start.begin(), b.start.end() - 1);
  for (int i = 0; i < static_cast<int>(spans.size()); ++i) {
    for_each_bin(spans[i], [&](int k) {
      b.item[fill[k]] = i;
      b.dmin[fill[k]] = static_cast<float>(spans[i].dmin);
      ++fill[k];
    });
  }
  for (int k = 0; k < n; ++k) {  // insertion sort: columns are short
    for (int i = b.start[k] + 1; i < b.start[k + 1]; ++i) {
      for (int j = i; j > b.start[k] && b.dmin[j - 1] > b.dmin[j]; --j) {
        std::swap(b.dmin[j - 1], b.dmin[j]);
        std::swap(b.item[j - 1], b.item[j]);
      }
    }
  }
  return b;
}

// Where a ray entered a solid: |cos| of the incidence angle, and for boxes the face (axis
// 0: +-hx, 1: +-hy, 2: top or bottom) and the hit point in the box frame.
struct Entry {
  double cos_inc = 0;
  int axis = -1;
  double lx = 0, ly = 0, z = 0;
};

// Ray from the origin along unit d: entry distance into the solid (or < 0).
double intersect(const SimSolid& s, double c, double sn, const double d[3], Entry& e) {
  if (s.shape == SimShape::box) {
    const double o[3] = {-s.cx * c - s.cy * sn, s.cx * sn - s.cy * c, 0.0};
    const double dl[3] = {d[0] * c + d[1] * sn, -d[0] * sn + d[1] * c, d[2]};
    const double lo[3] = {-s.hx, -s.hy, s.z0}, hi[3] = {s.hx, s.hy, s.z1};
    double t0 = 0, t1 = 1e30;
    int axis = -1;
    for (int i = 0; i < 3; ++i) {
      if (std::fabs(dl[i]) < 1e-12) {
        if (o[i] < lo[i] || o[i] > hi[i]) return -1;
        continue;
      }
      double ta = (lo[i] - o[i]) / dl[i], tb = (hi[i] - o[i]) / dl[i];
      if (ta > tb) std::swap(ta, tb);
      if (ta > t0) t0 = ta, axis = i;
      t1 = std::min(t1, tb);
      if (t0 > t1) return -1;
    }
    if (axis < 0) return -1;  // origin inside
    e.cos_inc = std::fabs(dl[axis]);
    e.axis = axis;
    e.lx = o[0] + t0 * dl[0], e.ly = o[1] + t0 * dl[1], e.z = t0 * dl[2];
    return t0;
  }
  if (s.shape == SimShape::cylinder) {
    const double a = d[0] * d[0] + d[1] * d[1];
    if (a < 1e-12) return -1;
    const double b = -2 * (s.cx * d[0] + s.cy * d[1]);
    const double cc = s.cx * s.cx + s.cy * s.cy - s.hx * s.hx;
    const double disc = b * b - 4 * a * cc;
    if (disc < 0) return -1;
    const double t = (-b - std::sqrt(disc)) / (2 * a);
    if (t <= 0) return -1;
    const double z = t * d[2];
    if (z >= s.z0 && z <= s.z1) {
      const double nx = (t * d[0] - s.cx) / s.hx, ny = (t * d[1] - s.cy) / s.hx;
      e.cos_inc = std::fabs(nx * d[0] + ny * d[1]);
      return t;
    }
    if (z > s.z1 && d[2] < 0) {  // through the top cap
      const double tc = s.z1 / d[2];
      const double px = tc * d[0] - s.cx, py = tc * d[1] - s.cy;
      if (px * px + py * py <= s.hx * s.hx) {
        e.cos_inc = std::fabs(d[2]);
        return tc;
      }
    }
    return -1;
  }
  const double cz = 0.5 * (s.z0 + s.z1);
  const double b = -2 * (s.cx * d[0] + s.cy * d[1] + cz * d[2]);
  const double cc = s.cx * s.cx + s.cy * s.cy + cz * cz - s.hx * s.hx;
  const double disc = b * b - 4 * cc;
  if (disc < 0) return -1;
  const double t = (-b - std::sqrt(disc)) / 2;
  if (t <= 0) return -1;
  e.cos_inc = std::fabs(((t * d[0] - s.cx) * d[0] + (t * d[1] - s.cy) * d[1] + (t * d[2] - cz) * d[2]) / s.hx);
  return t;
}

// Is a facade hit on glass? Upper floors: windows in the middle half of each cell; the
// ground floor: shop fronts and doors over most of it. Roofs and parapets are wall.
bool on_glass(const SimSolid& s, const Entry& e) {
  if (s.surface != SimSurface::facade || e.axis == 2 || e.axis < 0) return false;
  const double along = e.axis == 0 ? e.ly + s.hy : e.lx + s.hx;
  const double zl = e.z - s.z0;
  if (zl > s.z1 - s.z0 - 0.8 || zl < 0) return false;
  const double fu = std::fmod(along, s.cell_u) / s.cell_u;
  const int floor = static_cast<int>(zl / s.cell_z);
  const double fz = std::fmod(zl, s.cell_z) / s.cell_z;
  if (floor == 0) return fu > 0.12 && fu < 0.88 && fz > 0.05 && fz < 0.78;
  return fu > 0.25 && fu < 0.75 && fz > 0.3 && fz < 0.8;
}

// A uniform number in [0, 1) fixed by the ray and a key (porosity, glass): deterministic
// without consuming the scan's random stream.
double ray_hash(uint64_t seed, uint64_t ray, uint64_t key) {
  return static_cast<double>(sim_mix(sim_mix(seed, ray), key) >> 11) * 0x1.0p-53;
}

// An annotated box with its yaw's cosine and sine.
struct BoxFrame {
  SimBoxGeom g;
  double c = 1, s = 0;
  void to_box(double x, double y, double& lx, double& ly) const {
    lx = (x - g.cx) * c + (y - g.cy) * s;
    ly = -(x - g.cx) * s + (y - g.cy) * c;
  }
  bool inside_grown(double x, double y, double z, double grow) const {
    if (z < g.z0 - grow || z > g.z1 + grow) return false;
    double lx, ly;
    to_box(x, y, lx, ly);
    return std::fabs(lx) <= g.hl + grow && std::fabs(ly) <= g.hw + grow;
  }
  // Moves p into the box shrunk by kInside (range noise can push a hit through a face).
  void clamp_into(double p[3]) const {
    double lx, ly;
    to_box(p[0], p[1], lx, ly);
    lx = std::clamp(lx, -g.hl + kInside, g.hl - kInside);
    ly = std::clamp(ly, -g.hw + kInside, g.hw - kInside);
    p[2] = std::clamp(p[2], g.z0 + kInside, g.z1 - kInside);
    p[0] = g.cx + lx * c - ly * s;
    p[1] = g.cy + lx * s + ly * c;
  }
};

// N(0, 1) approximated by a scaled sum of four 16-bit uniforms (Irwin-Hall): cheap, exact
// in its first two moments, tails cut at 3.5 sigma, which is all range noise needs.
double fast_normal(SimRng& rng) {
  const uint64_t r = rng.next();
  const double sum = static_cast<double>((r & 0xFFFF) + ((r >> 16) & 0xFFFF) + ((r >> 32) & 0xFFFF) + (r >> 48)) *
                     (1.0 / 65536.0);
  return (sum - 2.0) * 1.7320508075688772;
}

// Intensity of a return: the surface's reflectance, half Lambertian in the incidence
// angle, a mild fall-off with range and a log-normal gain (sigma 0.75: surface texture,
// dirt, wetness), which spreads each material as widely as on real nuScenes scans.
double return_intensity(double reflect, double cos_inc, double range, double max_range, SimRng& rng) {
  const double gain = std::exp(0.75 * fast_normal(rng));
  const double v = kIntensityGain * reflect * (0.5 + 0.5 * cos_inc) * (1.0 - 0.25 * range / max_range) * gain;
  return std::round(std::clamp(v, 0.0, 255.0));
}

}  // namespace

SimScan cast_lidar_scan(const LidarSpec& spec, const std::vector<SimSolid>& solids,
                        const std::vector<SimBoxGeom>& boxes, const SimGroundFn& ground, uint64_t seed) {
  SimRng rng(seed);
  const int n_az = spec.azimuth_steps, n_beam = spec.beams;
  const double step = kTwoPi / n_az;
  const double az0 = rng.uniform(0, step);
  std::vector<double> se(n_beam), ce(n_beam);
  for (int b = 0; b < n_beam; ++b) {
    const double el = (spec.elevation_lo_deg + (spec.elevation_hi_deg - spec.elevation_lo_deg) * b / (n_beam - 1)) *
                      kPi / 180.0;
    se[b] = std::sin(el), ce[b] = std::cos(el);
  }
  std::vector<Span> solid_spans, box_spans;
  solid_spans.reserve(solids.size());
  for (const SimSolid& s : solids) solid_spans.push_back(solid_span(s));
  for (const SimBoxGeom& g : boxes) box_spans.push_back(rect_span(g.cx, g.cy, g.yaw, g.hl, g.hw));
  const Bins sbins = make_bins(solid_spans, n_az, az0, step);
  const Bins bbins = make_bins(box_spans, n_az, az0, step);
  std::vector<double> sc(solids.size()), ss(solids.size());
  for (size_t i = 0; i < solids.size(); ++i) sc[i] = std::cos(solids[i].yaw), ss[i] = std::sin(solids[i].yaw);
  std::vector<BoxFrame> frames(boxes.size());
  for (size_t j = 0; j < boxes.size(); ++j) frames[j] = {boxes[j], std::cos(boxes[j].yaw), std::sin(boxes[j].yaw)};

  SimScan scan;
  scan.points.reserve(n_az * n_beam);
  scan.labels.reserve(n_az * n_beam);
  scan.box_points.assign(boxes.size(), 0);
  scan.box_unoccluded.assign(boxes.size(), 0);
  std::vector<double> caz(n_az), saz(n_az);
  for (int k = 0; k < n_az; ++k) caz[k] = std::cos(az0 + k * step), saz[k] = std::sin(az0 + k * step);
  std::vector<float> ground_t(n_beam);
  for (int b = 0; b < n_beam; ++b) ground_t[b] = se[b] < -1e-6 ? static_cast<float>(-spec.sensor_height / se[b]) : 1e30f;

  // A ray without a return, written as nuScenes writes it: just behind the sensor, on the
  // line x = 0, z = 0.032 y, with the intensities measured on a real scan's placeholders
  // (30 % exactly 3, 5 % exactly 1, the rest spread log-uniformly over 4-90).
  auto no_return = [&](int b) {
    if (!spec.no_return_points) return;
    const double y = -rng.uniform(0.065, 0.37);
    const double ui = rng.uniform();
    const double inten = ui < 0.05 ? 1.0 : (ui < 0.35 ? 3.0 : std::exp(rng.uniform(std::log(4.0), std::log(90.0))));
    scan.points.push_back({0.0f, static_cast<float>(y), static_cast<float>(0.032 * y),
                           static_cast<float>(std::round(inten)), static_cast<float>(b)});
    scan.labels.push_back(0);
  };
  constexpr int kEgoHit = -2;
  for (int k = 0; k < n_az; ++k) {
    const double ca = caz[k], sa = saz[k];
    for (int b = 0; b < n_beam; ++b) {
      const double d[3] = {ce[b] * ca, ce[b] * sa, se[b]};
      const uint64_t ray = static_cast<uint64_t>(k) * n_beam + b;
      double best = std::min<double>(spec.max_range, ground_t[b]);
      int hit = -1;  // solid index; -1 ground (when best < max_range); kEgoHit the ego's roof
      double hit_cos = std::fabs(se[b]);
      bool glass = false;
      if (spec.ego_body && se[b] < 0) {
        const double t = kEgoRoofZ / se[b];
        const double x = t * d[0], y = t * d[1];
        if (std::fabs(x) < kEgoRoofHalfWidth && y > kEgoRoofBack && y < kEgoRoofFront &&
            ray_hash(seed, ray, 0xE60ull) < kEgoRoofHit)
          best = t, hit = kEgoHit;
      }
      for (int i = sbins.start[k]; hit != kEgoHit && i < sbins.start[k + 1]; ++i) {
        if (sbins.dmin[i] > best * ce[b]) break;
        const int si = sbins.item[i];
        const SimSolid& s = solids[si];
        Entry e;
        const double t = intersect(s, sc[si], ss[si], d, e);
        if (t <= 0 || t >= best) continue;
        // Foliage and fences are porous: a share of the rays passes through.
        if (s.porosity > 0 && ray_hash(seed, ray, static_cast<uint64_t>(si)) < s.porosity) continue;
        best = t, hit = si, hit_cos = e.cos_inc, glass = on_glass(s, e);
      }
      const bool ground_hit = hit == -1 && best < spec.max_range;
      if (hit == -1 && !ground_hit) {  // no return within range
        no_return(b);
        continue;
      }
      unsigned char label = 0;
      float reflect = 0;
      int owner = -1;
      float lift = 0;
      if (hit == kEgoHit) {
        label = kSegEgo, reflect = kEgoReflect;
      } else if (hit >= 0) {
        label = solids[hit].label, reflect = solids[hit].reflect, owner = solids[hit].owner;
      } else {
        ground(best * d[0], best * d[1], label, reflect, lift);
        if (lift != 0) best = (spec.sensor_height - lift) / -se[b];  // uneven ground, one correction step
      }
      if (glass) {  // glass: mostly no return; now and then the room behind it answers
        const double u = ray_hash(seed, ray, 0x61A55ull);
        if (u > kGlassInterior) {
          no_return(b);
          continue;
        }
        best += 1.0 + 3.0 * u / kGlassInterior;
        reflect *= 0.6f;
        if (best >= spec.max_range) {
          no_return(b);
          continue;
        }
      }
      const double u_drop = rng.uniform();
      if (best < spec.min_range) {
        no_return(b);
        continue;
      }
      // Dropout: random, at grazing incidence (the ground less: its rough surface scatters
      // back), on dark objects (more with range) and on far ground.
      const double far = best / spec.max_range;
      double p_drop = spec.dropout + std::max(0.0, (ground_hit ? 0.2 : 0.6) * (1.0 - hit_cos / (ground_hit ? 0.04 : 0.1)));
      if (hit >= 0 && reflect < kDarkReflect) p_drop += kDarkDropout * (1.0 - reflect / kDarkReflect) * std::sqrt(far);
      if (ground_hit) p_drop += 0.1 * far * far;
      if (u_drop < p_drop) {
        no_return(b);
        continue;
      }
      const double noise = spec.range_noise * fast_normal(rng);
      double r = best + noise;
      const bool spurious = u_drop > 1 - 0.0006;
      if (spurious) r = rng.uniform(spec.min_range, best);  // spurious return: noise
      double p[3] = {r * d[0], r * d[1], r * d[2]};
      if (spurious) {
        label = 0, reflect = 2, owner = -1;
      } else if (owner >= 0) {
        frames[owner].clamp_into(p);
      }
      bool keep = true;
      for (int i = bbins.start[k]; keep && i < bbins.start[k + 1]; ++i)
        if (bbins.item[i] != owner && frames[bbins.item[i]].inside_grown(p[0], p[1], p[2], kGrow)) keep = false;
      if (!keep) {
        no_return(b);
        continue;
      }
      if (owner >= 0) ++scan.box_points[owner];
      scan.points.push_back({static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]),
                             static_cast<float>(return_intensity(reflect, hit_cos, best, spec.max_range, rng)),
                             static_cast<float>(b)});
      scan.labels.push_back(label);
    }
  }

  // Unoccluded returns of each box: rays through its solids that reach them before the ground.
  std::vector<std::vector<int>> parts(boxes.size());
  for (size_t i = 0; i < solids.size(); ++i)
    if (solids[i].owner >= 0) parts[solids[i].owner].push_back(static_cast<int>(i));
  std::vector<int> beams;
  for (size_t j = 0; j < boxes.size(); ++j) {
    const SimBoxGeom& g = boxes[j];
    const Span& sp = box_spans[j];
    if (sp.dmin > spec.max_range || parts[j].empty()) continue;
    const int k_lo = sp.full ? 0 : static_cast<int>(std::ceil((sp.lo - az0) / step));
    const int k_hi = sp.full ? n_az - 1 : static_cast<int>(std::floor((sp.hi - az0) / step));
    // Beams that pass above the box at its nearest distance, or reach the ground before it, miss it.
    beams.clear();
    for (int b = 0; b < n_beam; ++b) {
      if (se[b] > 0 && sp.dmin * se[b] / ce[b] > g.z1) continue;
      if (se[b] < 0 && ground_t[b] * ce[b] < sp.dmin) continue;
      beams.push_back(b);
    }
    for (int kk = k_lo; kk <= k_hi && kk < k_lo + n_az; ++kk) {
      const int k = ((kk % n_az) + n_az) % n_az;
      for (int b : beams) {
        const double d[3] = {ce[b] * caz[k], ce[b] * saz[k], se[b]};
        for (int si : parts[j]) {
          Entry e;
          const double t = intersect(solids[si], sc[si], ss[si], d, e);
          if (t > spec.min_range && t < spec.max_range && t < ground_t[b]) {
            ++scan.box_unoccluded[j];
            break;
          }
        }
      }
    }
  }
  return scan;
}

}  // namespace model
