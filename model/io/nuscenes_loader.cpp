// nuScenes-layout dataroot -> LIDAR_TOP keyframes with boxes in the sensor frame.
// Tables are parsed one at a time in dependency order and only the fields needed are
// kept (sample_data: LIDAR_TOP keyframes; ego_pose: the poses they use; annotations go
// straight into boxes), so trainval fits in a few hundred MB.
// Frame (docs/qa_rules.md section 1): p_ego = q_ego^-1 (p - t_ego), p_sensor = q_cs^-1 (p_ego - t_cs).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "model/input_file.h"
#include "model/io/parsers.h"

namespace model::io {
namespace fs = std::filesystem;

namespace {

std::string list_or_none(const std::vector<std::string>& v) {
  if (v.empty()) return "none";
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::vector<std::string> version_folders(const fs::path& root) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(root, ec))
    if (e.is_directory() && fs::exists(e.path() / "sample.json")) found.push_back(e.path().filename().string());
  std::sort(found.begin(), found.end());
  return found;
}

std::string find_version(const fs::path& root, const std::string& wanted) {
  std::vector<std::string> found = version_folders(root);
  if (!wanted.empty()) {
    if (!fs::exists(root / wanted / "sample.json"))
      throw DataError(root.string() + ": version folder '" + wanted + "' with sample.json not found (version folders found: " +
                      list_or_none(found) + ")");
    return wanted;
  }
  if (found.size() == 1) return found[0];
  if (found.empty())
    throw DataError(root.string() + ": not a nuScenes dataroot: no subfolder holds sample.json "
                    "(expected e.g. v1.0-mini/sample.json)");
  throw DataError(root.string() + ": several version folders (" + list_or_none(found) + "); give --version");
}

template <class Row>
void parse_file(const fs::path& p, void (*parser)(std::istream&, const std::string&, const std::function<void(Row&&)>&),
                const std::function<void(Row&&)>& sink) {
  if (const std::string problem = input_problem(p.string(), "a JSON table"); !problem.empty()) throw DataError(problem);
  std::ifstream in(p, std::ios::binary);
  if (!in) throw DataError(p.string() + ": cannot open table");
  parser(in, p.string(), sink);
}

std::string duplicate_problem(const std::string& path, const RowBase& r) {
  return path + ": record #" + std::to_string(r.index) + " (token " + r.token +
         "): field 'token': duplicate token, the row is ignored (the first row with it is kept)";
}

// The tokens seen so far in one table. A repeated token is a problem, and the row repeating
// it is ignored: the first row is the one every reader of the table keeps. Hashes, not
// strings, so that trainval's million annotation tokens cost a few MB.
class TokenSet {
 public:
  TokenSet(std::string path, std::vector<std::string>& problems) : path_(std::move(path)), problems_(problems) {}
  bool first(const RowBase& r) {
    if (seen_.insert(std::hash<std::string>{}(r.token)).second) return true;
    problems_.push_back(duplicate_problem(path_, r));
    return false;
  }

 private:
  std::string path_;
  std::vector<std::string>& problems_;
  std::unordered_set<size_t> seen_;
};

struct Calib {
  std::string sensor_token;
  Pose pose;
  std::string error;
};

struct LidarFrame {  // a LIDAR_TOP keyframe sample_data row
  std::string token, ego_pose_token, calibrated_sensor_token, filename;
  std::string error;
};

struct PendingSample {
  Scene scene;
  std::string sample_data_token;  // its LIDAR_TOP keyframe row
  Pose ego, cs;
  std::string error;  // first problem found; the keyframe is skipped
};

// Global pose -> sensor frame, and yaw of the rotated +x axis.
void to_sensor(const AnnotationRow& a, const Pose& ego, const Pose& cs, Box& b) {
  Eigen::Vector3d p = cs.q.conjugate() * (ego.q.conjugate() * (a.translation - ego.t) - cs.t);
  Eigen::Quaterniond r = cs.q.conjugate() * ego.q.conjugate() * a.rotation;
  Eigen::Vector3d head = r * Eigen::Vector3d::UnitX();
  b.x = p.x();
  b.y = p.y();
  b.z = p.z();
  b.w = a.size[0];
  b.l = a.size[1];
  b.h = a.size[2];
  b.yaw = std::atan2(head.y(), head.x());
}

std::string scan_problem(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return p.string() + ": scan file missing";
  auto size = fs::file_size(p, ec);
  if (ec) return p.string() + ": cannot stat scan file";
  if (size == 0) return p.string() + ": empty scan (0 bytes)";
  if (size % 20 != 0)
    return p.string() + ": scan size " + std::to_string(size) +
           " bytes is not a multiple of 20 (5 float32 per point): odd-sized or truncated file";
  return {};
}

// "<path>: record <token>: field '<field>': dangling token <target> (not in <table>.json)".
std::string dangling(const std::string& path, const std::string& record, const char* field, const std::string& target,
                     const char* table) {
  return path + ": record " + record + ": field '" + field + "': dangling token " + target + " (not in " + table +
         ".json)";
}

// The tables of one version folder, read in dependency order. Each read_* reads one table (or
// two small ones), keeps what the later tables need and forgets the rest, so that trainval's
// millions of rows never live in memory at once. A broken row is a problem line and, when a
// keyframe depends on it, that keyframe's reason to be skipped.
class TableReader {
 public:
  TableReader(const fs::path& dir, const fs::path& abs_root, Dataset& ds)
      : dir_(dir), abs_root_(abs_root), ds_(ds), problems_(ds.problems) {}

  void read_sensors();
  void read_lidar_keyframes();
  void read_ego_poses();
  void read_scenes();
  void read_samples();
  void read_instances();
  void read_annotations();
  void read_lidarseg();
  // The keyframes without a problem, in scene and time order; the others counted as skipped.
  void finish();

 private:
  struct SceneInfo {
    std::string name, error;
  };
  struct InstanceInfo {
    std::string category, error;
  };

  std::string table(const char* name) const { return (dir_ / (std::string(name) + ".json")).string(); }
  std::string split_of(const std::string& scene_name) const;

  const fs::path dir_, abs_root_;
  Dataset& ds_;
  std::vector<std::string>& problems_;

  std::unordered_map<std::string, std::string> channel_;  // sensor token -> channel
  std::unordered_map<std::string, Calib> calib_;
  std::unordered_map<std::string, LidarFrame> lidar_;  // sample token -> its LIDAR_TOP keyframe row
  std::map<std::string, std::vector<std::string>> sd_problems_;  // sample token -> lines (ordered output)
  std::unordered_map<std::string, EgoPoseRow> ego_;
  std::unordered_set<std::string> ego_seen_;
  std::unordered_map<std::string, SceneInfo> scenes_;
  std::optional<std::unordered_map<std::string, std::string>> own_splits_;  // scene name -> split
  std::vector<PendingSample> pending_;
  std::unordered_map<std::string, size_t> sample_index_;  // sample token -> pending_ index
  std::unordered_map<std::string, InstanceInfo> instances_;
};

// sensor, calibrated_sensor: small; kept whole.
void TableReader::read_sensors() {
  TokenSet sensors(table("sensor"), problems_);
  parse_file<SensorRow>(table("sensor"), parse_sensor_table, [&](SensorRow&& r) {
    if (!sensors.first(r)) return;
    if (!r.error.empty()) problems_.push_back(r.error);
    channel_[r.token] = r.channel;
  });
  TokenSet calibs(table("calibrated_sensor"), problems_);
  parse_file<CalibratedSensorRow>(table("calibrated_sensor"), parse_calibrated_sensor_table,
                                  [&](CalibratedSensorRow&& r) {
                                    if (calibs.first(r)) calib_[r.token] = Calib{r.sensor_token, r.pose, r.error};
                                  });
}

// sample_data: LIDAR_TOP keyframes only, by sample token. Sweeps are not read, so their tokens
// are not checked; a row whose is_key_frame itself is bad is reported.
void TableReader::read_lidar_keyframes() {
  const std::string sd_path = table("sample_data"), cs_path = table("calibrated_sensor");
  TokenSet keyframe_rows(sd_path, problems_);
  parse_file<SampleDataRow>(sd_path, parse_sample_data_table, [&](SampleDataRow&& r) {
    if (!r.is_key_frame && r.error.find("field 'is_key_frame'") == std::string::npos) return;
    if (!keyframe_rows.first(r)) return;
    auto c = calib_.find(r.calibrated_sensor_token);
    std::string error = r.error;
    bool is_lidar = false;
    if (error.empty()) {
      if (c == calib_.end()) {
        error = dangling(sd_path, r.token, "calibrated_sensor_token", r.calibrated_sensor_token, "calibrated_sensor");
      } else {
        auto ch = channel_.find(c->second.sensor_token);
        if (!c->second.error.empty()) {
          is_lidar = ch != channel_.end() && ch->second == "LIDAR_TOP";
          if (is_lidar) error = c->second.error;
        } else if (ch == channel_.end()) {
          error = dangling(cs_path, r.calibrated_sensor_token, "sensor_token", c->second.sensor_token, "sensor");
        } else {
          is_lidar = ch->second == "LIDAR_TOP";
        }
      }
    }
    if (!error.empty()) {
      // Its channel may be unknown: attach the problem to its sample, which is skipped
      // only when it ends up with no usable LIDAR_TOP keyframe.
      sd_problems_[r.sample_token].push_back(error);
      return;
    }
    if (!is_lidar) return;
    auto [it, inserted] = lidar_.try_emplace(r.sample_token);
    if (!inserted) {
      problems_.push_back(sd_path + ": record " + r.token + ": field 'sample_token': sample " + r.sample_token +
                          " already has LIDAR_TOP keyframe " + it->second.token + " (kept the first)");
      return;
    }
    it->second = LidarFrame{r.token, r.ego_pose_token, r.calibrated_sensor_token, r.filename, {}};
  });
}

// ego_pose: only the poses of those keyframes (trainval holds millions of rows), and only
// those are checked for repeated tokens.
void TableReader::read_ego_poses() {
  for (const auto& [s, f] : lidar_) ego_.emplace(f.ego_pose_token, EgoPoseRow{});
  parse_file<EgoPoseRow>(table("ego_pose"), parse_ego_pose_table, [&](EgoPoseRow&& r) {
    auto it = ego_.find(r.token);
    if (it == ego_.end()) return;
    if (!ego_seen_.insert(it->first).second) {
      problems_.push_back(duplicate_problem(table("ego_pose"), r));
      return;
    }
    it->second = std::move(r);
  });
}

// log, scene; and the splits: the simulator's split.json beside the tables, else the official lists.
void TableReader::read_scenes() {
  std::unordered_set<std::string> logs;
  TokenSet log_rows(table("log"), problems_);
  parse_file<LogRow>(table("log"), parse_log_table, [&](LogRow&& r) {
    if (log_rows.first(r)) logs.insert(r.token);
  });
  const std::string scene_path = table("scene");
  TokenSet scene_rows(scene_path, problems_);
  parse_file<SceneRow>(scene_path, parse_scene_table, [&](SceneRow&& r) {
    if (!scene_rows.first(r)) return;
    if (r.error.empty() && !logs.count(r.log_token)) problems_.push_back(dangling(scene_path, r.token, "log_token", r.log_token, "log"));
    scenes_[r.token] = SceneInfo{r.name, r.error};
  });
  const fs::path split_json = dir_ / "split.json";
  if (fs::exists(split_json)) {
    own_splits_.emplace();
    for (auto& [scene, split] : parse_split_json(read_file(split_json.string()), split_json.string()))
      (*own_splits_)[scene] = split;
  }
}

std::string TableReader::split_of(const std::string& scene_name) const {
  if (!own_splits_) return official_nuscenes_split(ds_.version, scene_name);
  auto it = own_splits_->find(scene_name);
  return it == own_splits_->end() ? "" : it->second;
}

// sample: one pending keyframe each, with its scene, LIDAR_TOP row, poses and scan file checked.
void TableReader::read_samples() {
  const std::string sample_path = table("sample"), sd_path = table("sample_data");
  const std::string dataset_name = ds_.version == "v1.0-sim" ? "sim" : "nuscenes";
  TokenSet sample_rows(sample_path, problems_);
  parse_file<SampleRow>(sample_path, parse_sample_table, [&](SampleRow&& r) {
    if (!sample_rows.first(r)) return;
    PendingSample p;
    p.error = r.error;
    Scene& sc = p.scene;
    sc.dataset = dataset_name;
    sc.sample_token = r.token;
    sc.timestamp = r.timestamp;
    auto sit = scenes_.find(r.scene_token);
    if (p.error.empty()) {
      if (sit == scenes_.end())
        p.error = dangling(sample_path, r.token, "scene_token", r.scene_token, "scene");
      else if (!sit->second.error.empty())
        p.error = sit->second.error;
    }
    if (p.error.empty()) {
      sc.scene_name = sit->second.name;
      sc.split = split_of(sc.scene_name);
    }
    auto lit = lidar_.find(r.token);
    if (p.error.empty() && lit == lidar_.end()) {
      auto sp = sd_problems_.find(r.token);
      if (sp != sd_problems_.end() && !sp->second.empty()) {
        p.error = sp->second.front();  // most likely its LIDAR_TOP row; the others are listed below
        sp->second.erase(sp->second.begin());
      } else {
        p.error = sample_path + ": record " + r.token + ": no LIDAR_TOP key frame in sample_data.json for this sample";
      }
    }
    if (p.error.empty()) {
      const LidarFrame& f = lit->second;
      auto eit = ego_.find(f.ego_pose_token);
      if (!ego_seen_.count(f.ego_pose_token))
        p.error = dangling(sd_path, f.token, "ego_pose_token", f.ego_pose_token, "ego_pose");
      else if (!eit->second.error.empty())
        p.error = eit->second.error;
      else
        p.ego = eit->second.pose;
      p.cs = calib_.at(f.calibrated_sensor_token).pose;
      sc.lidar_path = f.filename;
      sc.scan_path = (abs_root_ / f.filename).lexically_normal().string();
      p.sample_data_token = f.token;
      if (p.error.empty()) p.error = scan_problem(sc.scan_path);
    }
    sample_index_[r.token] = pending_.size();
    pending_.push_back(std::move(p));
  });
  for (auto& [s, lines] : sd_problems_)  // broken rows not already given as a keyframe's reason
    for (auto& l : lines) problems_.push_back(l);
  lidar_.clear();
  ego_.clear();
}

// category, instance -> class of each instance.
void TableReader::read_instances() {
  std::unordered_map<std::string, std::string> category;  // token -> name
  std::unordered_map<std::string, std::string> category_error;
  TokenSet category_rows(table("category"), problems_);
  parse_file<CategoryRow>(table("category"), parse_category_table, [&](CategoryRow&& r) {
    if (!category_rows.first(r)) return;
    if (!r.error.empty()) category_error[r.token] = r.error;
    category[r.token] = r.name;
  });
  const std::string inst_path = table("instance");
  TokenSet instance_rows(inst_path, problems_);
  parse_file<InstanceRow>(inst_path, parse_instance_table, [&](InstanceRow&& r) {
    if (!instance_rows.first(r)) return;
    InstanceInfo info{{}, r.error};
    if (info.error.empty()) {
      auto c = category.find(r.category_token);
      if (c == category.end())
        info.error = dangling(inst_path, r.token, "category_token", r.category_token, "category");
      else if (category_error.count(r.category_token))
        info.error = category_error[r.category_token];
      else
        info.category = c->second;
    }
    instances_[r.token] = std::move(info);
  });
}

// sample_annotation -> boxes of their keyframe, in the sensor frame.
void TableReader::read_annotations() {
  const std::string ann_path = table("sample_annotation");
  TokenSet annotation_rows(ann_path, problems_);
  parse_file<AnnotationRow>(ann_path, parse_sample_annotation_table, [&](AnnotationRow&& a) {
    if (!annotation_rows.first(a)) return;
    auto sit = sample_index_.find(a.sample_token);
    if (sit == sample_index_.end()) {
      problems_.push_back((a.error.empty() ? dangling(ann_path, a.token, "sample_token", a.sample_token, "sample")
                                           : a.error) +
                          "; annotation ignored");
      return;
    }
    PendingSample& p = pending_[sit->second];
    if (!p.error.empty()) return;
    if (!a.error.empty()) {
      p.error = a.error;
      return;
    }
    auto iit = instances_.find(a.instance_token);
    if (iit == instances_.end()) {
      p.error = dangling(ann_path, a.token, "instance_token", a.instance_token, "instance");
      return;
    }
    if (!iit->second.error.empty()) {
      p.error = iit->second.error;
      return;
    }
    Box b;
    b.category = iit->second.category;
    b.cls = class_from_nuscenes_category(b.category);
    b.token = std::move(a.token);
    b.instance_token = std::move(a.instance_token);
    b.num_lidar_pts = a.num_lidar_pts;
    to_sensor(a, p.ego, p.cs, b);
    p.scene.boxes.push_back(std::move(b));
  });
}

// lidarseg (optional): per-point labels of a keyframe's scan.
void TableReader::read_lidarseg() {
  const std::string seg_path = table("lidarseg");
  if (!fs::exists(seg_path)) return;
  std::unordered_map<std::string, size_t> by_sd;  // sample_data token -> pending index
  for (size_t i = 0; i < pending_.size(); ++i)
    if (pending_[i].error.empty()) by_sd[pending_[i].sample_data_token] = i;
  TokenSet seg_rows(seg_path, problems_);
  parse_file<LidarsegRow>(seg_path, parse_lidarseg_table, [&](LidarsegRow&& r) {
    if (!seg_rows.first(r)) return;
    if (!r.error.empty()) {
      problems_.push_back(r.error);
      return;
    }
    auto it = by_sd.find(r.sample_data_token);
    if (it == by_sd.end()) return;  // a keyframe that was skipped, or not LIDAR_TOP
    fs::path label = abs_root_ / r.filename;
    if (!fs::is_regular_file(label)) {
      problems_.push_back(seg_path + ": record " + r.token + ": field 'filename': label file " + label.string() +
                          " missing");
      return;
    }
    pending_[it->second].scene.lidarseg_path = label.lexically_normal().string();
  });
}

void TableReader::finish() {
  for (PendingSample& p : pending_) {
    if (!p.error.empty()) {
      problems_.push_back(p.error + " -> keyframe " + p.scene.sample_token + " skipped");
      ++ds_.skipped_keyframes;
      continue;
    }
    ds_.keyframes.push_back(std::move(p.scene));
  }
  std::sort(ds_.keyframes.begin(), ds_.keyframes.end(), [](const Scene& a, const Scene& b) {
    if (a.scene_name != b.scene_name) return a.scene_name < b.scene_name;
    return a.timestamp != b.timestamp ? a.timestamp < b.timestamp : a.sample_token < b.sample_token;
  });
}

}  // namespace

Dataset load_nuscenes(const LoadOptions& options) {
  const fs::path root = options.dataroot;
  if (!fs::is_directory(root)) throw DataError(options.dataroot + ": not a directory (expected a nuScenes dataroot)");
  Dataset ds;
  ds.dataroot = options.dataroot;
  ds.format = DataFormat::nuscenes;
  ds.version = find_version(root, options.version);
  const fs::path dir = root / ds.version;
  for (const char* t : {"sample", "sample_data", "calibrated_sensor", "sensor", "ego_pose", "sample_annotation",
                        "instance", "category", "scene", "log"})
    if (!fs::exists(dir / (std::string(t) + ".json")))
      throw DataError((dir / (std::string(t) + ".json")).string() + ": missing table (required in a nuScenes dataroot)");
  TableReader reader(dir, fs::absolute(root).lexically_normal(), ds);
  reader.read_sensors();
  reader.read_lidar_keyframes();
  reader.read_ego_poses();
  reader.read_scenes();
  reader.read_samples();
  reader.read_instances();
  reader.read_annotations();
  reader.read_lidarseg();
  reader.finish();
  return ds;
}

}  // namespace model::io
