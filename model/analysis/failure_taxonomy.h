// Why a PRL localization went wrong: proposal miss, retrieval miss,
// refinement miss, and class miss, per query and counted over a set of queries.
//
// P+ = proposals j whose centre p_j lies inside the target box enlarged by 0.5 m along each
// horizontal axis (its own l and w axes), or within 2.0 m of the target centre when the box is
// unknown (docs/model.md, the positives of L_con). Boundaries count as inside.
// A query is a localization failure when p^ is more than kRefineTolerance from the target centre:
//   proposal miss    P+ is empty: no proposal was near the target at all;
//   retrieval miss   P+ is not empty but j* is not in P+ (the alpha rank of the best one is kept);
//   refinement miss  j* is in P+ but p^ still lands more than 0.5 m off.
#pragma once

#include <string>
#include <vector>

#include "model/qa_record.h"
#include "model/scene.h"
#include "model/trace.h"

namespace model {

constexpr double kPositiveBoxMargin = 0.5;   // m, added to each half-extent of the target box
constexpr double kPositiveRadius = 2.0;      // m, fallback when the box is unknown
constexpr double kRefineTolerance = 0.5;     // m, "more than 0.5 m off" is a miss

enum class LocFailure {
  not_applicable,   // not a coordinate task, no target, or PRL did not run (j_star < 0)
  none,             // p^ within 0.5 m of the target centre
  no_prediction,    // PRL ran but the trace holds no p^
  proposal_miss,
  retrieval_miss,
  refinement_miss,
};
constexpr int kNumLocFailures = 6;
const char* loc_failure_name(LocFailure f);  // "proposal_miss", ...

struct FailureAnalysis {
  LocFailure loc = LocFailure::not_applicable;
  bool class_miss = false;        // the task answers a class and pred_class != target class
  bool box_known = false;         // P+ came from the target box (false: the 2.0 m fallback)
  int num_positive = 0;           // |P+|
  int best_positive = -1;         // the j in P+ with the highest alpha_j (lowest j on ties), -1 if none
  int best_positive_rank = 0;     // its 1-based rank by alpha among all M proposals (ties share), 0 if none
  bool j_star_positive = false;   // j* in P+
};

// Whether a proposal centre p counts as positive for a target at `centre` with box `box`
// (null: unknown box, use kPositiveRadius around `centre`).
bool is_positive_proposal(const Vec2f& p, const std::array<double, 2>& centre, const Box* box);

// `target_box` is the scene box of record.target->annotation_token, or null when unknown.
FailureAnalysis classify_failure(const QaRecord& record, const Trace& trace, const Box* target_box);

struct FailureCounts {
  int total = 0;  // rows counted
  int by_loc[kNumLocFailures] = {};
  int class_miss = 0;
  int count(LocFailure f) const { return by_loc[static_cast<int>(f)]; }
};

// Counts over `rows`, indices into `analyses` (the filtered set of the triage table).
FailureCounts count_failures(const std::vector<FailureAnalysis>& analyses, const std::vector<int>& rows);

}  // namespace model
