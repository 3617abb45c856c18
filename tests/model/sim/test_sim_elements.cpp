// Every kind of world element is seen by the ray caster with its lidarseg label: each is
// built alone in front of the sensor and scanned; porous and glass surfaces let rays through.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "model/sim/sim_build.h"
#include "model/sim/sim_lidar.h"
#include "model/sim/simulator.h"

namespace {

using model::SimSolid;
using model::SimWorld;

constexpr double kH = 1.84;  // sensor height over the ground

// The world's statics as sensor-frame solids (road frame = sensor frame here, z shifted).
std::vector<SimSolid> to_sensor(const SimWorld& w) {
  std::vector<SimSolid> out = w.statics;
  for (auto& s : out) s.z0 -= kH, s.z1 -= kH;
  return out;
}

void flat_ground(double, double, unsigned char& label, float& reflect, float& lift) {
  label = 24, reflect = 7, lift = 0;
}

model::SimScan scan(const std::vector<SimSolid>& solids, bool effects = false) {
  model::LidarSpec spec;
  spec.sensor_height = kH;
  spec.ego_body = effects, spec.no_return_points = effects;
  return model::cast_lidar_scan(spec, solids, {}, flat_ground, 7);
}

// Points with `label` within `radius` (BEV) of (x, y).
int count_near(const model::SimScan& s, unsigned char label, double x, double y, double radius) {
  int n = 0;
  for (size_t i = 0; i < s.points.size(); ++i)
    n += s.labels[i] == label && std::hypot(s.points[i].x - x, s.points[i].y - y) < radius;
  return n;
}

struct Element {
  const char* name;
  unsigned char label;
  std::function<void(SimWorld&, model::SimRng&)> build;
};

TEST(SimElements, EachKindIsHitWithItsLabel) {
  const std::vector<Element> elements = {
      {"tree", 30, [](SimWorld& w, model::SimRng& r) { model::add_tree(w, r, 0, 8); }},
      {"bush", 30, [](SimWorld& w, model::SimRng& r) { model::add_bush(w, r, 0, 6); }},
      {"hedge", 30, [](SimWorld& w, model::SimRng& r) { model::add_hedge(w, r, -3, 3, 6, 0.4); }},
      {"fence", 28, [](SimWorld& w, model::SimRng& r) { model::add_fence(w, r, -4, 4, 6); }},
      {"bench", 28, [](SimWorld& w, model::SimRng& r) { model::add_bench(w, r, 0, 5, 1); }},
      {"bicycle rack", 13, [](SimWorld& w, model::SimRng& r) { model::add_bike_rack(w, r, -1, 5); }},
  };
  for (const auto& e : elements) {
    SimWorld w;
    model::SimRng rng(11);
    e.build(w, rng);
    ASSERT_FALSE(w.statics.empty()) << e.name;
    for (const auto& s : w.statics) EXPECT_EQ(s.label, e.label) << e.name;
    const auto sc = scan(to_sensor(w));
    EXPECT_GE(count_near(sc, e.label, 0, 6, 5), 8) << e.name << " got too few returns";
  }
}

TEST(SimElements, StreetBuildsHoldEveryNewKind) {
  // A whole world: its statics include facades, slabs, porous foliage and fences, racks.
  bool facade = false, slab = false, porous = false, rack = false;
  for (int i = 0; i < 6; ++i) {
    const SimWorld w = model::build_sim_world(5, i, 2);
    for (const auto& s : w.statics) {
      facade |= s.surface == model::SimSurface::facade;
      slab |= s.walkable && (s.label == 26 || s.label == 25);
      porous |= s.porosity > 0;
      rack |= s.label == 13;
    }
  }
  EXPECT_TRUE(facade);
  EXPECT_TRUE(slab);
  EXPECT_TRUE(porous);
  EXPECT_TRUE(rack);
}

TEST(SimElements, FoliageAndFencesLetRaysThrough) {
  // A wall 12 m ahead behind a fence at 6 m: the wall still gets returns through the mesh.
  SimWorld w;
  model::SimRng rng(3);
  model::add_fence(w, rng, -4, 4, 6);
  w.statics.push_back(model::sim_box(0, 12, 0, 6, 0.2, 0, 3, 28, 30));
  const auto sc = scan(to_sensor(w));
  int behind = 0;
  for (const auto& p : sc.points) behind += std::fabs(p.x) < 3 && p.y > 11.5 && p.y < 12.1 && p.z < 1.2 - kH + 1.0;
  EXPECT_GT(behind, 20);
}

TEST(SimElements, GlassGivesFewerReturnsThanAWall) {
  auto returns = [](bool glass) {
    SimSolid s = model::sim_box(0, 10, 0, 8, 0.3, 0, 12, 28, 30);
    if (glass) s.surface = model::SimSurface::facade, s.cell_u = 3, s.cell_z = 3.2f;
    SimWorld w;
    w.statics.push_back(s);
    return count_near(scan(to_sensor(w)), 28, 0, 10, 9);
  };
  const int wall = returns(false), facade = returns(true);
  EXPECT_GT(facade, 0);
  EXPECT_LT(facade, 0.85 * wall);
}

TEST(SimElements, RaisedSidewalkIsHitAtKerbHeight) {
  SimWorld w;
  model::SimSpan span;
  w.road.junction = false;
  model::build_walk_slabs(w, span);
  const auto sc = scan(to_sensor(w));
  int walk = 0, top = 0;
  for (size_t i = 0; i < sc.points.size(); ++i) {
    if (sc.labels[i] != 26) continue;
    ++walk;
    EXPECT_GE(sc.points[i].z, -kH - 0.08);  // the curb face
    EXPECT_LE(sc.points[i].z, model::kSimKerb - kH + 0.08);
    top += std::fabs(sc.points[i].z - (model::kSimKerb - kH)) < 0.07;
  }
  EXPECT_GT(walk, 100);
  EXPECT_GT(top, walk / 2);  // mostly the walking surface, 0.14 m above the road
}

TEST(SimElements, EgoRoofAndNoReturnPoints) {
  // Nothing around but the ground: the low beams see the roof (vehicle.ego), the upper beams
  // see nothing and are written as placeholders, and every ring has all its azimuth steps.
  const auto sc = scan({}, true);
  const model::LidarSpec spec;
  ASSERT_EQ(sc.points.size(), size_t(spec.beams * spec.azimuth_steps));
  int ego = 0, placeholder = 0;
  std::vector<int> per_ring(spec.beams, 0);
  for (size_t i = 0; i < sc.points.size(); ++i) {
    ++per_ring[static_cast<int>(sc.points[i].ring)];
    if (sc.labels[i] == 31) {
      ++ego;
      EXPECT_LT(std::hypot(sc.points[i].x, sc.points[i].y), 1.6);
    }
    if (model::is_no_return_point(sc.points[i])) {
      ++placeholder;
      EXPECT_EQ(sc.labels[i], 0);
    }
  }
  for (int n : per_ring) EXPECT_EQ(n, spec.azimuth_steps);
  EXPECT_GT(ego, 1000);
  EXPECT_GT(placeholder, 10 * spec.azimuth_steps);  // the 11 beams at or above the horizon at least
}

TEST(SimElements, BarriersAndConesAreAnnotatedMovableObjects) {
  std::set<std::string> cats;
  for (int s = 0; s < 8; ++s)
    for (const auto& f : model::simulate_scene(9, s, 1))
      for (const auto& b : f.scene.boxes) {
        cats.insert(b.category);
        if (b.category == "movable_object.barrier" || b.category == "movable_object.trafficcone") {
          EXPECT_EQ(b.cls, model::ObjectClass::none);  // the QA ignores them
        }
      }
  EXPECT_TRUE(cats.count("movable_object.barrier"));
  EXPECT_TRUE(cats.count("movable_object.trafficcone"));
}

// The barriers are calibrated on the real keyframe, whose row of concrete jersey barriers
// returns as dark as a car (median intensity 11; the world before had bright plastic ones only,
// median 61): most barrier rows are now concrete, so their points are about as dark as cars'.
TEST(SimElements, MostBarrierPointsAreAsDarkAsCars) {
  std::vector<float> barrier, car;
  for (int s = 0; s < 48; ++s)
    for (const auto& f : model::simulate_scene(9, s, 1))
      for (size_t i = 0; i < f.labels.size(); ++i) {
        if (f.labels[i] == 9) barrier.push_back(f.scene.points[i].intensity);
        if (f.labels[i] == 17) car.push_back(f.scene.points[i].intensity);
      }
  ASSERT_GT(barrier.size(), 500u);
  ASSERT_GT(car.size(), 500u);
  auto median = [](std::vector<float> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  EXPECT_LT(median(barrier), 2.0f * median(car));
  EXPECT_LT(median(barrier), 35.0f);
}

}  // namespace
