// Hand-built scenes for the network tests: a flat ground ring plus boxes of three classes
// with points on their surfaces, and QA records about them (object identification and
// localization), all deterministic for a seed. Keeps the net tests independent of the simulator.
#pragma once

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "model/classes.h"
#include "model/qa_record.h"
#include "model/scene.h"

namespace model::testing {

inline std::string fmt_bin(double v) {
  double q = std::round(v / 0.25) * 0.25;
  if (q == 0) q = 0;
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", q);
  return b;
}

struct SyntheticSet {
  std::vector<Scene> scenes;
  std::vector<QaRecord> records;
};

// Points on the visible faces of a box (dense enough for ~0.6 m voxels).
inline void add_box_points(Scene& s, const Box& b, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  const int n = static_cast<int>(40 + 25 * b.l * b.h);
  const float c = static_cast<float>(std::cos(b.yaw)), sn = static_cast<float>(std::sin(b.yaw));
  for (int k = 0; k < n; ++k) {
    float lx = u(rng) * static_cast<float>(b.l), ly = u(rng) * static_cast<float>(b.w);
    // Snap to a side face so the box looks like a surface scan.
    if (k % 2) lx = (lx > 0 ? 0.5f : -0.5f) * static_cast<float>(b.l);
    else ly = (ly > 0 ? 0.5f : -0.5f) * static_cast<float>(b.w);
    float z = static_cast<float>(b.z) + u(rng) * static_cast<float>(b.h);
    s.points.push_back({static_cast<float>(b.x) + c * lx - sn * ly, static_cast<float>(b.y) + sn * lx + c * ly, z, 60.0f, 0});
  }
}

// The id, dataset, split, scan and task of the n-th record of scene `s`.
inline QaRecord synthetic_record(const Scene& s, Task task, int n) {
  QaRecord r;
  r.id = s.sample_token + "/" + task_name(task) + "/" + std::to_string(n);
  r.dataset = "sim";
  r.split = s.split;
  r.sample_token = s.sample_token;
  r.task = task;
  return r;
}

// `n_scenes` scenes, the first `n_train` in split "train", the rest "val".
inline SyntheticSet make_synthetic_set(int n_scenes, int n_train, unsigned seed) {
  SyntheticSet set;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-22.0, 22.0), yaw(-3.14, 3.14), ang(0, 6.2832), rad(3.0, 30.0);
  const ObjectClass classes[3] = {ObjectClass::car, ObjectClass::pedestrian, ObjectClass::bus};
  const double dims[3][3] = {{4.5, 1.9, 1.6}, {0.7, 0.7, 1.75}, {11.0, 2.9, 3.2}};
  for (int i = 0; i < n_scenes; ++i) {
    Scene s;
    s.dataset = "sim";
    s.sample_token = "syn" + std::to_string(i);
    s.scene_name = "syn-scene-" + std::to_string(i);
    s.split = i < n_train ? "train" : "val";
    for (int g = 0; g < 900; ++g) {  // ground ring
      double a = ang(rng), r = rad(rng);
      s.points.push_back({static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)), -1.8f, 10.0f, 0});
    }
    const int n_obj = 4 + static_cast<int>(rng() % 4);
    for (int k = 0; k < n_obj; ++k) {
      Box b;
      for (int attempt = 0; attempt < 50; ++attempt) {
        b.x = pos(rng);
        b.y = pos(rng);
        bool ok = std::hypot(b.x, b.y) > 4.0;
        for (const auto& o : s.boxes) ok = ok && std::hypot(o.x - b.x, o.y - b.y) > 8.0;
        if (ok) break;
      }
      const int c = static_cast<int>(rng() % 3);
      b.cls = classes[c];
      b.category = std::string(class_name(b.cls));
      b.l = dims[c][0];
      b.w = dims[c][1];
      b.h = dims[c][2];
      b.z = -1.8 + b.h / 2;
      b.yaw = yaw(rng);
      b.num_lidar_pts = 50;
      b.token = s.sample_token + "_box" + std::to_string(k);
      b.instance_token = b.token;
      s.boxes.push_back(b);
      add_box_points(s, b, rng);
    }
    int nrec = 0;
    for (const auto& b : s.boxes) {  // object identification for every box
      QaRecord r = synthetic_record(s, Task::object_identification, nrec++);
      r.question = "What object is at (" + fmt_bin(b.x) + ", " + fmt_bin(b.y) + ")?";
      r.answer = std::string(class_name(b.cls));
      r.target = QaObject{r.answer, {b.x, b.y}, b.token};
      r.query_xy = std::array<double, 2>{b.x, b.y};
      set.records.push_back(r);
    }
    for (ObjectClass cls : classes) {  // localization: closest instance of each present class
      const Box* best = nullptr;
      for (const auto& b : s.boxes)
        if (b.cls == cls && (!best || std::hypot(b.x, b.y) < std::hypot(best->x, best->y))) best = &b;
      if (!best) continue;
      QaRecord r = synthetic_record(s, Task::localization, nrec++);
      r.question = "Where is the closest " + std::string(class_name(cls)) + " to the ego vehicle?";
      r.answer = "<loc>";
      r.target = QaObject{std::string(class_name(cls)), {best->x, best->y}, best->token};
      set.records.push_back(r);
    }
    set.scenes.push_back(std::move(s));
  }
  return set;
}

// Adds one single-step record per box of each scene: "What is in front of the <class> at
// (x, y)?" with that box as the reference and the nearest other box as the target (the
// relation word is not checked against the geometry: these records train and test hop
// readouts, which ground the reference the question names).
inline void add_reference_records(SyntheticSet& set) {
  for (const Scene& s : set.scenes) {
    int nrec = 0;
    for (const auto& ref : s.boxes) {
      const Box* tgt = nullptr;
      for (const auto& b : s.boxes)
        if (&b != &ref && (!tgt || std::hypot(b.x - ref.x, b.y - ref.y) < std::hypot(tgt->x - ref.x, tgt->y - ref.y)))
          tgt = &b;
      if (!tgt) continue;
      QaRecord r = synthetic_record(s, Task::single_step, nrec++);
      r.question = "What is in front of the " + std::string(class_name(ref.cls)) + " at (" + fmt_bin(ref.x) + ", " +
                   fmt_bin(ref.y) + ")?";
      r.answer = std::string(class_name(tgt->cls)) + " <loc>";
      r.target = QaObject{std::string(class_name(tgt->cls)), {tgt->x, tgt->y}, tgt->token};
      r.reference = QaObject{std::string(class_name(ref.cls)), {ref.x, ref.y}, ref.token};
      r.relations = {"front"};
      set.records.push_back(r);
    }
  }
}

}  // namespace model::testing
