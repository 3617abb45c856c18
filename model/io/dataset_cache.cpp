// load_dataset_cached(): the parsed tables of a nuScenes dataroot kept in the user's cache
// folder, so that a viewer reopening a trainval-sized dataroot (hundreds of MB of JSON tables)
// reads one binary entry instead. The entry is stamped with the dataroot and table folders and
// every file load_dataset read or checked (dataset_inputs), so any change there rebuilds it.
#include <filesystem>

#include "model/dataset.h"
#include "model/user_cache.h"

namespace model {

namespace {

namespace fs = std::filesystem;

// Bump the digits when the entry's layout or the Scene / Box fields it holds change.
const std::string kMagic = "SLDSET01";

void put_box(CacheWriter& w, const Box& b) {
  w.i32(static_cast<int32_t>(b.cls));
  w.str(b.category);
  for (double v : {b.x, b.y, b.z, b.l, b.w, b.h, b.yaw}) w.f64(v);
  w.i32(b.num_lidar_pts);
  w.str(b.token);
  w.str(b.instance_token);
}

Box get_box(CacheReader& r) {
  Box b;
  const int32_t cls = r.i32();
  if (cls < static_cast<int32_t>(ObjectClass::none) || cls > static_cast<int32_t>(ObjectClass::motorcycle)) throw CacheFormatError("cache entry: a box class out of range");
  b.cls = static_cast<ObjectClass>(cls);
  b.category = r.str();
  for (double* v : {&b.x, &b.y, &b.z, &b.l, &b.w, &b.h, &b.yaw}) *v = r.f64();
  b.num_lidar_pts = r.i32();
  b.token = r.str();
  b.instance_token = r.str();
  return b;
}

std::string body_of(const Dataset& ds) {
  CacheWriter w;
  w.str(ds.dataroot);
  w.str(ds.version);
  w.u64(ds.keyframes.size());
  for (const Scene& s : ds.keyframes) {
    for (const std::string* f : {&s.dataset, &s.sample_token, &s.scene_name, &s.split, &s.lidar_path, &s.scan_path,
                                 &s.lidarseg_path})
      w.str(*f);
    w.i64(s.timestamp);
    w.u64(s.boxes.size());
    for (const Box& b : s.boxes) put_box(w, b);
  }
  return w.bytes();
}

Dataset dataset_of(CacheReader& r) {
  Dataset ds;
  ds.format = DataFormat::nuscenes;
  ds.dataroot = r.str();
  ds.version = r.str();
  ds.keyframes.resize(r.count(7 * 8 + 16));
  for (Scene& s : ds.keyframes) {
    for (std::string* f : {&s.dataset, &s.sample_token, &s.scene_name, &s.split, &s.lidar_path, &s.scan_path,
                           &s.lidarseg_path})
      *f = r.str();
    s.timestamp = r.i64();
    s.boxes.resize(r.count(4 + 8 * 7 + 4 + 24));
    for (Box& b : s.boxes) b = get_box(r);
  }
  if (!r.at_end()) throw CacheFormatError("cache entry: bytes after the last keyframe");
  return ds;
}

std::string key_of(const LoadOptions& o) {
  std::error_code ec;
  const std::string root = fs::absolute(o.dataroot, ec).lexically_normal().string();
  return std::string("nuscenes\n") + root + "\n" + o.version;
}

}  // namespace

std::string dataset_cache_entry(const LoadOptions& options, const std::string& cache_dir) {
  return cache_entry_path(cache_dir, "dataset", key_of(options));
}

Dataset load_dataset_cached(const LoadOptions& options, const std::string& cache_dir, bool* from_cache) {
  if (from_cache) *from_cache = false;
  if (options.format != DataFormat::nuscenes || cache_dir.empty()) return load_dataset(options);
  const std::string entry = dataset_cache_entry(options, cache_dir);
  if (auto r = open_cache_entry(entry, kMagic)) {
    try {
      Dataset ds = dataset_of(*r);
      if (ds.dataroot == options.dataroot) {  // the same spelling, so paths print as the user gave them
        if (from_cache) *from_cache = true;
        return ds;
      }
    } catch (const CacheFormatError&) {  // a damaged entry: parse the tables instead
    }
  }
  Dataset ds = load_dataset(options);
  if (!ds.problems.empty()) return ds;  // skipped records are reported on every open, so not cached
  std::vector<FileStamp> stamps;
  std::vector<std::string> files = {ds.dataroot, (fs::path(ds.dataroot) / ds.version).string()};
  for (std::string& f : dataset_inputs(ds)) files.push_back(std::move(f));
  for (const std::string& f : files)
    if (auto s = stamp_file(f)) stamps.push_back(std::move(*s));
    else return ds;  // a file vanished while it was read: do not cache what cannot be checked
  write_cache_entry(entry, kMagic, stamps, body_of(ds));
  return ds;
}

}  // namespace model
