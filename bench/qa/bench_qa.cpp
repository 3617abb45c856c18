// Keyframes per second of the SpatialLiDAR-QA rules on one core, excluding I/O: street-like
// scenes of 70 boxes built in memory (4 lanes of traffic both ways, parked rows on both
// kerbs, pedestrian groups and cyclists on the sidewalks), then every rule and record of a
// keyframe.
// Goal: >= 20,000 keyframes/s per core. Run: bench_qa --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "model/qa/pair_rule.h"
#include "model/qa/rng.h"
#include "model/qa/sampling.h"

namespace {

using model::Box;
using model::ObjectClass;

Box make(int i, ObjectClass c, double x, double y, double l, double w, double yaw, int pts) {
  Box b;
  b.cls = c;
  b.x = x;
  b.y = y;
  b.l = l;
  b.w = w;
  b.yaw = yaw;
  b.h = 1.6;
  b.num_lidar_pts = pts;
  b.token = "ann" + std::to_string(i);
  return b;
}

model::Scene street(uint64_t seed, int n_boxes = 70) {
  model::QaRng rng(seed);
  auto u = [&](double a, double b) { return a + (b - a) * rng.unit(); };
  model::Scene s;
  s.dataset = "sim";
  s.sample_token = "kf" + std::to_string(seed);
  s.split = seed % 5 ? "train" : "val";
  s.lidar_path = "samples/LIDAR_TOP/" + s.sample_token + ".pcd.bin";
  int i = 0;
  // Shares as in the simulator's output (sim --scenes 50 --frames 10 --seed 1: about 28% of the
  // boxes under 5 points, 5-6% of categories the QA ignores): occluded boxes get 0-4 points,
  // the others fewer the farther they are; some kerb objects are barriers/cones (none).
  auto pts = [&](double x, double y) {
    const double r = std::hypot(x, y);
    return rng.uniform(100) < 28 ? static_cast<int>(rng.uniform(5)) : 5 + static_cast<int>(3000 / (1 + r));
  };
  auto add = [&](ObjectClass c, double x, double y, double l, double w, double yaw) {
    if (rng.uniform(100) < 6) c = ObjectClass::none;
    s.boxes.push_back(make(i++, c, x, y, l, w, yaw, pts(x, y)));
  };
  // Moving traffic: 4 lanes (2 each way), gaps of 8-25 m.
  for (int lane = -2; lane < 2 && i < n_boxes; ++lane) {
    const double x = (lane + 0.5) * 3.5;
    for (double y = u(-55, -45); y < 55 && i < n_boxes * 0.45; y += u(8, 25)) {
      const int k = static_cast<int>(rng.uniform(10));
      const ObjectClass c = k < 7 ? ObjectClass::car : k < 8 ? ObjectClass::truck : k < 9 ? ObjectClass::bus
                                                                                          : ObjectClass::motorcycle;
      const double l = c == ObjectClass::bus ? 11 : c == ObjectClass::truck ? 7 : c == ObjectClass::car ? 4.5 : 2;
      add(c, x + u(-0.3, 0.3), y, l, c == ObjectClass::motorcycle ? 0.8 : 2.0, (lane < 0 ? -1 : 1) * M_PI / 2);
    }
  }
  // Parked rows on both kerbs.
  for (int side = -1; side <= 1 && i < n_boxes * 0.75; side += 2)
    for (double y = u(-50, -40); y < 50 && i < n_boxes * 0.75; y += u(5, 7))
      add(ObjectClass::car, side * 8.75, y, 4.5, 1.9, M_PI / 2 + u(-0.05, 0.05));
  // Pedestrian groups and cyclists on the sidewalks.
  while (i < n_boxes) {
    const double gx = (rng.uniform(2) ? 1 : -1) * u(11, 14), gy = u(-50, 50);
    const int g = 1 + static_cast<int>(rng.uniform(4));
    for (int k = 0; k < g && i < n_boxes; ++k)
      add(rng.uniform(6) ? ObjectClass::pedestrian : ObjectClass::bicycle, gx + u(-1.5, 1.5), gy + u(-1.5, 1.5), 0.7,
          0.7, u(-3, 3));
  }
  return s;
}

const std::vector<model::Scene>& scenes() {
  static const std::vector<model::Scene> pool = [] {
    std::vector<model::Scene> v;
    for (uint64_t k = 0; k < 256; ++k) v.push_back(street(k + 1));
    return v;
  }();
  return pool;
}

double eligible_per_kf() {
  double n = 0;
  for (const auto& s : scenes()) n += model::eligible_objects(s).size();
  return n / scenes().size();
}

// Every rule and record of one keyframe: what `spatiallidar qa` does per keyframe.
void BM_qa_keyframe(benchmark::State& state) {
  const auto& pool = scenes();
  model::QaOptions opt;
  size_t k = 0, records = 0;
  for (auto _ : state) {
    const model::Scene& s = pool[k++ % pool.size()];
    model::KeyframeQa q = model::sample_keyframe(s, opt);
    auto m = model::draw_maneuvers(s, opt);
    records += q.records.size() + m.size();
    benchmark::DoNotOptimize(q);
  }
  state.SetItemsProcessed(state.iterations());  // items = keyframes
  state.counters["records_per_kf"] = static_cast<double>(records) / state.iterations();
  state.counters["boxes_per_kf"] = 70;
  state.counters["eligible_per_kf"] = eligible_per_kf();
}
BENCHMARK(BM_qa_keyframe);

// The pair table alone (section 4 for every (r, D)), the dominant cost.
void BM_qa_pair_table(benchmark::State& state) {
  const auto& pool = scenes();
  size_t k = 0;
  for (auto _ : state) {
    model::EligibleSet e = model::eligible_objects(pool[k++ % pool.size()]);
    model::PairTable t = model::build_pair_table(e);
    benchmark::DoNotOptimize(t);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_qa_pair_table);

}  // namespace

BENCHMARK_MAIN();
