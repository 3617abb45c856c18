// The loaders' parsers, exposed so they can be fed from memory (unit tests, libFuzzer).
// Each takes the bytes or text of one file plus the path used in error messages and
// throws model::DataError naming the file, the record (line / token) and the field.
#pragma once

#include <cstdint>
#include <functional>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "model/dataset.h"
#include "model/input_file.h"
#include "model/scene.h"

namespace model::io {

// ---------------------------------------------------------------- binary scans

// `floats_per_point` float32 values per point, little endian: 5 for nuScenes .pcd.bin
// (x, y, z, intensity, ring), 4 for KITTI velodyne .bin (x, y, z, reflectance; ring = 0).
// Points are returned as stored (no frame change). Throws for a size that is not a
// multiple of the record size and for a non-finite value (naming the point index).
std::vector<LidarPoint> parse_scan_bin(std::string_view bytes, const std::string& path,
                                       int floats_per_point);

// Points inside a box (BEV oriented rectangle, z within centre +- h/2): how num_lidar_pts is
// counted from a scan. Points and box in the same frame.
int count_points_in_box(const std::vector<LidarPoint>& points, const Box& box);

// ---------------------------------------------------------------- KITTI object layout

struct KittiCalib {
  Eigen::Matrix3d r0_rect = Eigen::Matrix3d::Identity();               // R0_rect
  Eigen::Matrix4d tr_velo_to_cam = Eigen::Matrix4d::Identity();         // Tr_velo_to_cam (3x4 + [0 0 0 1])
};

struct KittiLabel {
  int line = 0;  // 1-based line in the label file
  std::string type;
  double h = 0, w = 0, l = 0;  // metres
  double x = 0, y = 0, z = 0;  // bottom centre, rectified camera frame
  double rotation_y = 0;       // about the camera y axis (pointing down), 0 = facing camera +x
};

// calib/*.txt: "KEY: v v v ..." lines; R0_rect (9 values) and Tr_velo_to_cam (12) are
// required (raw-data spellings R_rect / Tr_velo_cam are accepted too).
KittiCalib parse_kitti_calib(std::string_view text, const std::string& path);

// label_2/*.txt: 15 (or 16 with score) space-separated fields per line. Unknown types
// (not one of KITTI's Car, Van, Truck, Pedestrian, Person_sitting, Cyclist, Tram, Misc,
// DontCare) are an error; DontCare lines are dropped.
std::vector<KittiLabel> parse_kitti_label(std::string_view text, const std::string& path);

// One label to a box in this project's sensor frame (+x right, +y forward, +z up):
// camera -> velodyne via inverse(R0_rect * Tr_velo_to_cam), then x = -y_velo, y = x_velo.
// num_lidar_pts is left 0 (counted by the loader from the scan).
Box kitti_label_to_box(const KittiLabel& label, const KittiCalib& calib);

// KITTI velodyne (x forward, y left) -> project frame (x right, y forward), in place.
void kitti_points_to_project_frame(std::vector<LidarPoint>& points);

// ---------------------------------------------------------------- PCD boxes sidecar

// <name>.boxes.json: [{"class" | "category", "x","y","z","l","w","h","yaw", "token",
// optional "num_lidar_pts", optional "instance_token"}]. "class" must be one of the eight
// docs/qa_rules.md classes or "none"; "category" is a nuScenes category name (unmapped -> none).
// Boxes without num_lidar_pts get -1 (the loader counts them from the scan).
std::vector<Box> parse_pcd_boxes_json(std::string_view text, const std::string& path,
                                      const std::string& default_token_prefix);

// ---------------------------------------------------------------- nuScenes tables

struct Pose {
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // normalised
};

// Every row carries its array position, its token and, when a field is bad, the first
// problem as one line ("<path>: record <token>: field 'rotation': ..."). A row that is
// not an object or has no string token is fatal (DataError).
struct RowBase {
  size_t index = 0;
  std::string token;
  std::string error;  // empty: the row is usable
};
struct SensorRow : RowBase { std::string channel; };
struct CalibratedSensorRow : RowBase { std::string sensor_token; Pose pose; };
struct EgoPoseRow : RowBase { Pose pose; };
struct SampleDataRow : RowBase {
  std::string sample_token, ego_pose_token, calibrated_sensor_token, filename;
  int64_t timestamp = 0;
  bool is_key_frame = false;
};
struct SampleRow : RowBase { std::string scene_token; int64_t timestamp = 0; };
struct SceneRow : RowBase { std::string name, log_token; };
struct LogRow : RowBase {};
struct CategoryRow : RowBase { std::string name; };
struct InstanceRow : RowBase { std::string category_token; };
struct AnnotationRow : RowBase {
  std::string sample_token, instance_token;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // [w, l, h]
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  int num_lidar_pts = 0;
};
struct LidarsegRow : RowBase { std::string sample_data_token, filename; };

// Table text (a JSON array of objects) is read element by element: only the current row
// is held as JSON, so a 500 MB sample_annotation.json needs no DOM of the whole file.
// Throws DataError when the text is not a JSON array of objects with string tokens.
void parse_sensor_table(std::istream& in, const std::string& path, const std::function<void(SensorRow&&)>& sink);
void parse_calibrated_sensor_table(std::istream& in, const std::string& path,
                                   const std::function<void(CalibratedSensorRow&&)>& sink);
void parse_ego_pose_table(std::istream& in, const std::string& path, const std::function<void(EgoPoseRow&&)>& sink);
void parse_sample_data_table(std::istream& in, const std::string& path,
                             const std::function<void(SampleDataRow&&)>& sink);
void parse_sample_table(std::istream& in, const std::string& path, const std::function<void(SampleRow&&)>& sink);
void parse_scene_table(std::istream& in, const std::string& path, const std::function<void(SceneRow&&)>& sink);
void parse_log_table(std::istream& in, const std::string& path, const std::function<void(LogRow&&)>& sink);
void parse_category_table(std::istream& in, const std::string& path, const std::function<void(CategoryRow&&)>& sink);
void parse_instance_table(std::istream& in, const std::string& path, const std::function<void(InstanceRow&&)>& sink);
void parse_sample_annotation_table(std::istream& in, const std::string& path,
                                   const std::function<void(AnnotationRow&&)>& sink);
void parse_lidarseg_table(std::istream& in, const std::string& path, const std::function<void(LidarsegRow&&)>& sink);

// split.json beside the tables: {"train": [scene names], "val": [...], ...} -> (scene -> split).
std::vector<std::pair<std::string, std::string>> parse_split_json(std::string_view text, const std::string& path);

// Official nuScenes split of a scene name for a version ("v1.0-mini" uses mini_train /
// mini_val; other versions train / val / test); "" when the scene is in none. The split
// lists are compiled into the library (assets/nuscenes_splits.json).
std::string official_nuscenes_split(const std::string& version, const std::string& scene_name);

// ---------------------------------------------------------------- PCD scans

struct PcdField {
  std::string name;
  int size = 4;     // bytes per value: 1, 2, 4, 8
  char type = 'F';  // F float, I signed, U unsigned
  int count = 1;    // values per point
};
struct PcdHeader {
  enum class Data { ascii, binary, binary_compressed };
  std::vector<PcdField> fields;
  uint64_t width = 0, height = 0, points = 0;
  Data data = Data::ascii;
  size_t data_offset = 0;    // first byte after the DATA line
  uint64_t point_bytes = 0;  // one point over all fields
  bool organized() const { return height > 1; }
};

// The header of a .pcd file (`bytes` holds at least its first 64 KiB, `file_size` is the whole
// file's), checked so that PCL never reads past the end or allocates from a bogus POINTS:
// x, y, z (and intensity, when present) must be float32; POINTS = WIDTH x HEIGHT; the binary
// body must fit the file. Throws DataError naming the file and the header line.
PcdHeader parse_pcd_header(std::string_view bytes, uint64_t file_size, const std::string& path);
PcdHeader read_pcd_header(const std::string& path);

// Reads a .pcd file through PCL (PointXYZI; ring = 0) once its header passed. In an organized
// cloud (HEIGHT > 1) a point whose x, y or z is NaN is a missing return and is dropped; any
// other non-finite value is an error. Throws DataError naming the file.
std::vector<LidarPoint> read_pcd_points(const std::string& path);

// Loaders behind load_dataset().
Dataset load_nuscenes(const LoadOptions& options);
Dataset load_kitti(const LoadOptions& options);
Dataset load_pcd(const LoadOptions& options);

}  // namespace model::io
