// nuScenes loader: frames, splits, version discovery, and every kind of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "model/dataset.h"
#include "model/io/parsers.h"
#include "tests/model/io/fixture.h"

namespace {

using namespace test_io;
using model::DataError;

model::Dataset load(const fs::path& root, const std::string& version = "") {
  model::LoadOptions o;
  o.dataroot = root.string();
  o.version = version;
  return model::load_dataset(o);
}

const model::Scene* find(const model::Dataset& ds, const std::string& token) {
  for (const auto& s : ds.keyframes)
    if (s.sample_token == token) return &s;
  return nullptr;
}

// The problem lines that contain every one of `parts`.
int count_problems(const model::Dataset& ds, std::initializer_list<const char*> parts) {
  int n = 0;
  for (const auto& p : ds.problems) {
    bool all = true;
    for (const char* x : parts) all = all && p.find(x) != std::string::npos;
    n += all;
  }
  return n;
}

std::string dump_problems(const model::Dataset& ds) {
  std::string s;
  for (const auto& p : ds.problems) s += p + "\n";
  return s;
}

// Expects load() to throw DataError whose message contains each of `parts`.
void expect_error(const fs::path& root, std::initializer_list<const char*> parts, const std::string& version = "") {
  try {
    load(root, version);
    ADD_FAILURE() << "no DataError";
  } catch (const DataError& e) {
    for (const char* x : parts) EXPECT_NE(std::string(e.what()).find(x), std::string::npos) << e.what() << " / " << x;
  }
}

class NuScenesTest : public ::testing::Test {
 protected:
  void SetUp() override { fix = make_fixture(default_frames()); }
  void write() { write_fixture(dir.path(), fix); }
  TempDir dir;
  Fixture fix;
};

TEST_F(NuScenesTest, BoxesComeBackInTheSensorFrame) {
  write();
  model::Dataset ds = load(dir.path());
  EXPECT_EQ(ds.version, "v1.0-mini");
  EXPECT_TRUE(ds.problems.empty()) << dump_problems(ds);
  EXPECT_EQ(ds.skipped_keyframes, 0);
  ASSERT_EQ(ds.keyframes.size(), 4u);
  for (const TruthFrame& fr : fix.frames) {
    const model::Scene* s = find(ds, fr.sample_token);
    ASSERT_NE(s, nullptr) << fr.sample_token;
    EXPECT_EQ(s->dataset, "nuscenes");
    EXPECT_EQ(s->scene_name, fr.scene_name);
    EXPECT_EQ(s->timestamp, fr.timestamp);
    EXPECT_EQ(s->lidar_path, "samples/LIDAR_TOP/n015__LIDAR_TOP__" + fr.sample_token + ".pcd.bin");
    EXPECT_TRUE(fs::path(s->scan_path).is_absolute());
    EXPECT_TRUE(fs::exists(s->scan_path));
    EXPECT_TRUE(s->points.empty());
    EXPECT_TRUE(s->lidarseg_path.empty());
    ASSERT_EQ(s->boxes.size(), fr.boxes.size());
    for (size_t i = 0; i < fr.boxes.size(); ++i) {
      const TruthBox& t = fr.boxes[i];
      const model::Box& b = s->boxes[i];
      EXPECT_EQ(b.token, t.token);
      EXPECT_EQ(b.instance_token, t.instance_token);
      EXPECT_EQ(b.category, t.category);
      EXPECT_EQ(b.cls, model::class_from_nuscenes_category(t.category));
      EXPECT_NEAR(b.x, t.x, 1e-4);
      EXPECT_NEAR(b.y, t.y, 1e-4);
      EXPECT_NEAR(b.z, t.z, 1e-4);
      EXPECT_NEAR(b.l, t.l, 1e-9);
      EXPECT_NEAR(b.w, t.w, 1e-9);
      EXPECT_NEAR(b.h, t.h, 1e-9);
      EXPECT_NEAR(angle_diff(b.yaw, t.yaw), 0.0, 1e-5) << b.token;
      EXPECT_EQ(b.num_lidar_pts, t.num_lidar_pts);
    }
  }
  // sorted by (scene_name, timestamp)
  EXPECT_EQ(ds.keyframes[0].scene_name, "scene-0061");
  EXPECT_LT(ds.keyframes[0].timestamp, ds.keyframes[1].timestamp);
  EXPECT_EQ(ds.keyframes[2].scene_name, "scene-0103");
  EXPECT_EQ(ds.keyframes[0].boxes[1].cls, model::ObjectClass::pedestrian);
  EXPECT_EQ(ds.keyframes[0].boxes[2].cls, model::ObjectClass::bus);
  EXPECT_EQ(ds.keyframes[0].boxes[3].cls, model::ObjectClass::none);
}

// Worked by hand: ego at (10, 0, 0) facing global +y (yaw +90 deg; ego frame x forward),
// LIDAR 1.8 m up and turned -90 deg like nuScenes' LIDAR_TOP (sensor x right, y forward).
// A box at global (10, -5, 1.8) facing global +y is 5 m behind the sensor, heading along
// the ego: sensor (0, -5, 0), yaw +90 deg.
TEST(NuScenesHandTest, TransformWorkedByHand) {
  TempDir dir;
  TruthFrame fr;
  fr.sample_token = "hand";
  Fixture f = make_fixture({fr});
  f.calibrated_sensor[0]["translation"] = {0.0, 0.0, 1.8};
  double c = std::cos(M_PI / 4), s = std::sin(M_PI / 4);
  f.calibrated_sensor[0]["rotation"] = {c, 0.0, 0.0, -s};
  f.ego_pose[0]["translation"] = {10.0, 0.0, 0.0};
  f.ego_pose[0]["rotation"] = {c, 0.0, 0.0, s};
  f.sample_annotation = json::array({{{"token", "a"}, {"sample_token", "hand"}, {"instance_token", "i"},
                                      {"translation", {10.0, -5.0, 1.8}}, {"size", {2.0, 4.0, 1.5}},
                                      {"rotation", {c, 0.0, 0.0, s}}, {"num_lidar_pts", 7}}});
  f.instance = json::array({{{"token", "i"}, {"category_token", "c"}}});
  f.category = json::array({{{"token", "c"}, {"name", "vehicle.truck"}}});
  write_fixture(dir.path(), f);
  model::Dataset ds = load(dir.path());
  ASSERT_EQ(ds.keyframes.size(), 1u);
  ASSERT_EQ(ds.keyframes[0].boxes.size(), 1u);
  const model::Box& b = ds.keyframes[0].boxes[0];
  EXPECT_NEAR(b.x, 0.0, 1e-9);
  EXPECT_NEAR(b.y, -5.0, 1e-9);
  EXPECT_NEAR(b.z, 0.0, 1e-9);
  EXPECT_NEAR(b.yaw, M_PI / 2, 1e-9);
  EXPECT_DOUBLE_EQ(b.w, 2.0);
  EXPECT_DOUBLE_EQ(b.l, 4.0);
  EXPECT_EQ(b.cls, model::ObjectClass::truck);
}

TEST_F(NuScenesTest, OfficialMiniSplits) {
  fix = make_fixture([] {
    auto fr = default_frames();
    fr[0].scene_name = "scene-9999";  // in no official list
    return fr;
  }());
  write();
  model::Dataset ds = load(dir.path());
  EXPECT_EQ(find(ds, "s0k0")->split, "");
  EXPECT_EQ(find(ds, "s0k1")->split, "mini_val");    // scene-0103
  EXPECT_EQ(find(ds, "s1k0")->split, "mini_train");  // scene-0061
}

TEST(NuScenesSplitTest, OfficialTrainvalSplits) {
  TempDir dir;
  std::vector<TruthFrame> frames(3);
  frames[0].scene_name = "scene-0001";
  frames[1].scene_name = "scene-0003";
  frames[2].scene_name = "scene-0061";
  write_fixture(dir.path(), make_fixture(frames, "v1.0-trainval"));
  model::Dataset ds = load(dir.path());
  ASSERT_EQ(ds.keyframes.size(), 3u);
  EXPECT_EQ(ds.keyframes[0].split, "train");
  EXPECT_EQ(ds.keyframes[1].split, "val");
  EXPECT_EQ(ds.keyframes[2].split, "train");  // scene-0061 is in trainval's train list
  EXPECT_EQ(ds.keyframes[0].dataset, "nuscenes");
}

TEST(NuScenesSplitTest, SimSplitFileWins) {
  TempDir dir;
  std::vector<TruthFrame> frames(3);
  frames[0].scene_name = "sim-0000";
  frames[1].scene_name = "sim-0001";
  frames[2].scene_name = "sim-0002";
  write_fixture(dir.path(), make_fixture(frames, "v1.0-sim"));
  write_json(dir.path() / "v1.0-sim" / "split.json", {{"train", {"sim-0000", "sim-0002"}}, {"val", {"sim-0001"}}});
  model::Dataset ds = load(dir.path());
  ASSERT_EQ(ds.keyframes.size(), 3u);
  EXPECT_EQ(ds.keyframes[0].dataset, "sim");
  EXPECT_EQ(ds.keyframes[0].split, "train");
  EXPECT_EQ(ds.keyframes[1].split, "val");
  EXPECT_EQ(ds.keyframes[2].split, "train");
}

TEST_F(NuScenesTest, BadSplitFileIsFatal) {
  write();
  write_bytes(dir.path() / "v1.0-mini" / "split.json", "{\"train\": [1, 2]}");
  expect_error(dir.path(), {"split.json", "train", "scene name"});
}

TEST_F(NuScenesTest, VersionDiscovery) {
  write();
  EXPECT_EQ(load(dir.path()).version, "v1.0-mini");
  EXPECT_EQ(load(dir.path(), "v1.0-mini").version, "v1.0-mini");
  fs::create_directories(dir.path() / "maps");  // a folder without tables does not count
  EXPECT_EQ(load(dir.path()).version, "v1.0-mini");
  Fixture other = make_fixture(default_frames(), "v1.0-trainval");
  write_fixture(dir.path(), other);
  expect_error(dir.path(), {"several version folders", "v1.0-mini", "v1.0-trainval", "--version"});
  EXPECT_EQ(load(dir.path(), "v1.0-trainval").version, "v1.0-trainval");
  expect_error(dir.path(), {"'v1.0-test'", "v1.0-mini, v1.0-trainval"}, "v1.0-test");
}

TEST(NuScenesDataroot, NotADataroot) {
  TempDir dir;
  expect_error(dir.path(), {dir.path().string().c_str(), "not a nuScenes dataroot", "sample.json"});
  expect_error(dir.path() / "nope", {"nope", "not a directory"});
}

TEST_F(NuScenesTest, LoadPointsReadsTheScan) {
  write();
  model::Dataset ds = load(dir.path());
  model::Scene* s = &ds.keyframes[0];
  model::load_points(*s);
  const TruthFrame* fr = nullptr;
  for (const auto& f : fix.frames)
    if (f.sample_token == s->sample_token) fr = &f;
  ASSERT_NE(fr, nullptr);
  ASSERT_EQ(s->points.size(), fr->points.size());
  for (size_t i = 0; i < s->points.size(); ++i) {
    EXPECT_EQ(s->points[i].x, fr->points[i].x);
    EXPECT_EQ(s->points[i].z, fr->points[i].z);
    EXPECT_EQ(s->points[i].intensity, fr->points[i].intensity);
    EXPECT_EQ(s->points[i].ring, fr->points[i].ring);
  }
}

TEST_F(NuScenesTest, LoadPointsRejectsOddSizedAndNonFiniteScans) {
  write();
  model::Dataset ds = load(dir.path());
  model::Scene s = ds.keyframes[0];
  std::string bytes = scan_bytes(fix.frames[0].points);
  write_bytes(s.scan_path, bytes.substr(0, bytes.size() - 3));
  try {
    model::load_points(s);
    ADD_FAILURE();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find(s.scan_path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("multiple of 20"), std::string::npos) << e.what();
  }
  std::vector<model::LidarPoint> pts = {{1, 2, 3, 4, 5}, {1, 2, std::nanf(""), 4, 5}};
  write_bytes(s.scan_path, scan_bytes(pts));
  try {
    model::load_points(s);
    ADD_FAILURE();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("point 1: field 'z'"), std::string::npos) << e.what();
  }
  fs::remove(s.scan_path);
  EXPECT_THROW(model::load_points(s), DataError);
}

TEST_F(NuScenesTest, MissingTableIsFatal) {
  write();
  fs::remove(dir.path() / "v1.0-mini" / "instance.json");
  expect_error(dir.path(), {"instance.json", "missing table"});
}

TEST_F(NuScenesTest, UnreadableJsonIsFatal) {
  write();
  std::string text = fix.sample.dump();
  write_bytes(dir.path() / "v1.0-mini" / "sample.json", text.substr(0, text.size() / 2));
  expect_error(dir.path(), {"sample.json", "unreadable JSON"});
  write_bytes(dir.path() / "v1.0-mini" / "sample.json", "{\"token\": \"x\"}");
  expect_error(dir.path(), {"sample.json", "JSON array"});
  write_bytes(dir.path() / "v1.0-mini" / "sample.json", "[1, 2]");
  expect_error(dir.path(), {"sample.json", "record #0", "JSON object"});
}

TEST_F(NuScenesTest, RowWithoutTokenIsFatal) {
  fix.ego_pose[1].erase("token");
  write();
  expect_error(dir.path(), {"ego_pose.json", "record #1", "field 'token'"});
}

// One broken keyframe is skipped, the other three load, and the problem names the
// file, the record and the field.
struct BrokenCase {
  const char* name;
  void (*edit)(Fixture&);
  std::vector<const char*> expect;
};

class BrokenKeyframe : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenKeyframe, SkipsOnlyThatKeyframe) {
  TempDir dir;
  Fixture f = make_fixture(default_frames());
  GetParam().edit(f);
  write_fixture(dir.path(), f);
  model::Dataset ds = load(dir.path());
  EXPECT_EQ(ds.skipped_keyframes, 1);
  EXPECT_EQ(ds.keyframes.size(), 3u);
  EXPECT_EQ(find(ds, "s0k1"), nullptr);
  ASSERT_EQ(ds.problems.size(), 1u) << dump_problems(ds);
  for (const char* x : GetParam().expect) EXPECT_NE(ds.problems[0].find(x), std::string::npos) << ds.problems[0];
  EXPECT_NE(ds.problems[0].find("s0k1 skipped"), std::string::npos) << ds.problems[0];
}

// default_frames(): keyframe s0k1 is the second frame (index 1): sample_data rows 3..5,
// ego_pose rows 2..3, annotations 4..7.
const BrokenCase kBrokenCases[] = {
    {"DanglingEgoPose", [](Fixture& f) { f.sample_data[3]["ego_pose_token"] = "nowhere"; },
     {"sample_data.json", "sd_s0k1", "'ego_pose_token'", "dangling", "nowhere"}},
    {"DanglingCalibratedSensor", [](Fixture& f) { f.sample_data[3]["calibrated_sensor_token"] = "nowhere"; },
     {"sample_data.json", "sd_s0k1", "'calibrated_sensor_token'", "dangling"}},
    {"DanglingSceneToken", [](Fixture& f) { f.sample[1]["scene_token"] = "nowhere"; },
     {"sample.json", "s0k1", "'scene_token'", "dangling"}},
    {"DanglingInstance", [](Fixture& f) { f.sample_annotation[5]["instance_token"] = "nowhere"; },
     {"sample_annotation.json", "ann_s0k1_2", "'instance_token'", "dangling"}},
    {"DanglingCategory",
     [](Fixture& f) {
       f.sample_annotation[5]["instance_token"] = "inst_lonely";
       f.instance.push_back({{"token", "inst_lonely"}, {"category_token", "cat_nowhere"}});
     },
     {"instance.json", "inst_lonely", "'category_token'", "dangling", "cat_nowhere"}},
    {"ZeroNormEgoQuaternion", [](Fixture& f) { f.ego_pose[2]["rotation"] = {0.0, 0.0, 0.0, 0.0}; },
     {"ego_pose.json", "ego_s0k1", "'rotation'", "zero-norm"}},
    {"NonFiniteTranslation",
     [](Fixture& f) { f.sample_annotation[4]["translation"] = json::array({1.0, std::nan(""), 0.0}); },
     {"sample_annotation.json", "ann_s0k1_1", "'translation'", "finite"}},
    {"MissingNumLidarPts", [](Fixture& f) { f.sample_annotation[6].erase("num_lidar_pts"); },
     {"sample_annotation.json", "ann_s0k1_3", "'num_lidar_pts'", "field missing"}},
    {"StringSize", [](Fixture& f) { f.sample_annotation[6]["size"] = "big"; },
     {"sample_annotation.json", "ann_s0k1_3", "'size'", "3 finite numbers"}},
    {"MissingScan", [](Fixture& f) { f.scans.erase(f.scans.begin() + 1); },
     {"n015__LIDAR_TOP__s0k1.pcd.bin", "scan file missing"}},
    {"OddSizedScan",
     [](Fixture& f) {
       f.sample_data[3]["filename"] = "samples/LIDAR_TOP/odd.pcd.bin";
       f.scans.emplace_back("samples/LIDAR_TOP/odd.pcd.bin", std::vector<model::LidarPoint>{});
     },
     {"odd.pcd.bin", "empty scan"}},
    {"NoLidarKeyframe", [](Fixture& f) { f.sample_data[3]["is_key_frame"] = false; },
     {"sample.json", "s0k1", "no LIDAR_TOP key frame"}},
};

INSTANTIATE_TEST_SUITE_P(Cases, BrokenKeyframe, ::testing::ValuesIn(kBrokenCases),
                         [](const auto& info) { return std::string(info.param.name); });

// nlohmann writes NaN as null (caught as "expected 3 finite numbers" above); a literal
// overflow (1e999) is refused by the JSON parser itself: fatal, naming file and record.
TEST_F(NuScenesTest, OverflowingNumberIsFatal) {
  write();
  json ego = fix.ego_pose;
  ego[2]["translation"] = {123456.0, 0.0, 0.0};
  std::string text = ego.dump();
  auto at = text.find("123456.0");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 8, "1e999");
  write_bytes(dir.path() / "v1.0-mini" / "ego_pose.json", text);
  expect_error(dir.path(), {"ego_pose.json", "record #2", "1e999"});
}

TEST_F(NuScenesTest, OddSizedScanIsSkippedAtLoad) {
  write();
  std::string bytes = scan_bytes(fix.frames[2].points);
  write_bytes(dir.path() / fix.scans[2].first, bytes + "xyz");
  model::Dataset ds = load(dir.path());
  EXPECT_EQ(ds.skipped_keyframes, 1);
  EXPECT_EQ(count_problems(ds, {"s1k0.pcd.bin", "not a multiple of 20", "s1k0 skipped"}), 1) << dump_problems(ds);
}

TEST_F(NuScenesTest, UnknownCategoryNameIsIgnoredNotAnError) {
  fix.category[0]["name"] = "vehicle.hovercraft";
  write();
  model::Dataset ds = load(dir.path());
  EXPECT_TRUE(ds.problems.empty()) << dump_problems(ds);
  ASSERT_EQ(ds.keyframes.size(), 4u);
  EXPECT_EQ(ds.keyframes[0].boxes[0].category, "vehicle.hovercraft");
  EXPECT_EQ(ds.keyframes[0].boxes[0].cls, model::ObjectClass::none);
}

TEST_F(NuScenesTest, DanglingAnnotationSampleIsReportedNotSkipped) {
  fix.sample_annotation[0]["sample_token"] = "nowhere";
  write();
  model::Dataset ds = load(dir.path());
  EXPECT_EQ(ds.skipped_keyframes, 0);
  EXPECT_EQ(ds.keyframes.size(), 4u);
  EXPECT_EQ(count_problems(ds, {"sample_annotation.json", "'sample_token'", "dangling", "nowhere"}), 1);
}

// A repeated token in any table is a problem naming the table and the row; the first row is
// kept, so a later duplicate cannot change a keyframe, its pose or its boxes.
TEST_F(NuScenesTest, DuplicateTokensAreProblemsAndTheFirstRowWins) {
  const model::Dataset clean = [&] {
    write();
    return load(dir.path());
  }();
  ASSERT_EQ(clean.keyframes.size(), 4u);
  fix.sample.push_back(fix.sample[0]);
  json pose = fix.ego_pose[0];
  pose["translation"] = {500.0, 500.0, 0.0};
  fix.ego_pose.push_back(pose);
  json scene = fix.scene[0];
  scene["name"] = "renamed";
  fix.scene.push_back(scene);
  json ann = fix.sample_annotation[0];
  ann["translation"] = {900.0, 900.0, 0.0};
  fix.sample_annotation.push_back(ann);
  fix.instance.push_back(fix.instance[0]);
  fix.category.push_back(fix.category[0]);
  fix.log.push_back(fix.log[0]);
  fix.sensor.push_back(fix.sensor[0]);
  fix.calibrated_sensor.push_back(fix.calibrated_sensor[0]);
  write();
  model::Dataset ds = load(dir.path());
  for (const char* table : {"/sample.json", "/ego_pose.json", "/scene.json", "/sample_annotation.json",
                            "/instance.json", "/category.json", "/log.json", "/sensor.json", "/calibrated_sensor.json"})
    EXPECT_EQ(count_problems(ds, {table, "duplicate token", "record #"}), 1) << table << "\n" << dump_problems(ds);
  ASSERT_EQ(ds.keyframes.size(), clean.keyframes.size());
  for (size_t i = 0; i < ds.keyframes.size(); ++i) {
    EXPECT_EQ(ds.keyframes[i].scene_name, clean.keyframes[i].scene_name);
    ASSERT_EQ(ds.keyframes[i].boxes.size(), clean.keyframes[i].boxes.size());
    for (size_t b = 0; b < ds.keyframes[i].boxes.size(); ++b) {
      EXPECT_EQ(ds.keyframes[i].boxes[b].x, clean.keyframes[i].boxes[b].x);
      EXPECT_EQ(ds.keyframes[i].boxes[b].y, clean.keyframes[i].boxes[b].y);
    }
  }
}

TEST_F(NuScenesTest, ATableThatIsAFolderIsFatalAndNamed) {
  write();
  fs::remove(dir.path() / "v1.0-mini" / "scene.json");
  fs::create_directories(dir.path() / "v1.0-mini" / "scene.json");
  expect_error(dir.path(), {"scene.json", "is a folder"});
}

TEST_F(NuScenesTest, LidarsegLabels) {
  write();
  json seg = json::array({{{"token", "seg1"}, {"sample_data_token", "sd_s0k0"}, {"filename", "lidarseg/v1.0-mini/seg1.bin"}}});
  write_json(dir.path() / "v1.0-mini" / "lidarseg.json", seg);
  const size_t n = fix.frames[0].points.size();
  write_bytes(dir.path() / "lidarseg/v1.0-mini/seg1.bin", std::string(n, '\x11'));
  model::Dataset ds = load(dir.path());
  const model::Scene* s = find(ds, "s0k0");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->lidarseg_path, (fs::absolute(dir.path()) / "lidarseg/v1.0-mini/seg1.bin").lexically_normal().string());
  EXPECT_TRUE(find(ds, "s0k1")->lidarseg_path.empty());
  std::vector<unsigned char> labels = model::load_point_labels(*s, n);
  ASSERT_EQ(labels.size(), n);
  EXPECT_EQ(labels[0], 0x11);
  try {
    model::load_point_labels(*s, n + 1);
    ADD_FAILURE();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("seg1.bin"), std::string::npos);
  }
  EXPECT_THROW(model::load_point_labels(*find(ds, "s0k1"), n), DataError);
}

TEST(DatasetFormat, ParseAndName) {
  EXPECT_EQ(model::parse_format("nuscenes"), model::DataFormat::nuscenes);
  EXPECT_EQ(model::parse_format("kitti"), model::DataFormat::kitti);
  EXPECT_EQ(model::parse_format("pcd"), model::DataFormat::pcd);
  EXPECT_STREQ(model::format_name(model::DataFormat::kitti), "kitti");
  try {
    model::parse_format("waymo");
    ADD_FAILURE();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("waymo"), std::string::npos);
  }
}

}  // namespace

namespace {

std::vector<model::io::EgoPoseRow> parse_ego(const std::string& text) {
  std::istringstream in(text);
  std::vector<model::io::EgoPoseRow> rows;
  model::io::parse_ego_pose_table(in, "ego_pose.json", [&](model::io::EgoPoseRow&& r) { rows.push_back(std::move(r)); });
  return rows;
}

// Quaternions are normalised without overflow; zero, NaN-free but huge, and short arrays.
TEST(NuScenesTableParser, QuaternionChecks) {
  auto rows = parse_ego(R"([{"token": "a", "translation": [1, 2, 3], "rotation": [1e200, 0, 0, 1e200]},
                            {"token": "b", "translation": [1, 2, 3], "rotation": [2, 0, 0, 0]},
                            {"token": "c", "translation": [1, 2, 3], "rotation": [0, 0, 0, 0]},
                            {"token": "d", "translation": [1, 2, 3], "rotation": [1, 0, 0]},
                            {"token": "e", "translation": [1, 2], "rotation": [1, 0, 0, 0]}])");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_TRUE(rows[0].error.empty()) << rows[0].error;
  EXPECT_NEAR(rows[0].pose.q.w(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(rows[0].pose.q.z(), std::sqrt(0.5), 1e-12);
  EXPECT_TRUE(rows[1].error.empty());
  EXPECT_DOUBLE_EQ(rows[1].pose.q.w(), 1.0);
  EXPECT_NE(rows[2].error.find("ego_pose.json: record c (#2): field 'rotation'"), std::string::npos) << rows[2].error;
  EXPECT_NE(rows[2].error.find("zero-norm"), std::string::npos);
  EXPECT_NE(rows[3].error.find("field 'rotation': expected 4 finite numbers"), std::string::npos) << rows[3].error;
  EXPECT_NE(rows[4].error.find("field 'translation': expected 3 finite numbers"), std::string::npos) << rows[4].error;
}

}  // namespace
