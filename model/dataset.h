// Loading a dataroot (nuScenes layout, KITTI object layout, or PCD files) into Scenes.
// Keyframes are loaded without points; load_points() reads one scan on demand so a
// trainval-sized table set does not need every scan in memory.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "model/scene.h"

namespace model {

enum class DataFormat { nuscenes, kitti, pcd };

// Thrown for input that cannot be used; what() names the file, record and field.
struct DataError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct LoadOptions {
  std::string dataroot;
  DataFormat format = DataFormat::nuscenes;
  std::string version;  // nuScenes table folder; found by itself when the dataroot holds one
};

struct Dataset {
  std::string dataroot;
  std::string version;  // nuScenes only
  DataFormat format = DataFormat::nuscenes;
  std::vector<Scene> keyframes;       // sorted by (scene_name, timestamp)
  std::vector<std::string> problems;  // non-fatal: one line per skipped record
  int skipped_keyframes = 0;
};

// Every format, in the order of DataFormat, by name: "nuscenes", "kitti", "pcd".
const std::vector<std::string>& format_names();
// Parses one of format_names(); throws DataError otherwise.
DataFormat parse_format(const std::string& name);
const char* format_name(DataFormat f);

// Loads every keyframe's metadata and boxes. Throws DataError for a fatal problem
// (not a dataroot, missing table, unreadable JSON); records broken keyframes in
// Dataset::problems and skips them.
Dataset load_dataset(const LoadOptions& options);

// As load_dataset, but a nuScenes dataroot loaded without problems is kept as a binary entry in
// `cache_dir` (model/user_cache.h), stamped with its folders and every file in
// dataset_inputs(); while each stamp matches, the entry is read instead of the tables. Other
// formats, and cache_dir "", load as load_dataset does. *from_cache says which happened.
Dataset load_dataset_cached(const LoadOptions& options, const std::string& cache_dir, bool* from_cache = nullptr);
// The entry load_dataset_cached uses for `options` (tests; a user who wants it gone).
std::string dataset_cache_entry(const LoadOptions& options, const std::string& cache_dir);
// Every file a command that loaded `ds` reads (tables, scans, labels, calibration, box
// sidecars), for model::check_outputs: no output may replace one of them.
std::vector<std::string> dataset_inputs(const Dataset& ds);

// Reads the scan of `scene` (scene.scan_path) into scene.points. Throws DataError for
// an odd-sized or truncated file or non-finite values, naming the file.
void load_points(Scene& scene);

// Reads the per-point labels of `scene` (scene.lidarseg_path): one uint8 nuScenes lidarseg
// category index per point, same order and count as the scan. Throws DataError when the
// file is missing or its size does not match `num_points`.
std::vector<unsigned char> load_point_labels(const Scene& scene, size_t num_points);

}  // namespace model
