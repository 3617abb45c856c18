#include "model/analysis/objectness.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace model {
namespace {

// Cells are keyed by their integer coordinates; far or non-finite coordinates never reach
// here (the caller keeps |x|,|y| <= kReach).
constexpr double kReach = 200.0;
using Key = uint64_t;
Key key(int32_t i, int32_t j) { return (uint64_t(uint32_t(i)) << 32) | uint64_t(uint32_t(j)); }

struct Cell {
  int32_t i = 0, j = 0;
  int cluster = -1;
  std::vector<float> heights;  // of its points above the slice's floor, m above the ground
  float top = 0;               // of the column that stands on the slice (column_top)
  bool in_slice = false;
};

// The highest of the sorted heights that is joined to the lowest by no gap wider than
// max_gap: what stands on the ground, without the canopy, sign or roof over it.
float column_top(const std::vector<float>& sorted, float max_gap) {
  float top = sorted.front();
  for (float h : sorted) {
    if (h - top > max_gap) break;
    top = h;
  }
  return top;
}

struct Cluster {
  std::vector<size_t> cells;
};

// Extent of the cell centres along their principal axis and across it (plus one cell).
void extent(const std::vector<Cell>& cells, const Cluster& k, double cell, double* length, double* width) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (size_t c : k.cells) mean += Eigen::Vector2d(cells[c].i, cells[c].j);
  mean /= static_cast<double>(k.cells.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (size_t c : k.cells) {
    const Eigen::Vector2d d = Eigen::Vector2d(cells[c].i, cells[c].j) - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  const Eigen::Vector2d major = es.eigenvectors().col(1), minor = es.eigenvectors().col(0);
  double lo[2] = {1e30, 1e30}, hi[2] = {-1e30, -1e30};
  for (size_t c : k.cells) {
    const Eigen::Vector2d d = Eigen::Vector2d(cells[c].i, cells[c].j) - mean;
    const double u = d.dot(major), v = d.dot(minor);
    lo[0] = std::min(lo[0], u), hi[0] = std::max(hi[0], u);
    lo[1] = std::min(lo[1], v), hi[1] = std::max(hi[1], v);
  }
  *length = (hi[0] - lo[0] + 1) * cell;
  *width = (hi[1] - lo[1] + 1) * cell;
}

}  // namespace

BevClusters bev_clusters(const std::vector<LidarPoint>& points, const std::vector<float>& ground,
                         const ObjectnessRule& rule) {
  if (ground.size() != points.size())
    throw std::invalid_argument("bev_clusters: " + std::to_string(ground.size()) + " ground levels for " +
                                std::to_string(points.size()) + " points");
  // Every point above the slice's floor marks its cell; the slice's points make the cell one
  // that clusters.
  std::vector<Cell> cells;
  std::unordered_map<Key, size_t> index;
  std::vector<int64_t> cell_of(points.size(), -1);
  for (size_t n = 0; n < points.size(); ++n) {
    const LidarPoint& p = points[n];
    const float h = p.z - ground[n];
    if (!(std::fabs(p.x) <= kReach && std::fabs(p.y) <= kReach && h >= rule.slice_lo)) continue;
    if (double(p.x) * p.x + double(p.y) * p.y < double(rule.min_range) * rule.min_range) continue;
    const int32_t i = static_cast<int32_t>(std::floor(p.x / rule.cell));
    const int32_t j = static_cast<int32_t>(std::floor(p.y / rule.cell));
    auto [it, fresh] = index.try_emplace(key(i, j), cells.size());
    if (fresh) cells.push_back(Cell{i, j});
    Cell& c = cells[it->second];
    c.heights.push_back(h);
    if (h <= rule.slice_hi) c.in_slice = true;
    cell_of[n] = static_cast<int64_t>(it->second);
  }
  for (Cell& c : cells) {
    std::sort(c.heights.begin(), c.heights.end());
    const double range = std::hypot((c.i + 0.5) * rule.cell, (c.j + 0.5) * rule.cell);
    c.top = column_top(c.heights, static_cast<float>(rule.overhead_gap + rule.overhead_gap_per_m * range));
    std::vector<float>().swap(c.heights);
  }
  // 8-connected clusters of the slice's cells (a flood fill).
  std::vector<Cluster> clusters;
  std::vector<size_t> stack;
  for (size_t s = 0; s < cells.size(); ++s) {
    if (!cells[s].in_slice || cells[s].cluster >= 0) continue;
    const int id = static_cast<int>(clusters.size());
    clusters.emplace_back();
    cells[s].cluster = id;
    stack.assign(1, s);
    while (!stack.empty()) {
      const size_t c = stack.back();
      stack.pop_back();
      clusters[id].cells.push_back(c);
      for (int32_t di = -1; di <= 1; ++di)
        for (int32_t dj = -1; dj <= 1; ++dj) {
          const auto it = index.find(key(cells[c].i + di, cells[c].j + dj));
          if (it == index.end()) continue;
          Cell& nb = cells[it->second];
          if (nb.in_slice && nb.cluster < 0) {
            nb.cluster = id;
            stack.push_back(it->second);
          }
        }
    }
  }
  BevClusters out;
  out.clusters.resize(clusters.size());
  for (size_t k = 0; k < clusters.size(); ++k) {
    BevCluster& b = out.clusters[k];
    for (size_t c : clusters[k].cells) b.top = std::max(b.top, cells[c].top);
    extent(cells, clusters[k], rule.cell, &b.length, &b.width);
    b.object_like = b.length <= rule.max_length && b.width <= rule.max_width && b.top <= rule.max_height &&
                    b.top >= rule.min_height;
  }
  out.of_point.assign(points.size(), -1);
  for (size_t n = 0; n < points.size(); ++n) {
    if (cell_of[n] < 0) continue;
    const Cell& cell = cells[static_cast<size_t>(cell_of[n])];
    if (points[n].z - ground[n] > cell.top) continue;  // over the column: a canopy, a sign
    const int k = cell.cluster;
    out.of_point[n] = k;
    if (k >= 0 && points[n].z - ground[n] <= rule.slice_hi) {
      BevCluster& b = out.clusters[static_cast<size_t>(k)];
      b.x += points[n].x, b.y += points[n].y, ++b.points;
    }
  }
  for (BevCluster& b : out.clusters)
    if (b.points > 0) b.x /= b.points, b.y /= b.points;
  return out;
}

std::vector<char> object_like_points(const std::vector<LidarPoint>& points, const std::vector<float>& ground,
                                     const ObjectnessRule& rule) {
  const BevClusters bc = bev_clusters(points, ground, rule);
  std::vector<char> out(points.size(), 0);
  for (size_t n = 0; n < points.size(); ++n)
    out[n] = bc.of_point[n] >= 0 && bc.clusters[static_cast<size_t>(bc.of_point[n])].object_like;
  return out;
}

}  // namespace model
