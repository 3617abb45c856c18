// Statistics of simulated scenes: every class present, points per scan, share of boxes
// under 5 points, lane-change corridors both blocked and free, labels and point counts.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "model/sim/sim_lidar.h"
#include "model/sim/simulator.h"
#include "sim_test_util.h"

namespace {

// A few scenes simulated once for all tests of this file.
const std::vector<model::SimFrame>& frames() {
  static const std::vector<model::SimFrame> all = [] {
    std::vector<model::SimFrame> out;
    for (int s = 0; s < 12; ++s)
      for (auto& f : model::simulate_scene(2024, s, 3)) out.push_back(std::move(f));
    return out;
  }();
  return all;
}

}  // namespace

TEST(SimStatistics, EveryClassOccurs) {
  std::array<int, model::kNumClasses> eligible{}, any{};
  for (const auto& f : frames())
    for (const auto& b : f.scene.boxes) {
      if (b.cls == model::ObjectClass::none) continue;
      ++any[model::class_index(b.cls)];
      eligible[model::class_index(b.cls)] += sim_test::eligible(b);
    }
  for (int c = 0; c < model::kNumClasses; ++c) {
    EXPECT_GT(eligible[c], 0) << model::kClassNames[c] << " never eligible";
    EXPECT_GT(any[c], 0) << model::kClassNames[c] << " never simulated";
  }
  // Cars and pedestrians dominate, as in nuScenes.
  EXPECT_GT(any[model::class_index(model::ObjectClass::car)], any[model::class_index(model::ObjectClass::bus)] * 5);
  EXPECT_GT(any[model::class_index(model::ObjectClass::pedestrian)], any[model::class_index(model::ObjectClass::trailer)]);
}

TEST(SimStatistics, PointsPerScan) {
  for (const auto& f : frames()) {
    EXPECT_GE(f.scene.points.size(), 28000u) << f.scene.sample_token;
    EXPECT_LE(f.scene.points.size(), 38000u) << f.scene.sample_token;
    for (const auto& p : f.scene.points) {
      const double r = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
      ASSERT_LE(r, 70.2);
      ASSERT_GE(p.ring, 0.f);
      ASSERT_LE(p.ring, 31.f);
      ASSERT_GE(p.intensity, 0.f);
      ASSERT_LE(p.intensity, 255.f);
    }
  }
}

TEST(SimStatistics, ShareOfBoxesUnderFivePoints) {
  int n = 0, low = 0;
  for (const auto& f : frames())
    for (const auto& b : f.scene.boxes) ++n, low += b.num_lidar_pts < 5;
  ASSERT_GT(n, 500);
  const double share = static_cast<double>(low) / n;
  // Far and hidden objects are annotated with few points, as in nuScenes (55 of the 69 boxes
  // of the real scene-0061 keyframe hold fewer than 5), but most boxes stay usable by the QA.
  EXPECT_GE(share, 0.05);
  EXPECT_LE(share, 0.50);
}

TEST(SimStatistics, LaneCorridorsBlockedAndFree) {
  // docs/qa_rules.md section 5 corridors in the sensor frame.
  const double corr[3][4] = {{-1.75, 1.75, 0, 20}, {-5.25, -1.75, -10, 15}, {1.75, 5.25, -10, 15}};
  const char* names[3] = {"straight", "left", "right"};
  for (int m = 0; m < 3; ++m) {
    int blocked = 0, n = 0;
    for (const auto& f : frames()) {
      bool hit = false;
      for (const auto& b : f.scene.boxes)
        hit = hit || (sim_test::eligible(b) && sim_test::footprint_hits_rect(b, corr[m][0], corr[m][1], corr[m][2], corr[m][3]));
      blocked += hit, ++n;
    }
    const double share = static_cast<double>(blocked) / n;
    EXPECT_GE(share, 0.15) << names[m] << " corridor is almost never blocked";
    EXPECT_LE(share, 0.85) << names[m] << " corridor is almost never free";
  }
}

TEST(SimStatistics, PointCountsMatchARecount) {
  // What check_qa.py --recount does: points inside each box's footprint and z range.
  for (const auto& f : frames()) {
    for (const auto& b : f.scene.boxes) {
      int n = 0;
      for (const auto& p : f.scene.points) n += sim_test::point_in_box(b, p.x, p.y, p.z);
      ASSERT_EQ(n, b.num_lidar_pts) << b.category << " " << b.token;
    }
  }
}

TEST(SimStatistics, PerPointLabels) {
  const auto& names = model::lidarseg_category_names();
  ASSERT_EQ(names.size(), 32u);
  EXPECT_EQ(names[17], "vehicle.car");
  EXPECT_EQ(names[24], "flat.driveable_surface");
  std::array<int, 32> seen{};
  for (const auto& f : frames()) {
    ASSERT_EQ(f.labels.size(), f.scene.points.size());
    for (unsigned char l : f.labels) {
      ASSERT_LT(l, 32);
      ++seen[l];
    }
    // A point inside a box carries that box's category.
    for (const auto& b : f.scene.boxes) {
      int idx = -1;
      for (size_t i = 0; i < names.size(); ++i)
        if (names[i] == b.category) idx = static_cast<int>(i);
      ASSERT_GE(idx, 0) << b.category;
      for (size_t i = 0; i < f.scene.points.size(); ++i) {
        const auto& p = f.scene.points[i];
        if (sim_test::point_in_box(b, p.x, p.y, p.z)) {
          ASSERT_EQ(f.labels[i], idx) << b.category;
        }
      }
    }
  }
  for (int l : {2, 9, 12, 13, 14, 16, 17, 18, 21, 22, 23, 24, 25, 26, 28, 30, 31}) EXPECT_GT(seen[l], 0) << names[l];
  // Ground is most of a scan; spurious returns (noise that is no placeholder) are rare, and
  // every no-return placeholder is labelled noise.
  EXPECT_GT(seen[24], seen[17]);
  int spurious = 0;
  for (const auto& f : frames())
    for (size_t i = 0; i < f.labels.size(); ++i) {
      const bool placeholder = model::is_no_return_point(f.scene.points[i]);
      if (placeholder) {
        ASSERT_EQ(f.labels[i], 0);
      }
      spurious += f.labels[i] == 0 && !placeholder;
    }
  EXPECT_LT(spurious * 500, seen[24]);
}

TEST(SimStatistics, CrowdsAndNearEqualDistances) {
  // What the QA filters exist for: eligible objects within 2 m of each other (crowding) and
  // pairs of candidates whose distances from a reference differ by less than 2 m (ambiguity).
  int crowded = 0, ambiguous = 0;
  for (const auto& f : frames()) {
    std::vector<const model::Box*> e;
    for (const auto& b : f.scene.boxes)
      if (sim_test::eligible(b)) e.push_back(&b);
    for (size_t i = 0; i < e.size(); ++i)
      for (size_t j = i + 1; j < e.size(); ++j) {
        const double dij = std::hypot(e[i]->x - e[j]->x, e[i]->y - e[j]->y);
        crowded += dij < 2.0;
        const double di = std::hypot(e[i]->x, e[i]->y), dj = std::hypot(e[j]->x, e[j]->y);
        ambiguous += std::fabs(di - dj) < 2.0 && di >= 3 && di <= 20;
      }
  }
  EXPECT_GT(crowded, 20);
  EXPECT_GT(ambiguous, 20);
}

TEST(SimStatistics, OcclusionAndBlockedLinesOfSight) {
  // Objects partly hidden (visibility token 1-2) that are still eligible, and eligible
  // objects lying across the segment between two others 3-20 m apart (the clearance rule).
  int partly_hidden = 0, blocked_segments = 0;
  for (const auto& f : frames()) {
    std::vector<const model::Box*> e;
    for (size_t j = 0; j < f.scene.boxes.size(); ++j) {
      const auto& b = f.scene.boxes[j];
      if (!sim_test::eligible(b)) continue;
      e.push_back(&b);
      partly_hidden += f.visibility[j] <= 2;
    }
    for (const auto* r : e)
      for (const auto* t : e) {
        const double d = std::hypot(t->x - r->x, t->y - r->y);
        if (r == t || d < 3 || d > 20) continue;
        for (const auto* o : e) {
          if (o == r || o == t) continue;
          // Sample the segment: any sample inside o's footprint blocks it.
          bool hit = false;
          for (int k = 1; k < 40 && !hit; ++k) {
            const double a = k / 40.0;
            hit = sim_test::point_in_box(*o, r->x + a * (t->x - r->x), r->y + a * (t->y - r->y), o->z);
          }
          if (hit) {
            ++blocked_segments;
            break;
          }
        }
      }
  }
  EXPECT_GT(partly_hidden, 30);
  EXPECT_GT(blocked_segments, 30);
}
