// PCD scans (read through PCL by a run-time module: pcd_pcl.cpp), with an optional boxes sidecar
// <name>.boxes.json beside each scan. Points and boxes are taken to be in this project's
// sensor frame already (+x right, +y forward, +z up): a PCD file carries no calibration.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "model/io/module_loader.h"
#include "model/io/parsers.h"

namespace model::io {
namespace fs = std::filesystem;
using nlohmann::json;

// PCL lives in libspatiallidar_pcd.so (pcd_pcl.cpp), loaded the first time a .pcd is read.
std::vector<LidarPoint> read_pcd_points(const std::string& path) {
  if (!fs::is_regular_file(path)) throw DataError(path + ": scan file missing");
  const PcdHeader header = read_pcd_header(path);  // before PCL sees the file
  if (header.points == 0) throw DataError(path + ": the PCD file holds no points (POINTS 0)");
  using ReadFn = int(const char*, std::vector<LidarPoint>*, std::string*);
  static ReadFn* const read = reinterpret_cast<ReadFn*>(
      module_symbol("libspatiallidar_pcd.so", "PCD scans through PCL", "sl_pcd_read_points"));
  std::vector<LidarPoint> pts;
  std::string error;
  if (read(path.c_str(), &pts, &error) != 0) throw DataError(error);
  return pts;
}

namespace {

std::string dump_short(const json& v) {
  std::string s = v.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

}  // namespace

std::vector<Box> parse_pcd_boxes_json(std::string_view text, const std::string& path,
                                      const std::string& default_token_prefix) {
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    throw DataError(path + ": unreadable JSON: " + e.what());
  }
  if (!doc.is_array()) throw DataError(path + ": expected a JSON array of boxes");
  std::vector<Box> boxes;
  for (size_t i = 0; i < doc.size(); ++i) {
    const json& o = doc[i];
    std::string rec = path + ": record #" + std::to_string(i);
    if (!o.is_object()) throw DataError(rec + ": expected a JSON object");
    Box b;
    if (auto t = o.find("token"); t != o.end()) {
      if (!t->is_string() || t->get_ref<const std::string&>().empty())
        throw DataError(rec + ": field 'token': expected a non-empty string, got " + dump_short(*t));
      b.token = t->get<std::string>();
      rec += " (token " + b.token + ")";
    } else {
      b.token = default_token_prefix + "/" + std::to_string(i);
    }
    auto fail = [&](const char* field, const std::string& expected, const json* got) {
      throw DataError(rec + ": field '" + field + "': expected " + expected +
                      (got ? ", got " + dump_short(*got) : ", field missing"));
    };
    auto num = [&](const char* field) {
      auto it = o.find(field);
      if (it == o.end() || !it->is_number()) fail(field, "a number", it == o.end() ? nullptr : &*it);
      double v = it->get<double>();
      if (!std::isfinite(v)) fail(field, "a finite number", &*it);
      return v;
    };
    auto cls = o.find("class");
    auto cat = o.find("category");
    if (cls == o.end() && cat == o.end()) fail("class", "a class name (or a 'category' field)", nullptr);
    if (cat != o.end()) {
      if (!cat->is_string()) fail("category", "a category name string", &*cat);
      b.category = cat->get<std::string>();
      b.cls = class_from_nuscenes_category(b.category);
    }
    if (cls != o.end()) {
      if (!cls->is_string()) fail("class", "a class name string", &*cls);
      const std::string& name = cls->get_ref<const std::string&>();
      auto c = class_from_name(name);
      if (!c && name != "none")
        fail("class", "one of car, truck, bus, trailer, construction_vehicle, pedestrian, bicycle, motorcycle, none",
             &*cls);
      b.cls = c ? *c : ObjectClass::none;
      if (b.category.empty()) b.category = name;
    }
    b.x = num("x");
    b.y = num("y");
    b.z = num("z");
    b.l = num("l");
    b.w = num("w");
    b.h = num("h");
    b.yaw = num("yaw");
    if (b.l < 0 || b.w < 0 || b.h < 0) fail("l", "non-negative l, w, h", &o);
    b.num_lidar_pts = -1;
    if (auto n = o.find("num_lidar_pts"); n != o.end()) {
      if (!n->is_number_integer() || n->get<int64_t>() < 0 || n->get<int64_t>() > 100000000)
        fail("num_lidar_pts", "a count >= 0", &*n);
      b.num_lidar_pts = n->get<int>();
    }
    b.instance_token = b.token;
    if (auto it = o.find("instance_token"); it != o.end()) {
      if (!it->is_string()) fail("instance_token", "a string", &*it);
      b.instance_token = it->get<std::string>();
    }
    boxes.push_back(std::move(b));
  }
  return boxes;
}

Dataset load_pcd(const LoadOptions& options) {
  const fs::path root = options.dataroot;
  std::vector<fs::path> files;
  fs::path base;
  if (fs::is_regular_file(root) && root.extension() == ".pcd") {
    files.push_back(root);
    base = root.parent_path().empty() ? fs::path(".") : root.parent_path();
  } else if (fs::is_directory(root)) {
    base = root;
    for (const auto& e : fs::directory_iterator(root))
      if (e.is_regular_file() && e.path().extension() == ".pcd") files.push_back(e.path());
    if (files.empty()) throw DataError(options.dataroot + ": not a PCD dataroot: no *.pcd file in this folder");
  } else {
    throw DataError(options.dataroot + ": not a .pcd file or a folder of them");
  }
  std::sort(files.begin(), files.end());
  const fs::path abs_base = fs::absolute(base).lexically_normal();

  Dataset ds;
  ds.dataroot = options.dataroot;
  ds.format = DataFormat::pcd;
  for (const fs::path& f : files) {
    Scene s;
    s.dataset = "pcd";
    s.sample_token = f.stem().string();
    s.scene_name = s.sample_token;
    s.lidar_path = f.filename().string();
    s.scan_path = (abs_base / s.lidar_path).lexically_normal().string();
    try {
      std::vector<LidarPoint> pts = read_pcd_points(s.scan_path);  // checks the scan now
      fs::path sidecar = f.parent_path() / (f.stem().string() + ".boxes.json");
      if (fs::exists(sidecar)) {
        s.boxes = parse_pcd_boxes_json(read_file(sidecar.string()), sidecar.string(), s.sample_token);
        for (Box& b : s.boxes)
          if (b.num_lidar_pts < 0) b.num_lidar_pts = count_points_in_box(pts, b);
      }
    } catch (const DataError& e) {
      ds.problems.push_back(std::string(e.what()) + " -> keyframe " + s.sample_token + " skipped");
      ++ds.skipped_keyframes;
      continue;
    }
    ds.keyframes.push_back(std::move(s));
  }
  return ds;
}

}  // namespace model::io
