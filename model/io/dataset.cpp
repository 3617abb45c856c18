// load_dataset(): picks the loader for the dataroot's layout.
#include "model/dataset.h"

#include <filesystem>

#include "model/io/parsers.h"
#include "model/text.h"

namespace model {

const std::vector<std::string>& format_names() {
  static const std::vector<std::string> names{format_name(DataFormat::nuscenes), format_name(DataFormat::kitti),
                                              format_name(DataFormat::pcd)};
  return names;
}

DataFormat parse_format(const std::string& name) {
  const auto& names = format_names();
  for (size_t i = 0; i < names.size(); ++i)
    if (name == names[i]) return static_cast<DataFormat>(i);
  throw DataError("unknown dataset format '" + name + "' (expected " + join_alternatives(names) + ")");
}

const char* format_name(DataFormat f) {
  switch (f) {
    case DataFormat::nuscenes: return "nuscenes";
    case DataFormat::kitti: return "kitti";
    case DataFormat::pcd: return "pcd";
  }
  return "?";
}

Dataset load_dataset(const LoadOptions& options) {
  if (options.dataroot.empty()) throw DataError("no dataroot given");
  switch (options.format) {
    case DataFormat::nuscenes: return io::load_nuscenes(options);
    case DataFormat::kitti: return io::load_kitti(options);
    case DataFormat::pcd: return io::load_pcd(options);
  }
  throw DataError("unknown dataset format");
}

std::vector<std::string> dataset_inputs(const Dataset& ds) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  std::error_code ec;
  auto add_folder = [&](const fs::path& dir) {
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_regular_file(ec)) files.push_back(it->path().string());
  };
  if (ds.format == DataFormat::nuscenes && !ds.version.empty()) add_folder(fs::path(ds.dataroot) / ds.version);
  if (ds.format == DataFormat::kitti) add_folder(fs::path(ds.dataroot) / "ImageSets");
  for (const Scene& s : ds.keyframes) {
    files.push_back(s.scan_path);
    if (!s.lidarseg_path.empty()) files.push_back(s.lidarseg_path);
    const fs::path scan(s.scan_path);
    if (ds.format == DataFormat::kitti) {
      const fs::path part = scan.parent_path().parent_path();
      const std::string id = scan.stem().string();
      files.push_back((part / "label_2" / (id + ".txt")).string());
      files.push_back((part / "calib" / (id + ".txt")).string());
    } else if (ds.format == DataFormat::pcd) {
      files.push_back((scan.parent_path() / (scan.stem().string() + ".boxes.json")).string());
    }
  }
  return files;
}

}  // namespace model
