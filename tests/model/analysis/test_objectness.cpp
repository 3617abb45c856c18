// The objectness rule on a hand-made street: what it keeps (a car, a pedestrian, a cone) and
// what it rejects (a long wall, a facade, a curb, a tree), each by the bound it names.
#include "model/analysis/objectness.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "model/analysis/ground.h"

namespace {

using model::LidarPoint;

constexpr float kGround = -1.8f;

// Points over a rectangle [x0,x1] x [y0,y1] from height h0 to h1 above the ground, every 0.1 m
// horizontally and every 0.2 m vertically (the rule's slice starts 0.4 m up).
void add_block(std::vector<LidarPoint>& pts, float x0, float x1, float y0, float y1, float h0, float h1) {
  for (float x = x0; x <= x1 + 1e-4f; x += 0.1f)
    for (float y = y0; y <= y1 + 1e-4f; y += 0.1f)
      for (float h = h0; h <= h1 + 1e-4f; h += 0.2f) pts.push_back({x, y, kGround + h, 20.0f, 10.0f});
}

struct Street {
  std::vector<LidarPoint> pts;
  size_t roof = 0, car = 0, pedestrian = 0, cone = 0, wall = 0, facade = 0, curb = 0, trunk = 0;
  size_t sheltered = 0, canopy = 0;
};

// Each element starts at the index recorded for it.
Street street() {
  Street s;
  for (int i = -30; i <= 30; ++i)  // the road, every 0.5 m
    for (int j = -30; j <= 30; ++j) s.pts.push_back({0.5f * i, 0.5f * j, kGround, 5.0f, 0.0f});
  s.roof = s.pts.size();  // the ego's own roof, within 1.6 m of the sensor
  add_block(s.pts, -0.8f, 0.8f, -0.8f, 0.8f, 1.5f, 1.7f);
  s.car = s.pts.size();
  add_block(s.pts, 5.0f, 9.5f, 5.0f, 6.9f, 0.45f, 1.45f);   // 4.5 x 1.9 m, 1.45 m tall
  s.pedestrian = s.pts.size();
  add_block(s.pts, -5.0f, -4.5f, 5.0f, 5.5f, 0.45f, 1.65f);
  s.cone = s.pts.size();
  add_block(s.pts, 0.0f, 0.3f, -6.0f, -5.7f, 0.45f, 0.65f);
  s.wall = s.pts.size();
  add_block(s.pts, -12.0f, 12.0f, -12.0f, -11.8f, 0.45f, 1.85f);  // 24 m long
  s.facade = s.pts.size();
  add_block(s.pts, 11.0f, 14.0f, 0.0f, 0.2f, 0.45f, 6.05f);     // 3 m wide, 6 m tall
  s.curb = s.pts.size();
  add_block(s.pts, -12.0f, -9.0f, 2.0f, 2.2f, 0.45f, 0.5f);     // 0.5 m: no object is that low
  s.trunk = s.pts.size();
  add_block(s.pts, -6.0f, -5.8f, -6.0f, -5.8f, 0.45f, 3.05f);   // a trunk under a canopy
  add_block(s.pts, -7.5f, -4.3f, -7.5f, -4.3f, 3.25f, 6.05f);
  s.sheltered = s.pts.size();  // a pedestrian under another canopy, 1.6 m below it
  add_block(s.pts, 8.0f, 8.5f, -8.0f, -7.5f, 0.45f, 1.65f);
  s.canopy = s.pts.size();
  add_block(s.pts, 6.5f, 10.0f, -9.5f, -6.0f, 3.25f, 6.05f);
  return s;
}

bool all_set(const std::vector<char>& f, size_t from, size_t to) {
  for (size_t k = from; k < to; ++k)
    if (!f[k]) return false;
  return true;
}
bool none_set(const std::vector<char>& f, size_t from, size_t to) {
  for (size_t k = from; k < to; ++k)
    if (f[k]) return false;
  return true;
}

TEST(Objectness, KeepsObjectsAndRejectsWallsFacadesCurbsAndTrees) {
  const Street s = street();
  const auto ground = model::ground_levels(s.pts, 1);
  const auto f = model::object_like_points(s.pts, ground);
  ASSERT_EQ(f.size(), s.pts.size());
  EXPECT_TRUE(none_set(f, 0, s.roof)) << "the road is no object";
  EXPECT_TRUE(none_set(f, s.roof, s.car)) << "the ego's roof is not an object of the street";
  EXPECT_TRUE(all_set(f, s.car, s.pedestrian)) << "car";
  EXPECT_TRUE(all_set(f, s.pedestrian, s.cone)) << "pedestrian";
  EXPECT_TRUE(all_set(f, s.cone, s.wall)) << "cone";
  EXPECT_TRUE(none_set(f, s.wall, s.facade)) << "a 24 m wall is longer than any object";
  EXPECT_TRUE(none_set(f, s.facade, s.curb)) << "a 6 m facade is taller than any object";
  EXPECT_TRUE(none_set(f, s.curb, s.trunk)) << "a curb is lower than any object";
  EXPECT_TRUE(none_set(f, s.trunk, s.sheltered)) << "a trunk reaches into its canopy";
  EXPECT_TRUE(all_set(f, s.sheltered, s.canopy)) << "free space parts a pedestrian from the canopy over it";
  EXPECT_TRUE(none_set(f, s.canopy, s.pts.size())) << "the canopy is not part of the pedestrian";
}

TEST(Objectness, EachBoundDecidesByItself) {
  const Street s = street();
  const auto ground = model::ground_levels(s.pts, 1);
  model::ObjectnessRule r;
  r.max_length = 30.0f;  // the 24 m wall now fits
  auto f = model::object_like_points(s.pts, ground, r);
  EXPECT_TRUE(all_set(f, s.wall, s.facade));
  EXPECT_TRUE(none_set(f, s.facade, s.curb));
  r = {};
  r.min_height = 0.4f;  // the curb now fits
  f = model::object_like_points(s.pts, ground, r);
  EXPECT_TRUE(all_set(f, s.curb, s.trunk));
  r = {};
  r.max_width = 1.0f;  // the car (1.9 m wide) no longer fits; the pedestrian still does
  f = model::object_like_points(s.pts, ground, r);
  EXPECT_TRUE(none_set(f, s.car, s.pedestrian));
  EXPECT_TRUE(all_set(f, s.pedestrian, s.cone));
}

TEST(Objectness, ClustersMeasureTheirExtentAlongTheirOwnAxis) {
  std::vector<LidarPoint> pts;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j) pts.push_back({0.5f * i, 0.5f * j, kGround, 5.0f, 0.0f});
  // A 4.5 m long car turned by 45 degrees: its extent is its length, not its BEV bounding box.
  for (float u = -2.25f; u <= 2.25f; u += 0.05f)
    for (float v = -0.9f; v <= 0.9f; v += 0.1f)
      for (float h = 0.5f; h <= 1.5f; h += 0.25f)
        pts.push_back({6.0f + 0.7071f * (u - v), 6.0f + 0.7071f * (u + v), kGround + h, 20.0f, 10.0f});
  const auto bc = model::bev_clusters(pts, model::ground_levels(pts, 1));
  ASSERT_EQ(bc.clusters.size(), 1u);
  const auto& c = bc.clusters[0];
  EXPECT_NEAR(c.length, 4.5, 0.6);
  EXPECT_NEAR(c.width, 1.8, 0.6);
  EXPECT_NEAR(c.top, 1.5, 0.01);
  EXPECT_NEAR(c.x, 6.0, 0.1);
  EXPECT_NEAR(c.y, 6.0, 0.1);
  EXPECT_TRUE(c.object_like);
  EXPECT_EQ(bc.of_point.front(), -1);  // the road belongs to no cluster
  EXPECT_EQ(bc.of_point.back(), 0);
}

TEST(Objectness, RefusesGroundLevelsOfAnotherScan) {
  std::vector<LidarPoint> pts{{1, 1, 0, 0, 0}, {2, 2, 0, 0, 0}};
  try {
    model::object_like_points(pts, std::vector<float>(1, 0.0f));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("1 ground levels for 2 points"), std::string::npos) << e.what();
  }
}

}  // namespace
