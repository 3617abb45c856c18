// libspatiallidar_pcd.so: .pcd scans through PCL (pcl::PCDReader, PointXYZI; ring = 0), so
// only a process that reads a .pcd maps PCL (and the VTK it links). pcd.cpp loads it.
#include <cmath>
#include <string>
#include <vector>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "model/dataset.h"
#include "model/io/module_loader.h"
#include "model/scene.h"

namespace model::io {
namespace {

std::vector<LidarPoint> read_points(const std::string& path) {
  pcl::PointCloud<pcl::PointXYZI> cloud;
  pcl::PCDReader reader;
  int rc = -1;
  try {
    rc = reader.read(path, cloud);
  } catch (const std::exception& e) {
    throw DataError(path + ": unreadable PCD file (" + e.what() + ")");
  }
  if (rc < 0) throw DataError(path + ": unreadable PCD file (PCL PCDReader error " + std::to_string(rc) + ")");
  std::vector<LidarPoint> pts;
  pts.reserve(cloud.size());
  const bool organized = cloud.height > 1;
  for (size_t i = 0; i < cloud.size(); ++i) {
    const pcl::PointXYZI& p = cloud[i];
    // In an organized cloud a NaN position is a beam without a return: no point.
    if (organized && (std::isnan(p.x) || std::isnan(p.y) || std::isnan(p.z))) continue;
    const float v[4] = {p.x, p.y, p.z, p.intensity};
    static const char* const kFields[] = {"x", "y", "z", "intensity"};
    for (int k = 0; k < 4; ++k)
      if (!std::isfinite(v[k]))
        throw DataError(path + ": point " + std::to_string(i) + ": field '" + kFields[k] + "': expected a finite value");
    pts.push_back({p.x, p.y, p.z, p.intensity, 0.0f});
  }
  return pts;
}

}  // namespace

}  // namespace model::io

// Fills *out, or returns 1 with the DataError message in *error.
SL_MODULE_EXPORT int sl_pcd_read_points(const char* path, std::vector<model::LidarPoint>* out, std::string* error) {
  try {
    *out = model::io::read_points(path);
    return 0;
  } catch (const std::exception& e) {
    *error = e.what();
    return 1;
  }
}
