// Training-time point augmentation changes points only: the scene, its boxes and the
// questions (inputs, targets, grounding boxes) a training step builds from it are those of
// the original scan; the same seed gives the same points.
#include "model/net/augment.h"

#include <gtest/gtest.h>

#include "model/net/examples.h"
#include "model/net/tokenizer.h"
#include "synthetic.h"

namespace {

using model::PointAugment;

bool same_points(const std::vector<model::LidarPoint>& a, const std::vector<model::LidarPoint>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].z != b[i].z || a[i].intensity != b[i].intensity ||
        a[i].ring != b[i].ring)
      return false;
  return true;
}

std::vector<model::LidarPoint> ringed(const model::Scene& s) {
  std::vector<model::LidarPoint> pts = s.points;
  for (size_t i = 0; i < pts.size(); ++i) pts[i].ring = static_cast<float>(i % 32);
  return pts;
}

TEST(Augment, ChangesPointsOnlyAndTheQuestionsStayTheOriginals) {
  auto set = model::testing::make_synthetic_set(2, 2, 5);
  model::Scene& scene = set.scenes[0];
  scene.points = ringed(scene);
  const model::Tokenizer tok;
  std::vector<model::QuestionExample> before;
  for (const auto& r : set.records)
    if (r.sample_token == scene.sample_token) before.push_back(make_example(r, &scene, tok, model::Variant::prl));
  ASSERT_FALSE(before.empty());
  const auto original_points = scene.points;
  const auto original_boxes = scene.boxes;

  const PointAugment aug = model::parse_point_augment("on");
  const auto seen = model::training_points(scene, aug, 42, 7);
  EXPECT_FALSE(same_points(seen, original_points));
  EXPECT_LT(seen.size(), original_points.size());  // ray dropout
  EXPECT_GT(seen.size(), original_points.size() / 2);

  // The scene is untouched, and so is every question built from it.
  EXPECT_TRUE(same_points(scene.points, original_points));
  ASSERT_EQ(scene.boxes.size(), original_boxes.size());
  for (size_t i = 0; i < scene.boxes.size(); ++i) {
    EXPECT_EQ(scene.boxes[i].token, original_boxes[i].token);
    EXPECT_EQ(scene.boxes[i].x, original_boxes[i].x);
    EXPECT_EQ(scene.boxes[i].num_lidar_pts, original_boxes[i].num_lidar_pts);
  }
  size_t k = 0;
  for (const auto& r : set.records) {
    if (r.sample_token != scene.sample_token) continue;
    const auto ex = make_example(r, &scene, tok, model::Variant::prl);
    EXPECT_EQ(ex.input, before[k].input);
    EXPECT_EQ(ex.target, before[k].target);
    EXPECT_EQ(ex.gt_xy, before[k].gt_xy);
    EXPECT_EQ(ex.box.token, before[k].box.token);
    EXPECT_EQ(ex.box.x, before[k].box.x);
    EXPECT_EQ(ex.box.yaw, before[k].box.yaw);
    ++k;
  }
}

TEST(Augment, DeterministicPerSeedAndOffMeansTheScan) {
  auto set = model::testing::make_synthetic_set(1, 1, 3);
  model::Scene& scene = set.scenes[0];
  scene.points = ringed(scene);
  const PointAugment on = model::parse_point_augment("dropout=0.2,jitter=0.05,scale=0.5:0.5,offset=0,thin=1:4");
  EXPECT_TRUE(same_points(model::training_points(scene, on, 1, 3), model::training_points(scene, on, 1, 3)));
  EXPECT_FALSE(same_points(model::training_points(scene, on, 1, 3), model::training_points(scene, on, 1, 4)));
  const auto pts = model::augment_points(scene.points, on, 99);
  for (const auto& p : pts) EXPECT_TRUE(p.intensity == 30.0f || p.intensity == 5.0f) << p.intensity;  // 60, 10 halved
  std::vector<int> rings(32, 0);
  for (const auto& p : pts) ++rings[static_cast<int>(p.ring)];
  int lost = 0;
  for (int n : rings) lost += n == 0;
  EXPECT_GE(lost, 1);  // thin=1: always some whole beams gone
  EXPECT_TRUE(same_points(model::training_points(scene, PointAugment{}, 1, 3), scene.points));
}

TEST(Augment, BadSpecNamesTheField) {
  try {
    model::parse_point_augment("dropout=2");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dropout"), std::string::npos);
  }
  EXPECT_THROW(model::parse_point_augment("jitter=abc"), std::invalid_argument);
  EXPECT_THROW(model::parse_point_augment("mirror=1"), std::invalid_argument);
  EXPECT_THROW(model::parse_point_augment("scale=1.2:0.8"), std::invalid_argument);
}

}  // namespace
