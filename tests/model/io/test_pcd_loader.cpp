// PCD scans read through PCL, with and without the boxes sidecar.
#include <gtest/gtest.h>

#include <cstring>

#include "model/dataset.h"
#include "model/io/parsers.h"
#include "tests/model/io/fixture.h"

namespace {

using namespace test_io;
using model::DataError;

std::string pcd_header(const char* fields, const char* size, const char* type, const char* count, size_t n,
                       const char* data) {
  return std::string("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS ") + fields + "\nSIZE " + size +
         "\nTYPE " + type + "\nCOUNT " + count + "\nWIDTH " + std::to_string(n) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
         std::to_string(n) + "\nDATA " + data + "\n";
}

// A binary PCD (x y z intensity float32) of `pts`, `keep` of them actually written.
std::string binary_pcd(const std::vector<model::LidarPoint>& pts, size_t keep) {
  std::string s = pcd_header("x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1", pts.size(), "binary");
  for (size_t i = 0; i < keep; ++i) {
    float v[4] = {pts[i].x, pts[i].y, pts[i].z, pts[i].intensity};
    s.append(reinterpret_cast<const char*>(v), sizeof v);
  }
  return s;
}

std::vector<model::LidarPoint> some_points() {
  std::vector<model::LidarPoint> p;
  for (int i = 0; i < 6; ++i) p.push_back({1.0f + 0.1f * i, 10.0f - 0.2f * i, -1.0f + 0.1f * i, 5.0f * i, 0.0f});
  p.push_back({-20.0f, 3.5f, 0.25f, 99.0f, 0.0f});
  return p;
}

model::Dataset load(const fs::path& root) {
  model::LoadOptions o;
  o.dataroot = root.string();
  o.format = model::DataFormat::pcd;
  return model::load_dataset(o);
}

TEST(PcdTest, BinaryRoundTripThroughPcl) {
  TempDir dir;
  auto pts = some_points();
  write_bytes(dir.path() / "a.pcd", binary_pcd(pts, pts.size()));
  model::Dataset ds = load(dir.path());
  ASSERT_TRUE(ds.problems.empty()) << ds.problems[0];
  ASSERT_EQ(ds.keyframes.size(), 1u);
  model::Scene& s = ds.keyframes[0];
  EXPECT_EQ(s.dataset, "pcd");
  EXPECT_EQ(s.sample_token, "a");
  EXPECT_EQ(s.lidar_path, "a.pcd");
  EXPECT_TRUE(s.boxes.empty());
  model::load_points(s);
  ASSERT_EQ(s.points.size(), pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(s.points[i].x, pts[i].x);
    EXPECT_EQ(s.points[i].y, pts[i].y);
    EXPECT_EQ(s.points[i].z, pts[i].z);
    EXPECT_EQ(s.points[i].intensity, pts[i].intensity);
    EXPECT_EQ(s.points[i].ring, 0.0f);
  }
}

TEST(PcdTest, AsciiWithoutIntensityAndSingleFileDataroot) {
  TempDir dir;
  std::string text = pcd_header("x y z", "4 4 4", "F F F", "1 1 1", 2, "ascii") + "1.5 2.5 -0.5\n-3 4 0\n";
  write_bytes(dir.path() / "one.pcd", text);
  model::Dataset ds = load(dir.path() / "one.pcd");
  ASSERT_EQ(ds.keyframes.size(), 1u);
  model::load_points(ds.keyframes[0]);
  ASSERT_EQ(ds.keyframes[0].points.size(), 2u);
  EXPECT_FLOAT_EQ(ds.keyframes[0].points[1].x, -3.0f);
  EXPECT_FLOAT_EQ(ds.keyframes[0].points[1].y, 4.0f);
  EXPECT_FLOAT_EQ(ds.keyframes[0].points[1].intensity, 0.0f);
}

TEST(PcdTest, BoxesSidecar) {
  TempDir dir;
  auto pts = some_points();
  write_bytes(dir.path() / "b.pcd", binary_pcd(pts, pts.size()));
  write_json(dir.path() / "b.boxes.json",
             json::array({{{"class", "car"}, {"x", 1.25}, {"y", 9.5}, {"z", -0.75}, {"l", 2.0}, {"w", 2.0}, {"h", 1.0},
                           {"yaw", 0.3}, {"token", "car1"}},
                          {{"category", "human.pedestrian.child"}, {"x", -20}, {"y", 3.5}, {"z", 0}, {"l", 0.5},
                           {"w", 0.5}, {"h", 1.2}, {"yaw", 0}, {"num_lidar_pts", 42}},
                          {{"category", "static_object.bicycle_rack"}, {"x", 30}, {"y", 0}, {"z", 0}, {"l", 1},
                           {"w", 1}, {"h", 1}, {"yaw", 0}}}));
  model::Dataset ds = load(dir.path());
  ASSERT_TRUE(ds.problems.empty()) << ds.problems[0];
  ASSERT_EQ(ds.keyframes[0].boxes.size(), 3u);
  const auto& b = ds.keyframes[0].boxes;
  EXPECT_EQ(b[0].cls, model::ObjectClass::car);
  EXPECT_EQ(b[0].token, "car1");
  EXPECT_DOUBLE_EQ(b[0].yaw, 0.3);
  EXPECT_EQ(b[0].num_lidar_pts, 6);  // counted from the scan: points 0..5 lie inside, point 6 is 21 m away
  EXPECT_EQ(b[1].cls, model::ObjectClass::pedestrian);
  EXPECT_EQ(b[1].category, "human.pedestrian.child");
  EXPECT_EQ(b[1].num_lidar_pts, 42);  // given, not recounted
  EXPECT_EQ(b[1].token, "b/1");
  EXPECT_EQ(b[2].cls, model::ObjectClass::none);
  EXPECT_EQ(b[2].num_lidar_pts, 0);
}

TEST(PcdTest, BadInputs) {
  TempDir dir;
  auto pts = some_points();
  write_bytes(dir.path() / "good.pcd", binary_pcd(pts, pts.size()));
  write_bytes(dir.path() / "trunc.pcd", binary_pcd(pts, 3));
  write_bytes(dir.path() / "cls.pcd", binary_pcd(pts, pts.size()));
  write_json(dir.path() / "cls.boxes.json", json::array({{{"class", "spaceship"}, {"x", 0}, {"y", 0}, {"z", 0}, {"l", 1},
                                                          {"w", 1}, {"h", 1}, {"yaw", 0}}}));
  write_bytes(dir.path() / "yaw.pcd", binary_pcd(pts, pts.size()));
  write_json(dir.path() / "yaw.boxes.json",
             json::array({{{"class", "car"}, {"x", 0}, {"y", 0}, {"z", 0}, {"l", 1}, {"w", 1}, {"h", 1}, {"token", "t7"}}}));
  auto nan_pts = pts;
  nan_pts[2].y = std::nanf("");
  write_bytes(dir.path() / "nan.pcd", binary_pcd(nan_pts, nan_pts.size()));
  model::Dataset ds = load(dir.path());
  EXPECT_EQ(ds.keyframes.size(), 1u);
  EXPECT_EQ(ds.skipped_keyframes, 4);
  ASSERT_EQ(ds.problems.size(), 4u);
  auto has = [&](const char* a, const char* b) {
    for (const auto& p : ds.problems)
      if (p.find(a) != std::string::npos && p.find(b) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has("cls.boxes.json: record #0", "field 'class'"));
  EXPECT_TRUE(has("spaceship", "cls skipped"));
  EXPECT_TRUE(has("yaw.boxes.json: record #0 (token t7): field 'yaw'", "field missing"));
  EXPECT_TRUE(has("trunc.pcd", "truncated"));
  EXPECT_TRUE(has("nan.pcd: point 2", "field 'y'"));
  TempDir empty;
  EXPECT_THROW(load(empty.path()), DataError);
}

// What PCL would crash on, misread or allocate without bound is refused by the header check,
// naming the file and, where one is at fault, the header line.
TEST(PcdTest, HeaderCheckRefusesWhatPclWouldMisread) {
  auto refusal = [](const std::string& bytes) -> std::string {
    try {
      model::io::parse_pcd_header(bytes, bytes.size(), "s.pcd");
    } catch (const DataError& e) {
      return e.what();
    }
    return "";
  };
  auto expect_refused = [&](const std::string& bytes, const char* why) {
    const std::string msg = refusal(bytes);
    EXPECT_EQ(msg.rfind("s.pcd: ", 0), 0u) << msg;
    EXPECT_NE(msg.find(why), std::string::npos) << msg;
  };
  const auto pts = some_points();
  EXPECT_EQ(refusal(binary_pcd(pts, pts.size())), "");
  expect_refused("", "empty file");
  expect_refused("\x89PNG\r\n\x1a\n garbage", "header line 1");
  expect_refused(std::string(200, 'x'), "unknown keyword");
  expect_refused(pcd_header("x y z", "8 8 8", "F F F", "1 1 1", 1, "binary") + std::string(24, '\0'),
                 "field 'x' is TYPE F SIZE 8");
  expect_refused(pcd_header("x y", "4 4", "F F", "1 1", 1, "ascii") + "1 2\n", "lacks 'z'");
  expect_refused(pcd_header("x y z", "4 4", "F F F", "1 1 1", 1, "ascii"), "SIZE has 2 values for 3 FIELDS");
  expect_refused(binary_pcd(pts, 2), "truncated");
  expect_refused(pcd_header("x y z", "4 4 4", "F F F", "1 1 1", 9999999, "binary"), "truncated");
  expect_refused(pcd_header("x y z", "4 4 4", "F F F", "1 1 1", 99999999, "binary"), "MiB of points");
  expect_refused(pcd_header("x y z", "4 4 4", "F F F", "1 1 1", 5, "ascii") + "1 2 3\n", "truncated");
  std::string mismatch = pcd_header("x y z", "4 4 4", "F F F", "1 1 1", 2, "ascii") + "1 2 3\n4 5 6\n";
  mismatch.replace(mismatch.find("POINTS 2"), 8, "POINTS 3");
  expect_refused(mismatch, "is not WIDTH x HEIGHT");
  std::string packed = pcd_header("x y z", "4 4 4", "F F F", "1 1 1", 4, "binary_compressed");
  const uint32_t sizes[2] = {1u << 30, 48};
  packed.append(reinterpret_cast<const char*>(sizes), sizeof sizes);
  expect_refused(packed, "truncated");
  expect_refused(pcd_header("x y z", "4 4 4", "F F F", "1 1 1", 1, "json") + "{}", "DATA must be");
}

TEST(PcdTest, OrganizedCloudDropsNanPointsAsMissingReturns) {
  TempDir dir;
  std::string s = pcd_header("x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1", 4, "binary");
  s.replace(s.find("WIDTH 4\nHEIGHT 1"), 16, "WIDTH 2\nHEIGHT 2");
  const float nan = std::nanf("");
  const float v[4][4] = {{1, 2, 3, 4}, {nan, nan, nan, 0}, {5, 6, 7, 8}, {9, nan, 1, 1}};
  s.append(reinterpret_cast<const char*>(v), sizeof v);
  write_bytes(dir.path() / "org.pcd", s);
  model::Dataset ds = load(dir.path());
  ASSERT_EQ(ds.keyframes.size(), 1u) << (ds.problems.empty() ? "" : ds.problems[0]);
  model::load_points(ds.keyframes[0]);
  ASSERT_EQ(ds.keyframes[0].points.size(), 2u);
  EXPECT_EQ(ds.keyframes[0].points[1].x, 5.0f);
}

TEST(PcdTest, BoxesJsonParserRejectsGarbage) {
  EXPECT_THROW(model::io::parse_pcd_boxes_json("{", "x.boxes.json", "x"), DataError);
  EXPECT_THROW(model::io::parse_pcd_boxes_json("{}", "x.boxes.json", "x"), DataError);
  EXPECT_THROW(model::io::parse_pcd_boxes_json("[3]", "x.boxes.json", "x"), DataError);
  EXPECT_TRUE(model::io::parse_pcd_boxes_json("[]", "x.boxes.json", "x").empty());
}

}  // namespace
