// nuScenes table rows for simulated keyframes, and the binary scan and label files.
#include "model/sim/sim_writer.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "model/output_file.h"
#include "model/sim/sim_rng.h"

namespace model {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json yaw_quaternion(double yaw) { return json::array({std::cos(yaw / 2), 0.0, 0.0, std::sin(yaw / 2)}); }

// Through the one output helper: a temp file renamed into place, every write checked, so an
// interrupted or failing simulation never leaves a half-written scan under a final name. Scans
// and labels are written `bulk` (no fsync: they are regenerated from the seed); tables synced.
void write_binary(const std::string& path, const void* data, size_t bytes, Durability d = Durability::synced) {
  OutputFile file(path, {}, d);
  file.write(data, bytes);
  file.commit();
}

// Rows are kept serialised (one JSON object per string) so a large dataset's tables stay
// small in memory; a table file is "[\n" + rows joined by ",\n" + "\n]\n".
using Rows = std::vector<std::string>;

void write_table(const std::string& path, const Rows& rows) {
  size_t n = 8;
  for (const auto& r : rows) n += r.size() + 2;
  std::string s;
  s.reserve(n);
  s += "[\n";
  for (size_t i = 0; i < rows.size(); ++i) {
    s += rows[i];
    s += i + 1 < rows.size() ? ",\n" : "\n";
  }
  s += "]\n";
  write_binary(path, s.data(), s.size());
}

void write_table(const std::string& path, const std::vector<json>& rows) {
  Rows out;
  for (const auto& r : rows) out.push_back(r.dump());
  write_table(path, out);
}

const char* kAttributes[] = {"vehicle.moving",        "vehicle.stopped",    "vehicle.parked",
                             "cycle.with_rider",      "cycle.without_rider", "pedestrian.sitting_lying_down",
                             "pedestrian.standing",   "pedestrian.moving"};
const char* kVisibility[][2] = {{"v0-40", "visibility of whole object is between 0 and 40%"},
                                {"v40-60", "visibility of whole object is between 40 and 60%"},
                                {"v60-80", "visibility of whole object is between 60 and 80%"},
                                {"v80-100", "visibility of whole object is between 80 and 100%"}};

}  // namespace

struct SimWriter::Tables {
  Rows scene, sample, sample_data, ego_pose, calibrated_sensor, log, annotation, instance, lidarseg;
  // The scene being written: its annotation rows (linked at end_scene), row indices per
  // actor in frame order, and its sample tokens.
  std::vector<json> scene_annotation;
  std::map<int, std::vector<size_t>> scene_anns;
  std::vector<std::string> scene_samples;
  std::map<std::string, std::string> category_token, attribute_token;
  std::string sensor_token;
};

SimWriter::SimWriter(std::string dataroot, uint64_t seed) : root_(std::move(dataroot)), seed_(seed), t_(new Tables) {
  for (const char* sub : {"samples/LIDAR_TOP", "lidarseg/v1.0-sim", "v1.0-sim"}) fs::create_directories(fs::path(root_) / sub);
  const auto& names = lidarseg_category_names();
  for (size_t i = 0; i < names.size(); ++i) t_->category_token[names[i]] = sim_token(0, "category", i);
  for (size_t i = 0; i < sizeof kAttributes / sizeof *kAttributes; ++i)
    t_->attribute_token[kAttributes[i]] = sim_token(0, "attribute", i);
  t_->sensor_token = sim_token(0, "sensor", 0);
}

SimWriter::~SimWriter() = default;

void SimWriter::add_frame(const SimWorld& w, const SimFrame& f) {
  Tables& t = *t_;
  const Scene& sc = f.scene;
  const int si = w.scene_index, fi = f.frame;
  const std::string sample = sc.sample_token;
  const std::string sd = sim_token(seed_, "sample_data", si, fi);
  const std::string ego = sim_token(seed_, "ego_pose", si, fi);
  const std::string cs = sim_token(seed_, "calibrated_sensor", si);
  if (fi == 0) {
    t.calibrated_sensor.push_back(json{{"token", cs},
                                       {"sensor_token", t.sensor_token},
                                       {"translation", {kSimLidarX, 0.0, kSimLidarZ}},
                                       {"rotation", yaw_quaternion(-1.5707963267948966)},
                                       {"camera_intrinsic", json::array()}}
                                      .dump());
    t.log.push_back(json{{"token", sim_token(seed_, "log", si)},
                         {"logfile", sim_log_name(seed_, si)},
                         {"vehicle", "sim-ego"},
                         {"date_captured", "2020-09-13"},
                         {"location", "sim-city"}}
                        .dump());
  }
  static_assert(sizeof(LidarPoint) == 20, "LidarPoint must be 5 packed float32");
  write_binary((fs::path(root_) / sc.lidar_path).string(), sc.points.data(), sc.points.size() * sizeof(LidarPoint),
               Durability::bulk);
  const std::string seg_name = std::string("lidarseg/") + kSimVersion + "/" + sd + "_lidarseg.bin";
  write_binary((fs::path(root_) / seg_name).string(), f.labels.data(), f.labels.size(), Durability::bulk);

  const bool has_prev = fi > 0, has_next = fi + 1 < w.frames;
  t.scene_samples.push_back(sample);
  t.sample.push_back(json{{"token", sample},
                          {"timestamp", sc.timestamp},
                          {"prev", has_prev ? sim_token(seed_, "sample", si, fi - 1) : ""},
                          {"next", has_next ? sim_token(seed_, "sample", si, fi + 1) : ""},
                          {"scene_token", sim_token(seed_, "scene", si)}}
                         .dump());
  t.sample_data.push_back(json{{"token", sd},
                               {"sample_token", sample},
                               {"ego_pose_token", ego},
                               {"calibrated_sensor_token", cs},
                               {"timestamp", sc.timestamp},
                               {"fileformat", "pcd"},
                               {"is_key_frame", true},
                               {"height", 0},
                               {"width", 0},
                               {"filename", sc.lidar_path},
                               {"prev", has_prev ? sim_token(seed_, "sample_data", si, fi - 1) : ""},
                               {"next", has_next ? sim_token(seed_, "sample_data", si, fi + 1) : ""}}
                              .dump());
  t.ego_pose.push_back(json{{"token", ego},
                            {"timestamp", sc.timestamp},
                            {"rotation", yaw_quaternion(f.ego.yaw)},
                            {"translation", {f.ego.x, f.ego.y, f.ego.z}}}
                           .dump());
  t.lidarseg.push_back(
      json{{"token", sim_token(seed_, "lidarseg", si, fi)}, {"sample_data_token", sd}, {"filename", seg_name}}.dump());

  for (size_t j = 0; j < sc.boxes.size(); ++j) {
    const Box& b = sc.boxes[j];
    const SimPose& g = f.box_global[j];
    json attrs = json::array();
    if (!f.attribute[j].empty()) attrs.push_back(t.attribute_token.at(f.attribute[j]));
    t.scene_anns[f.actor[j]].push_back(t.scene_annotation.size());
    t.scene_annotation.push_back({{"token", b.token},
                            {"sample_token", sample},
                            {"instance_token", b.instance_token},
                            {"visibility_token", std::to_string(f.visibility[j])},
                            {"attribute_tokens", attrs},
                            {"translation", {g.x, g.y, g.z}},
                            {"size", {b.w, b.l, b.h}},
                            {"rotation", yaw_quaternion(g.yaw)},
                            {"prev", ""},
                            {"next", ""},
                            {"num_lidar_pts", b.num_lidar_pts},
                            {"num_radar_pts", 0}});
  }
}

void SimWriter::end_scene(const SimWorld& w) {
  Tables& t = *t_;
  const int si = w.scene_index;
  std::vector<json>& anns = t.scene_annotation;
  for (auto& [actor, rows] : t.scene_anns) {
    for (size_t k = 0; k < rows.size(); ++k) {
      if (k > 0) anns[rows[k]]["prev"] = anns[rows[k - 1]]["token"];
      if (k + 1 < rows.size()) anns[rows[k]]["next"] = anns[rows[k + 1]]["token"];
    }
    const std::string& category = w.actors[actor].category;
    t.instance.push_back(json{{"token", sim_token(seed_, "instance", si, actor)},
                              {"category_token", t.category_token.at(category)},
                              {"nbr_annotations", rows.size()},
                              {"first_annotation_token", anns[rows.front()]["token"]},
                              {"last_annotation_token", anns[rows.back()]["token"]}}
                             .dump());
  }
  for (const json& a : anns) t.annotation.push_back(a.dump());
  if (!t.scene_samples.empty()) {
    t.scene.push_back(json{{"token", sim_token(seed_, "scene", si)},
                           {"log_token", sim_token(seed_, "log", si)},
                           {"nbr_samples", t.scene_samples.size()},
                           {"first_sample_token", t.scene_samples.front()},
                           {"last_sample_token", t.scene_samples.back()},
                           {"name", sim_scene_name(si)},
                           {"description", "simulated " + w.kind + ", " + std::to_string(w.road.lanes_same) + "+" +
                                               std::to_string(w.road.lanes_opp) + " lanes"}}
                          .dump());
  }
  anns.clear();
  t.scene_anns.clear();
  t.scene_samples.clear();
}

void SimWriter::finish(const std::vector<std::string>& train, const std::vector<std::string>& val) {
  Tables& t = *t_;
  const fs::path dir = fs::path(root_) / kSimVersion;
  std::vector<json> category, attribute, visibility;
  const auto& names = lidarseg_category_names();
  for (size_t i = 0; i < names.size(); ++i)
    category.push_back({{"token", t.category_token.at(names[i])}, {"name", names[i]}, {"description", ""}, {"index", i}});
  for (const char* a : kAttributes) attribute.push_back({{"token", t.attribute_token.at(a)}, {"name", a}, {"description", ""}});
  for (int i = 0; i < 4; ++i)
    visibility.push_back({{"token", std::to_string(i + 1)}, {"level", kVisibility[i][0]}, {"description", kVisibility[i][1]}});
  const std::vector<json> sensor = {{{"token", t.sensor_token}, {"channel", "LIDAR_TOP"}, {"modality", "lidar"}}};
  write_table((dir / "scene.json").string(), t.scene);
  write_table((dir / "sample.json").string(), t.sample);
  write_table((dir / "sample_data.json").string(), t.sample_data);
  write_table((dir / "ego_pose.json").string(), t.ego_pose);
  write_table((dir / "calibrated_sensor.json").string(), t.calibrated_sensor);
  write_table((dir / "sensor.json").string(), sensor);
  write_table((dir / "log.json").string(), t.log);
  write_table((dir / "sample_annotation.json").string(), t.annotation);
  write_table((dir / "instance.json").string(), t.instance);
  write_table((dir / "category.json").string(), category);
  write_table((dir / "attribute.json").string(), attribute);
  write_table((dir / "visibility.json").string(), visibility);
  write_table((dir / "lidarseg.json").string(), t.lidarseg);
  write_table((dir / "map.json").string(), Rows{});
  const std::string split = json{{"train", train}, {"val", val}}.dump(1) + "\n";
  write_binary((dir / "split.json").string(), split.data(), split.size());
}

}  // namespace model
