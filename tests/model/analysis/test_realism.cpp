// Realism statistics: the ground rule, points in boxes and clutter on hand-made scans, the
// comparison on two tiny simulated dataroots, and (when the real keyframe is present beside
// the repository) the numbers of the real nuScenes keyframe.
#include "model/analysis/realism.h"
#include "model/analysis/ground.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

#include "model/dataset.h"
#include "model/sim/simulator.h"

namespace {

using model::Box;
using model::LidarPoint;
using model::Scene;

Scene flat_scan_with_box() {
  Scene s;
  s.sample_token = "hand";
  // A flat ground at z = -1.8 over a 20 x 20 m patch, 0.5 m grid, ring by row.
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j)
      s.points.push_back({-10.0f + 0.5f * i, -10.0f + 0.5f * j, -1.8f, 5.0f, float(j % 32)});
  // 100 points on a car-sized box at (5, 5) and 100 on a wall (no box) at x = -8.
  for (int k = 0; k < 100; ++k) s.points.push_back({5.0f + 0.01f * k, 5.0f, -1.0f, 30.0f, 20.0f});
  for (int k = 0; k < 100; ++k) s.points.push_back({-8.0f, -5.0f + 0.05f * k, 0.5f, 60.0f, 25.0f});
  Box car;
  car.cls = model::ObjectClass::car;
  car.category = "vehicle.car";
  car.x = 5.5, car.y = 5.0, car.z = -0.9, car.l = 4.0, car.w = 2.0, car.h = 1.6;  // above the ground points
  s.boxes.push_back(car);
  return s;
}

TEST(Realism, GroundRuleSharesAndObjectsOnAHandMadeScan) {
  const Scene s = flat_scan_with_box();
  const auto k = model::measure_keyframe_realism(s);
  const double n = 1800;
  EXPECT_EQ(k.points, 1800);
  EXPECT_NEAR(k.ground_share, 1600 / n, 1e-9);   // every ground point, nothing above it
  EXPECT_NEAR(k.in_box_share, 100 / n, 1e-9);    // the car's points
  EXPECT_NEAR(k.clutter_share, 100 / n, 1e-9);   // the wall: above the ground, in no box
  ASSERT_EQ(k.objects.size(), 1u);
  EXPECT_EQ(k.objects[0].points, 100);
  EXPECT_EQ(k.objects[0].group, 0);
  double sum = 0;
  for (double v : k.height_share) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-9);
  sum = 0;
  for (double v : k.intensity_share) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-9);
}

// Intensity per object group: the pooled histogram cannot tell bright plastic barriers from
// dark concrete ones, the per-group median can (docs/realism.md, "Barriers by material").
TEST(Realism, ObjectIntensityIsTheMedianOfEachGroupsBoxPoints) {
  Scene s = flat_scan_with_box();  // the car's 100 points have intensity 30
  for (int k = 0; k < 25; ++k) s.points.push_back({-3.0f + 0.05f * k, 2.0f, -1.2f, float(8 + k % 5), 18.0f});
  for (int k = 0; k < 5; ++k) s.points.push_back({0.0f, -6.0f + 0.05f * k, -1.2f, 90.0f, 18.0f});
  Box near_barrier, sparse_barrier;
  near_barrier.category = sparse_barrier.category = "movable_object.barrier";
  near_barrier.x = -2.4, near_barrier.y = 2.0, near_barrier.z = -1.2, near_barrier.l = 2.0, near_barrier.w = 0.6,
  near_barrier.h = 1.0;
  sparse_barrier = near_barrier;
  sparse_barrier.x = 0.0, sparse_barrier.y = -5.9, sparse_barrier.l = 0.6, sparse_barrier.w = 2.0;
  s.boxes.push_back(near_barrier);
  s.boxes.push_back(sparse_barrier);
  const auto k = model::measure_keyframe_realism(s);
  ASSERT_EQ(k.object_intensity.size(), model::realism_object_groups().size());
  EXPECT_DOUBLE_EQ(k.object_intensity[0], 30.0);  // car
  EXPECT_DOUBLE_EQ(k.object_intensity[1], -1.0);  // no pedestrian box
  EXPECT_DOUBLE_EQ(k.object_intensity[2], 10.5);  // 25 dark points (8-12) and 5 bright ones (90): median 10.5

  // Fewer than kRealismMinObjectPoints points in a group's boxes: no number for that keyframe.
  Scene few = s;
  few.boxes.erase(few.boxes.begin() + 1);  // only the sparse barrier (5 points) is left
  EXPECT_DOUBLE_EQ(model::measure_keyframe_realism(few).object_intensity[2], -1.0);

  // The comparison names it: a dark real barrier against bright simulated ones is outside.
  std::vector<model::KeyframeRealism> bright(60, k);
  for (auto& b : bright) b.object_intensity[2] = 61;
  const auto r = model::compare_realism(bright, {k});
  bool seen = false;
  for (const auto& st : r.stats)
    if (st.name == "object_intensity_barrier") {
      seen = true;
      EXPECT_TRUE(st.available);
      EXPECT_FALSE(st.inside);
      EXPECT_DOUBLE_EQ(st.real, 10.5);
    }
  EXPECT_TRUE(seen);
}

TEST(Realism, GroundFollowsEachCellNotOnePlane) {
  // A slope: z rises 0.25 m per 4 m cell; the per-cell rule keeps all of it as ground.
  Scene s;
  s.sample_token = "slope";
  for (int i = 0; i < 80; ++i)
    for (int j = 0; j < 10; ++j) s.points.push_back({0.25f * i, 0.3f * j, -1.8f + 0.015625f * i, 5, 0});
  EXPECT_NEAR(model::measure_keyframe_realism(s).ground_share, 1.0, 1e-9);
}

TEST(Realism, EmptyScanIsRefusedByName) {
  Scene s;
  s.sample_token = "empty-one";
  try {
    model::measure_keyframe_realism(s);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("empty-one"), std::string::npos);
  }
}

TEST(Realism, BandVerdictsFollowTheRealNumber) {
  std::vector<model::KeyframeRealism> sim;
  for (int i = 0; i < 20; ++i) {
    Scene s = flat_scan_with_box();
    // Vary the wall: 50..145 points, so clutter spans a band.
    s.points.resize(1700 + 5 * i + 50);
    sim.push_back(model::measure_keyframe_realism(s));
  }
  Scene real = flat_scan_with_box();
  // Far more clutter, spread so that no cell is mostly clutter (the ground rule holds).
  for (int k = 0; k < 300; ++k) real.points.push_back({-9.9f + 0.066f * k, -9.9f + 0.066f * ((k * 7) % 300), 1.0f, 200.0f, 31.0f});
  const auto r = model::compare_realism(sim, {model::measure_keyframe_realism(real)});
  bool seen = false;
  for (const auto& st : r.stats) {
    if (st.name != "clutter_share") continue;
    seen = true;
    EXPECT_TRUE(st.available);
    EXPECT_LT(st.p5, st.p95);
    EXPECT_GT(st.real, st.p95);
    EXPECT_FALSE(st.inside);
  }
  EXPECT_TRUE(seen);
  const auto same = model::compare_realism(sim, {sim[10]});
  for (const auto& st : same.stats) {
    if (st.name == "clutter_share" || st.name == "in_box_share") {
      EXPECT_TRUE(st.inside) << st.name;
    }
  }
  EXPECT_THROW(model::compare_realism({}, sim), std::invalid_argument);
}

struct TinyRoot {
  std::filesystem::path path;
  TinyRoot(uint64_t seed, const std::string& tag) {
    path = std::filesystem::temp_directory_path() / ("sl_realism_" + tag + "_" + std::to_string(std::random_device{}()));
    model::SimOptions o;
    o.out_dir = path.string();
    o.scenes = 1, o.frames = 3, o.seed = seed, o.val_fraction = 0;
    model::simulate_dataset(o);
  }
  ~TinyRoot() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

std::vector<model::KeyframeRealism> measure_root(const std::string& root) {
  model::LoadOptions lo;
  lo.dataroot = root;
  model::Dataset ds = model::load_dataset(lo);
  std::vector<model::KeyframeRealism> out;
  for (auto& s : ds.keyframes) {
    model::load_points(s);
    out.push_back(model::measure_keyframe_realism(s));
  }
  return out;
}

TEST(Realism, RunsOnTwoTinyDataroots) {
  TinyRoot a(3, "a"), b(4, "b");
  const auto sim = measure_root(a.path.string()), real = measure_root(b.path.string());
  ASSERT_EQ(sim.size(), 3u);
  ASSERT_EQ(real.size(), 3u);
  const auto r = model::compare_realism(sim, real);
  EXPECT_EQ(r.sim_keyframes, 3);
  EXPECT_EQ(r.real_keyframes, 3);
  EXPECT_GE(r.stats.size(), 10u);
  EXPECT_EQ(r.rings.x.size(), size_t(model::kRealismRings));
  EXPECT_EQ(r.height.x.size(), size_t(model::kRealismHeightBins));
  for (const auto& k : sim) {
    EXPECT_GT(k.points, 1000);
    EXPECT_GT(k.ground_share, 0.2);
    EXPECT_NEAR(k.ground_share + k.clutter_share + k.in_box_share, 1.0, 0.05);  // box points can sit on the ground
  }
  const std::string md = model::realism_markdown(r, "A", "B");
  EXPECT_NE(md.find("| clutter_share |"), std::string::npos);
  EXPECT_NE(md.find("| in_box_share |"), std::string::npos);
  EXPECT_NE(md.find("Points per object against distance"), std::string::npos);
}

// The real nuScenes keyframe lives beside the repository, never in it; skip when absent.
TEST(Realism, RealKeyframeNumbers) {
  const std::filesystem::path root = std::filesystem::path(SL_SOURCE_DIR) / ".." / "shared" / "data" / "real" /
                                     "nuscenes-scene-0061";
  if (!std::filesystem::exists(root / "v1.0-mini")) GTEST_SKIP() << "no real keyframe at " << root;
  const auto k = measure_root(root.string());
  ASSERT_EQ(k.size(), 1u);
  EXPECT_EQ(k[0].points, 34688);
  // 1084 points on every ring, a quarter of them the ego's roof and no-return placeholders.
  double returns = 0;
  for (double share : k[0].ring_share) returns += share;
  EXPECT_NEAR(returns + k[0].near_share, 1.0, 1e-9);
  EXPECT_NEAR(k[0].near_share, 0.244, 0.01);
  EXPECT_NEAR(k[0].clutter_share, 0.47, 0.01);
  // The boxes' num_lidar_pts sum to 1009 (2.9 %); the recount in the sensor frame (yaw only)
  // finds 990 points in boxes.
  EXPECT_NEAR(k[0].in_box_share, 0.029, 0.001);
}

}  // namespace

// The ground rule: the 5th percentile of z in each 4 m cell; with reach 1 a cell that holds
// only a raised surface (a roof, a canopy) takes the lowest level of the cells around it.
TEST(Ground, FifthPercentilePerCellAndReachTakesTheGroundBeside) {
  std::vector<model::LidarPoint> pts;
  for (int k = 0; k < 101; ++k) pts.push_back({1.0f, 1.0f, -2.0f + 0.01f * k, 0, 0});  // cell (0,0): z -2..-1
  for (int k = 0; k < 20; ++k) pts.push_back({5.0f, 1.0f, 0.5f, 0, 0});               // cell (1,0): only a roof
  const auto own = model::ground_levels(pts);
  EXPECT_NEAR(own[0], -2.0f + 0.05f, 1e-5);  // 5th percentile of 101 evenly spaced values
  EXPECT_NEAR(own[101], 0.5f, 1e-6);
  const auto reached = model::ground_levels(pts, 1);
  EXPECT_NEAR(reached[101], -1.95f, 1e-5);
  EXPECT_NEAR(reached[0], -1.95f, 1e-5);
  EXPECT_NEAR(model::quantile({3, 1, 2}, 0.5), 2.0, 1e-12);
  EXPECT_EQ(model::quantile({}, 0.5), 0.0);
  // realism's ground mask is that level plus 0.3 m
  const auto mask = model::realism_ground_mask(pts);
  EXPECT_TRUE(mask[0]);
  EXPECT_FALSE(mask[100]);  // z = -1.0 is above -1.95 + 0.3
  EXPECT_TRUE(mask[101]);   // the roof cell's own level
}
