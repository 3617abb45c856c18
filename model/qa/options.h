// How many records of each task the generator draws per keyframe (docs/qa_rules.md section 6).
// Defaults are the spec's; every field is a `spatiallidar qa` flag.
#pragma once

#include <cstdint>

namespace model {

struct QaOptions {
  uint64_t seed = 0;                        // run seed (--seed)
  int localization = 1;                     // classes per keyframe (--localization)
  int object_identification = 1;            // objects per drawn keyframe (--object-identification)
  double object_identification_prob = 0.25; // chance a keyframe gets them (--object-identification-prob)
  int single_step = 1;                      // valid pairs per keyframe (--single-step)
  int multi_step = 1;                       // valid chains per keyframe (--multi-step)
  int maneuver = 1;                         // maneuvers per keyframe, at most 3 (--maneuver)
  bool balance_maneuvers = true;            // equal yes/no per split and maneuver (--no-balance)
};

}  // namespace model
