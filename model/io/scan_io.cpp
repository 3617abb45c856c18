// Scan files: nuScenes .pcd.bin (5 float32), KITTI .bin (4 float32), .pcd through PCL,
// and the per-point label sidecar. Sizes and values are checked before anything is used.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "model/dataset.h"
#include "model/input_file.h"
#include "model/io/parsers.h"

namespace model::io {

std::vector<LidarPoint> parse_scan_bin(std::string_view bytes, const std::string& path, int floats_per_point) {
  static const char* const kFields[] = {"x", "y", "z", "intensity", "ring"};
  if (floats_per_point != 4 && floats_per_point != 5)
    throw DataError(path + ": internal: floats_per_point must be 4 or 5");
  const size_t record = sizeof(float) * static_cast<size_t>(floats_per_point);
  if (bytes.empty()) throw DataError(path + ": empty scan (0 bytes; expected points of " +
                                     std::to_string(floats_per_point) + " float32)");
  if (bytes.size() % record != 0)
    throw DataError(path + ": scan size " + std::to_string(bytes.size()) + " bytes is not a multiple of " +
                    std::to_string(record) + " (" + std::to_string(floats_per_point) +
                    " float32 per point): odd-sized or truncated file");
  const size_t n = bytes.size() / record;
  std::vector<LidarPoint> pts(n);
  float v[5] = {0, 0, 0, 0, 0};
  for (size_t i = 0; i < n; ++i) {
    std::memcpy(v, bytes.data() + i * record, record);  // unaligned-safe; little endian as written
    for (int k = 0; k < floats_per_point; ++k)
      if (!std::isfinite(v[k]))
        throw DataError(path + ": point " + std::to_string(i) + ": field '" + kFields[k] +
                        "': expected a finite float32, got " + std::to_string(v[k]));
    pts[i] = LidarPoint{v[0], v[1], v[2], v[3], floats_per_point == 5 ? v[4] : 0.0f};
  }
  return pts;
}

int count_points_in_box(const std::vector<LidarPoint>& points, const Box& b) {
  int n = 0;
  for (const LidarPoint& p : points) n += b.contains(p.x, p.y, p.z);
  return n;
}

void kitti_points_to_project_frame(std::vector<LidarPoint>& points) {
  for (LidarPoint& p : points) {
    float xv = p.x, yv = p.y;
    p.x = -yv;  // right = -left
    p.y = xv;   // forward
  }
}

}  // namespace model::io

namespace model {

using io::parse_scan_bin;

void load_points(Scene& scene) {
  if (scene.scan_path.empty()) throw DataError("scene " + scene.sample_token + ": no scan path");
  std::string ext = std::filesystem::path(scene.scan_path).extension().string();
  if (ext == ".pcd") {
    scene.points = io::read_pcd_points(scene.scan_path);
    return;
  }
  std::string bytes = read_file(scene.scan_path);
  if (scene.dataset == "kitti") {
    scene.points = parse_scan_bin(bytes, scene.scan_path, 4);
    io::kitti_points_to_project_frame(scene.points);
  } else {
    scene.points = parse_scan_bin(bytes, scene.scan_path, 5);
  }
}

std::vector<unsigned char> load_point_labels(const Scene& scene, size_t num_points) {
  if (scene.lidarseg_path.empty())
    throw DataError("scene " + scene.sample_token + ": no per-point label file (lidarseg.json has no row for it)");
  std::string bytes = read_file(scene.lidarseg_path);
  if (bytes.size() != num_points)
    throw DataError(scene.lidarseg_path + ": " + std::to_string(bytes.size()) + " labels, expected one uint8 per point (" +
                    std::to_string(num_points) + " points in " + scene.scan_path + ")");
  return std::vector<unsigned char>(bytes.begin(), bytes.end());
}

}  // namespace model
