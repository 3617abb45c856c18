// Training-time point augmentation changes points only: the scene, its boxes and the
// questions (inputs, targets, grounding boxes) a training step builds from it are those of
// the original scan; the same seed gives the same points.
#include "model/net/augment.h"

#include <gtest/gtest.h>

#include <cmath>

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

// Encoder pretraining drops points with their labels: `kept` names, for every output point,
// the input point it came from, so labels_of_kept gives each kept point its own label.
TEST(Augment, KeptIndicesNameTheSourcePointSoLabelsFollowTheDrop) {
  auto set = model::testing::make_synthetic_set(1, 1, 3);
  model::Scene& scene = set.scenes[0];
  scene.points = ringed(scene);
  for (size_t i = 0; i < scene.points.size(); ++i) scene.points[i].z = static_cast<float>(i) * 1e-3f;  // each unique
  std::vector<unsigned char> labels(scene.points.size());
  for (size_t i = 0; i < labels.size(); ++i) labels[i] = static_cast<unsigned char>(i % 7);
  const PointAugment drop = model::parse_point_augment("dropout=0.3,jitter=0,scale=1:1,offset=0,thin=1:3");
  std::vector<uint32_t> kept;
  const auto pts = model::training_points(scene, drop, 5, 2, &kept);
  ASSERT_EQ(kept.size(), pts.size());
  ASSERT_LT(pts.size(), scene.points.size() * 9 / 10);  // a third dropped, and some beams
  for (size_t k = 0; k < pts.size(); ++k) {
    ASSERT_LT(kept[k], scene.points.size());
    if (k) {
      EXPECT_LT(kept[k - 1], kept[k]);  // order kept
    }
    EXPECT_EQ(pts[k].z, scene.points[kept[k]].z);
    EXPECT_EQ(pts[k].ring, scene.points[kept[k]].ring);
  }
  const auto l = model::labels_of_kept(labels, kept);
  ASSERT_EQ(l.size(), pts.size());
  for (size_t k = 0; k < l.size(); ++k) EXPECT_EQ(l[k], kept[k] % 7);
  model::training_points(scene, PointAugment{}, 5, 2, &kept);  // off: every point, in order
  ASSERT_EQ(kept.size(), scene.points.size());
  for (size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(kept[i], i);
  EXPECT_THROW(model::labels_of_kept(std::vector<unsigned char>(3), {0, 5}), std::out_of_range);
}

// What a pretraining step trains on: after dropout, lost beams and a turn, every point still
// carries its own label (here the label is the point's ring, which none of them changes).
TEST(Augment, PretrainingPointsKeepEachPointsLabelThroughDropAndTurn) {
  auto set = model::testing::make_synthetic_set(1, 1, 3);
  model::Scene& scene = set.scenes[0];
  scene.points = ringed(scene);
  std::vector<unsigned char> labels;
  for (const auto& p : scene.points) labels.push_back(static_cast<unsigned char>(p.ring));
  const PointAugment drop = model::parse_point_augment("dropout=0.4,thin=1:5");
  for (int64_t step : {0, 1, 7}) {
    const auto seen = model::pretraining_points(scene, labels, drop, /*turn=*/true, 3, step);
    ASSERT_EQ(seen.labels.size(), seen.points.size());
    ASSERT_LT(seen.points.size(), scene.points.size());
    for (size_t k = 0; k < seen.points.size(); ++k) ASSERT_EQ(seen.labels[k], seen.points[k].ring) << k;
  }
  const auto plain = model::pretraining_points(scene, labels, PointAugment{}, false, 3, 0);
  EXPECT_TRUE(same_points(plain.points, scene.points));
  EXPECT_EQ(plain.labels, labels);
  labels.pop_back();
  EXPECT_THROW(model::pretraining_points(scene, labels, drop, false, 3, 0), std::invalid_argument);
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


// The pretraining turn (per-point labels only): a quarter turn maps +x to +y, the mirror flips
// y first, and count, order, z, intensity and ring are kept, so label k still names point k.
TEST(Turn, RotatesAboutZAndKeepsEverythingButXY) {
  std::vector<model::LidarPoint> pts{{2.f, 0.f, -1.5f, 40.f, 3.f}, {0.f, 3.f, 0.5f, 200.f, 17.f}, {1.f, 1.f, 2.f, 0.f, 31.f}};
  const auto quarter = model::turn_points(pts, M_PI / 2, false);
  ASSERT_EQ(quarter.size(), pts.size());
  EXPECT_NEAR(quarter[0].x, 0.f, 1e-6);
  EXPECT_NEAR(quarter[0].y, 2.f, 1e-6);
  EXPECT_NEAR(quarter[1].x, -3.f, 1e-6);
  EXPECT_NEAR(quarter[1].y, 0.f, 1e-6);
  const auto mirrored = model::turn_points(pts, 0.0, true);
  EXPECT_FLOAT_EQ(mirrored[1].y, -3.f);
  EXPECT_FLOAT_EQ(mirrored[2].x, 1.f);
  for (size_t i = 0; i < pts.size(); ++i) {
    for (const auto* out : {&quarter, &mirrored}) {
      EXPECT_EQ((*out)[i].z, pts[i].z);
      EXPECT_EQ((*out)[i].intensity, pts[i].intensity);
      EXPECT_EQ((*out)[i].ring, pts[i].ring);
      EXPECT_NEAR(std::hypot((*out)[i].x, (*out)[i].y), std::hypot(pts[i].x, pts[i].y), 1e-5);  // range kept
    }
  }
}

TEST(Turn, EachStepDrawsItsOwnTurnTheSameForTheSameSeed) {
  int mirrored = 0;
  double lo = 10, hi = -10;
  for (int64_t step = 0; step < 400; ++step) {
    const auto t = model::scan_turn(7, step), again = model::scan_turn(7, step);
    EXPECT_EQ(t.yaw, again.yaw);
    EXPECT_EQ(t.mirror, again.mirror);
    ASSERT_GE(t.yaw, 0.0);
    ASSERT_LT(t.yaw, 2 * M_PI);
    lo = std::min(lo, t.yaw), hi = std::max(hi, t.yaw);
    mirrored += t.mirror;
  }
  EXPECT_LT(lo, 0.2);  // the draws cover the circle
  EXPECT_GT(hi, 2 * M_PI - 0.2);
  EXPECT_GT(mirrored, 140);
  EXPECT_LT(mirrored, 260);
  EXPECT_NE(model::scan_turn(7, 3).yaw, model::scan_turn(8, 3).yaw);
}

}  // namespace
