#include "model/analysis/ground.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace model {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t i = static_cast<size_t>(pos);
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (pos - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

std::vector<float> ground_levels(const std::vector<LidarPoint>& points, int reach) {
  // A cell index; far or non-finite coordinates share the edge cells (a float-to-integer cast
  // out of range is undefined).
  auto cell = [](float v) {
    const double c = std::floor(double(v) / kGroundCell);
    return static_cast<int32_t>(c >= -1e9 && c <= 1e9 ? c : (c > 0 ? 1e9 : -1e9));
  };
  auto key = [](int32_t i, int32_t j) { return (uint64_t(uint32_t(i)) << 32) | uint64_t(uint32_t(j)); };
  std::unordered_map<uint64_t, std::vector<double>> cells;
  for (const LidarPoint& p : points) cells[key(cell(p.x), cell(p.y))].push_back(p.z);
  std::unordered_map<uint64_t, double> level;
  level.reserve(cells.size());
  for (auto& [k, zs] : cells) level[k] = quantile(std::move(zs), kGroundQuantile);
  std::unordered_map<uint64_t, double> reached;
  const std::unordered_map<uint64_t, double>* use = &level;
  if (reach > 0) {
    reached.reserve(level.size());
    for (const auto& [k, z] : level) {
      const int32_t i = static_cast<int32_t>(k >> 32), j = static_cast<int32_t>(k & 0xffffffffu);
      double lo = z;
      for (int32_t di = -reach; di <= reach; ++di)
        for (int32_t dj = -reach; dj <= reach; ++dj) {
          const auto it = level.find(key(i + di, j + dj));
          if (it != level.end()) lo = std::min(lo, it->second);
        }
      reached[k] = lo;
    }
    use = &reached;
  }
  std::vector<float> out(points.size());
  for (size_t n = 0; n < points.size(); ++n) out[n] = static_cast<float>(use->at(key(cell(points[n].x), cell(points[n].y))));
  return out;
}

}  // namespace model
