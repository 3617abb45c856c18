// Per-keyframe sampling (docs/qa_rules.md section 6): which qualifying items of each task become
// records. Each task draws from its own stream seeded by (run seed, sample token, task),
// so a keyframe's records never depend on thread count, shard or file order.
#pragma once

#include <string>
#include <vector>

#include "model/qa/options.h"
#include "model/qa/rng.h"
#include "model/qa/tasks.h"

namespace model {

QaRng task_rng(uint64_t seed, const std::string& sample_token, Task task);
// k distinct indices of [0, n) (all of them when k >= n), in drawn order.
std::vector<int> draw_distinct(QaRng& rng, int n, int k);

struct KeyframeQa {
  std::vector<QaRecord> records;  // localization, object_identification, single_step, multi_step
  QaFilterCounts counts;
};
// Every task except maneuver (see draw_maneuvers, which balancing needs dataset-wide).
KeyframeQa sample_keyframe(const Scene& scene, const QaOptions& opt);

struct ManeuverDraw {
  QaManeuver maneuver;
  bool feasible;
  int k;  // record number within the keyframe
};
// The maneuvers drawn for a keyframe and their labels; needs only the boxes.
std::vector<ManeuverDraw> draw_maneuvers(const Scene& scene, const QaOptions& opt);

}  // namespace model
