// The valid single-step pair (r, D) -> t of docs/qa_rules.md section 4 and the multi-step chain
// (r, D1) -> m, (m, D2) -> t of section 5, over the eligible objects of one keyframe.
#pragma once

#include <vector>

#include "model/qa/eligible.h"

namespace model {

// Why (r, D) is not a valid pair, in the order the rules are applied.
enum class PairReject {
  none,                // valid
  no_candidate,        // no eligible object in relation D at 3 <= |d| <= 20 m
  ambiguity,           // dist_2nd - dist_1st < 2 m
  crowding,            // another eligible centre within 2 m of t
  clearance,           // the segment c_r -> c_t crosses another eligible footprint
};
const char* pair_reject_name(PairReject r);

struct PairResult {
  int target = -1;  // object index of t (also set for ambiguity/crowding/clearance rejects)
  PairReject reject = PairReject::no_candidate;
  int other = -1;   // 2nd candidate (ambiguity), crowding neighbour, or blocking object
  double dist1 = 0, dist2 = 0;  // nearest and 2nd-nearest candidate distances
  bool valid() const { return reject == PairReject::none; }
};

// Every (r, D) of a keyframe at once, plus the per-object neighbourhood flags the
// single-step and object-identification rules share.
struct PairTable {
  std::vector<PairResult> pairs;  // (E * 4): pairs[r * 4 + D]
  std::vector<char> crowded;      // (E): another centre within 2 m (strictly)
  std::vector<char> isolated;     // (E): no other centre within 3 m (strictly)
  const PairResult& at(int r, QaRelation d) const { return pairs[r * kNumRelations + static_cast<int>(d)]; }
};

PairTable build_pair_table(const EligibleSet& e);

enum class ChainReject { none, target_is_reference, opposite };
struct Chain {
  int r, m, t;
  QaRelation d1, d2;
};
struct ChainCounts {
  long valid = 0, target_is_reference = 0, opposite = 0;
};
// Judges a chain whose two steps are valid pairs.
ChainReject judge_chain(int r, QaRelation d1, QaRelation d2, int t);
// All valid chains, ordered by (r, D1, D2); counts what the multi-step rules rejected.
std::vector<Chain> valid_chains(const PairTable& table, int num_objects, ChainCounts* counts = nullptr);

}  // namespace model
