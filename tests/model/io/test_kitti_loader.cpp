// KITTI object layout: camera-frame labels to the project frame, point counts, splits,
// bad label / calib / scan files.
#include <gtest/gtest.h>

#include <cmath>

#include "model/dataset.h"
#include "model/io/parsers.h"
#include "tests/model/io/fixture.h"

namespace {

using namespace test_io;
using model::DataError;

// Velodyne (x forward, y left, z up) -> camera (x right, y down, z forward), camera 0.27 m
// behind and 0.08 m below the LiDAR; R0_rect identity. Exact, so results can be worked by hand.
const char* kCalib =
    "P0: 7.215377e+02 0.000000e+00 6.095593e+02 0.000000e+00 0.000000e+00 7.215377e+02 1.728540e+02 0.0 0.0 0.0 1.0 0.0\n"
    "R0_rect: 1 0 0 0 1 0 0 0 1\n"
    "Tr_velo_to_cam: 0 -1 0 0.0 0 0 -1 -0.08 1 0 0 -0.27\n"
    "Tr_imu_to_velo: 1 0 0 0 0 1 0 0 0 0 1 0\n";

// Straight ahead 10 m (camera z), facing forward (rotation_y = -pi/2); a Van 5 m to the right
// facing the camera's +x; a cyclist; a tram (ignored class); a DontCare region (dropped).
const char* kLabel =
    "Car 0.00 0 -1.57 600 150 650 200 1.50 1.60 3.90 0.00 1.65 10.00 -1.5707963267948966\n"
    "Van 0.00 0 0.00 700 150 750 200 2.00 1.80 4.50 5.00 1.65 10.00 0.0\n"
    "Cyclist 0.50 1 0.3 100 150 150 200 1.70 0.60 1.80 -4.00 1.60 20.00 3.14159\n"
    "Tram 0.00 0 0.0 0 0 10 10 3.50 2.60 15.0 -10.0 1.7 40.0 0.0\n"
    "DontCare -1 -1 -10 500 160 520 180 -1 -1 -1 -1000 -1000 -1000 -10\n";

std::string kitti_scan(const std::vector<model::LidarPoint>& velo) { return scan_bytes(velo, 4); }

// 7 returns inside the car (velodyne frame: 10.27 m ahead, 0.98 m below the LiDAR), 3 outside.
std::vector<model::LidarPoint> car_scan() {
  std::vector<model::LidarPoint> p;
  for (int i = 0; i < 7; ++i) p.push_back({10.27f + 0.2f * (i - 3), 0.1f * (i - 3), -0.98f + 0.05f * i, 0.25f, 0});
  p.push_back({30.0f, 0.0f, 0.0f, 0.5f, 0});
  p.push_back({10.27f, 3.0f, -0.98f, 0.5f, 0});
  p.push_back({10.27f, 0.0f, 1.0f, 0.5f, 0});  // above the roof
  return p;
}

void write_frame(const fs::path& dir, const std::string& id, const std::string& label, const std::string& calib,
                 const std::vector<model::LidarPoint>& velo) {
  write_bytes(dir / "velodyne" / (id + ".bin"), kitti_scan(velo));
  write_bytes(dir / "label_2" / (id + ".txt"), label);
  write_bytes(dir / "calib" / (id + ".txt"), calib);
}

model::Dataset load(const fs::path& root) {
  model::LoadOptions o;
  o.dataroot = root.string();
  o.format = model::DataFormat::kitti;
  return model::load_dataset(o);
}

TEST(KittiTest, LabelsLandInTheProjectFrame) {
  TempDir dir;
  write_frame(dir.path() / "training", "000000", kLabel, kCalib, car_scan());
  model::Dataset ds = load(dir.path());
  ASSERT_TRUE(ds.problems.empty()) << ds.problems[0];
  ASSERT_EQ(ds.keyframes.size(), 1u);
  const model::Scene& s = ds.keyframes[0];
  EXPECT_EQ(s.dataset, "kitti");
  EXPECT_EQ(s.sample_token, "training/000000");
  EXPECT_EQ(s.lidar_path, "training/velodyne/000000.bin");
  EXPECT_EQ(s.split, "train");
  ASSERT_EQ(s.boxes.size(), 4u);  // DontCare dropped

  const model::Box& car = s.boxes[0];
  EXPECT_EQ(car.cls, model::ObjectClass::car);
  EXPECT_EQ(car.category, "Car");
  EXPECT_NEAR(car.x, 0.0, 1e-9);     // straight ahead ...
  EXPECT_NEAR(car.y, 10.27, 1e-9);   // ... lands at +y (10 m + the 0.27 m camera offset)
  EXPECT_NEAR(car.z, -0.98, 1e-9);   // box centre: bottom 1.65 m below the camera, h/2 up, LiDAR 0.08 m higher
  EXPECT_NEAR(car.yaw, M_PI / 2, 1e-9);  // heading forward
  EXPECT_DOUBLE_EQ(car.l, 3.9);
  EXPECT_DOUBLE_EQ(car.w, 1.6);
  EXPECT_DOUBLE_EQ(car.h, 1.5);
  EXPECT_EQ(car.num_lidar_pts, 7);
  EXPECT_EQ(car.token, "training/000000/1");

  const model::Box& van = s.boxes[1];
  EXPECT_EQ(van.cls, model::ObjectClass::car);
  EXPECT_NEAR(van.x, 5.0, 1e-9);  // camera +x is right
  EXPECT_NEAR(van.y, 10.27, 1e-9);
  EXPECT_NEAR(van.yaw, 0.0, 1e-9);  // rotation_y 0 faces camera +x = project +x
  EXPECT_EQ(van.num_lidar_pts, 0);

  EXPECT_EQ(s.boxes[2].cls, model::ObjectClass::bicycle);
  EXPECT_NEAR(s.boxes[2].x, -4.0, 1e-9);
  EXPECT_NEAR(std::abs(s.boxes[2].yaw), M_PI, 1e-4);  // rotation_y = pi faces camera -x = left
  EXPECT_EQ(s.boxes[3].cls, model::ObjectClass::none);
  EXPECT_EQ(s.boxes[3].category, "Tram");
}

TEST(KittiTest, PointsComeInTheProjectFrame) {
  TempDir dir;
  write_frame(dir.path() / "training", "000000", kLabel, kCalib, car_scan());
  model::Dataset ds = load(dir.path());
  model::Scene s = ds.keyframes[0];
  model::load_points(s);
  ASSERT_EQ(s.points.size(), 10u);
  EXPECT_FLOAT_EQ(s.points[7].x, 0.0f);   // velodyne (30, 0, 0): 30 m ahead
  EXPECT_FLOAT_EQ(s.points[7].y, 30.0f);
  EXPECT_FLOAT_EQ(s.points[8].x, -3.0f);  // velodyne y = 3 (left) -> x = -3
  EXPECT_FLOAT_EQ(s.points[8].intensity, 0.5f);
  EXPECT_FLOAT_EQ(s.points[8].ring, 0.0f);
  EXPECT_EQ(model::io::count_points_in_box(s.points, s.boxes[0]), 7);
}

// A real KITTI calibration (training/000000): the rotation is not a pure axis swap, so the
// label -> LiDAR conversion and the inverse (LiDAR -> camera) must agree.
TEST(KittiTest, RealCalibrationRoundTrip) {
  const char* calib =
      "R0_rect: 9.999239e-01 9.837760e-03 -7.445048e-03 -9.869795e-03 9.999421e-01 -4.278459e-03 7.402527e-03 "
      "4.351614e-03 9.999631e-01\n"
      "Tr_velo_to_cam: 7.533745e-03 -9.999714e-01 -6.166020e-04 -4.069766e-03 1.480249e-02 7.280733e-04 "
      "-9.998902e-01 -7.631618e-02 9.998621e-01 7.523790e-03 1.480755e-02 -2.717806e-01\n";
  model::io::KittiCalib c = model::io::parse_kitti_calib(calib, "calib.txt");
  model::io::KittiLabel l;
  l.type = "Pedestrian";
  l.h = 1.89;
  l.w = 0.48;
  l.l = 1.2;
  l.x = 1.84;
  l.y = 1.47;
  l.z = 8.41;
  l.rotation_y = 0.01;
  model::Box b = model::io::kitti_label_to_box(l, c);
  Eigen::Matrix4d rect = Eigen::Matrix4d::Identity();
  rect.topLeftCorner<3, 3>() = c.r0_rect;
  // project -> velodyne -> camera must give back the label's centre.
  Eigen::Vector4d velo(b.y, -b.x, b.z, 1.0);
  Eigen::Vector4d cam = rect * c.tr_velo_to_cam * velo;
  EXPECT_NEAR(cam.x(), l.x, 1e-9);
  EXPECT_NEAR(cam.y(), l.y - l.h / 2, 1e-9);
  EXPECT_NEAR(cam.z(), l.z, 1e-9);
  EXPECT_EQ(b.cls, model::ObjectClass::pedestrian);
  // roughly 8.7 m ahead, 1.8 m right, and heading about +x (rotation_y ~ 0)
  EXPECT_NEAR(b.y, 8.7, 0.1);
  EXPECT_NEAR(b.x, 1.8, 0.1);
  EXPECT_NEAR(b.yaw, 0.0, 0.03);
}

TEST(KittiTest, SplitsAndLayouts) {
  TempDir dir;
  write_frame(dir.path() / "training", "000000", kLabel, kCalib, car_scan());
  write_frame(dir.path() / "training", "000001", "", kCalib, car_scan());
  write_bytes(dir.path() / "testing" / "velodyne" / "000000.bin", kitti_scan(car_scan()));  // no labels
  model::Dataset ds = load(dir.path());
  ASSERT_EQ(ds.keyframes.size(), 3u);
  EXPECT_EQ(ds.keyframes[0].sample_token, "testing/000000");
  EXPECT_EQ(ds.keyframes[0].split, "");
  EXPECT_TRUE(ds.keyframes[0].boxes.empty());
  EXPECT_EQ(ds.keyframes[1].split, "train");
  EXPECT_TRUE(ds.keyframes[2].boxes.empty());
  // ImageSets/{train,val}.txt decide the split of training/ frames when present.
  write_bytes(dir.path() / "ImageSets" / "train.txt", "000000\n");
  write_bytes(dir.path() / "ImageSets" / "val.txt", "000001\n");
  ds = load(dir.path());
  EXPECT_EQ(ds.keyframes[1].split, "train");
  EXPECT_EQ(ds.keyframes[2].split, "val");
  EXPECT_EQ(ds.keyframes[0].split, "");

  TempDir flat;  // velodyne/ label_2/ calib/ directly under the dataroot
  write_frame(flat.path(), "000042", kLabel, kCalib, car_scan());
  ds = load(flat.path());
  ASSERT_EQ(ds.keyframes.size(), 1u);
  EXPECT_EQ(ds.keyframes[0].sample_token, "000042");
  EXPECT_EQ(ds.keyframes[0].split, "");
  EXPECT_EQ(ds.keyframes[0].boxes[0].num_lidar_pts, 7);
}

TEST(KittiTest, NotADataroot) {
  TempDir dir;
  EXPECT_THROW(load(dir.path()), DataError);
  try {
    load(dir.path());
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("not a KITTI dataroot"), std::string::npos);
  }
}

struct KittiBadCase {
  const char* name;
  std::string label, calib;
  std::string scan;  // empty: the good scan
  std::vector<const char*> expect;
};

class KittiBadFrame : public ::testing::TestWithParam<KittiBadCase> {};

TEST_P(KittiBadFrame, SkipsTheFrameAndNamesFileLineField) {
  TempDir dir;
  const KittiBadCase& c = GetParam();
  write_frame(dir.path() / "training", "000000", kLabel, kCalib, car_scan());
  write_frame(dir.path() / "training", "000001", c.label, c.calib, car_scan());
  if (!c.scan.empty()) write_bytes(dir.path() / "training" / "velodyne" / "000001.bin", c.scan);
  model::Dataset ds = load(dir.path());
  EXPECT_EQ(ds.skipped_keyframes, 1);
  ASSERT_EQ(ds.keyframes.size(), 1u);
  EXPECT_EQ(ds.keyframes[0].sample_token, "training/000000");
  ASSERT_EQ(ds.problems.size(), 1u);
  for (const char* x : c.expect) EXPECT_NE(ds.problems[0].find(x), std::string::npos) << ds.problems[0] << " / " << x;
}

const KittiBadCase kKittiBad[] = {
    {"UnknownType", std::string(kLabel) + "Spaceship 0 0 0 0 0 1 1 1 1 1 1 1 1 0\n", kCalib, "",
     {"label_2/000001.txt", "line 6", "'type'", "Spaceship"}},
    {"ShortLine", "Car 0 0 0 0 0 1 1 1 1 1\n", kCalib, "", {"label_2/000001.txt", "line 1", "15 fields"}},
    {"NanValue", "Car 0.00 0 -1.57 600 150 650 200 1.50 1.60 3.90 nan 1.65 10.00 0\n", kCalib, "",
     {"label_2/000001.txt", "line 1", "'x'", "nan"}},
    {"NegativeSize", "Car 0.00 0 -1.57 600 150 650 200 -1.50 1.60 3.90 0 1.65 10.00 0\n", kCalib, "",
     {"label_2/000001.txt", "line 1", "non-negative"}},
    {"CalibWithoutTr", kLabel, "R0_rect: 1 0 0 0 1 0 0 0 1\n", "", {"calib/000001.txt", "'Tr_velo_to_cam'", "missing"}},
    {"CalibShortR0", kLabel, "R0_rect: 1 0 0 0 1 0 0 0\nTr_velo_to_cam: 0 -1 0 0 0 0 -1 0 1 0 0 0\n", "",
     {"calib/000001.txt", "line 1", "'R0_rect'", "9 numbers"}},
    {"CalibSingular", kLabel, "R0_rect: 1 0 0 0 1 0 0 0 1\nTr_velo_to_cam: 0 0 0 0 0 0 0 0 0 0 0 0\n", "",
     {"calib/000001.txt", "'Tr_velo_to_cam'", "invertible"}},
    {"OddSizedScan", kLabel, kCalib, std::string(30, '\0'), {"velodyne/000001.bin", "multiple of 16"}},
    {"NonFiniteScan", kLabel, kCalib, kitti_scan({{1, 2, 3, 0, 0}, {INFINITY, 0, 0, 0, 0}}),
     {"velodyne/000001.bin", "point 1", "'x'"}},
};

INSTANTIATE_TEST_SUITE_P(Cases, KittiBadFrame, ::testing::ValuesIn(kKittiBad),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(KittiTest, MissingLabelOrCalibFile) {
  TempDir dir;
  write_frame(dir.path() / "training", "000000", kLabel, kCalib, car_scan());
  write_frame(dir.path() / "training", "000001", kLabel, kCalib, car_scan());
  fs::remove(dir.path() / "training" / "calib" / "000001.txt");
  fs::remove(dir.path() / "training" / "label_2" / "000000.txt");
  model::Dataset ds = load(dir.path());
  EXPECT_EQ(ds.skipped_keyframes, 2);
  ASSERT_EQ(ds.problems.size(), 2u);
  EXPECT_NE(ds.problems[0].find("label_2/000000.txt: label file missing"), std::string::npos) << ds.problems[0];
  EXPECT_NE(ds.problems[1].find("calib/000001.txt: calib file missing"), std::string::npos) << ds.problems[1];
}

}  // namespace
