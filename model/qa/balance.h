// Maneuver balancing (docs/qa_rules.md section 5): within each split and maneuver keep as many
// `yes` as `no` records, dropping a seeded random subset of the larger group.
//
// The decision must not depend on which shard saw which record, so it is made over the
// maneuver draws of the *whole* dataset (cheap: they need only the boxes) and each record
// is ranked by a hash of (run seed, sample token, maneuver, k): the larger group keeps its
// min(yes, no) lowest ranks. Every shard computes the same ranks and the same cut.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model/qa/rules.h"

namespace model {

struct ManeuverItem {
  const std::string* split;         // the keyframe's split
  const std::string* sample_token;  // the keyframe's token
  QaManeuver maneuver;
  bool feasible;
  int k;
  bool keep = true;
};

uint64_t balance_rank(uint64_t seed, const std::string& sample_token, QaManeuver m, int k);
// Sets `keep`; returns how many items were dropped.
long balance_maneuvers(std::vector<ManeuverItem>& items, uint64_t seed);

}  // namespace model
