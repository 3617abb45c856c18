#include "model/analysis/failure_taxonomy.h"

#include <cmath>
#include <stdexcept>

#include "model/analysis/query_metrics.h"

namespace model {

namespace {
constexpr const char* kLocNames[kNumLocFailures] = {"not_applicable", "none", "no_prediction",
                                                    "proposal_miss", "retrieval_miss", "refinement_miss"};
}  // namespace

const char* loc_failure_name(LocFailure f) { return kLocNames[static_cast<int>(f)]; }

bool is_positive_proposal(const Vec2f& p, const std::array<double, 2>& centre, const Box* box) {
  if (!box) {
    double dx = static_cast<double>(p[0]) - centre[0], dy = static_cast<double>(p[1]) - centre[1];
    return std::hypot(dx, dy) <= kPositiveRadius;
  }
  return box->contains_xy(p[0], p[1], kPositiveBoxMargin);
}

FailureAnalysis classify_failure(const QaRecord& record, const Trace& trace, const Box* target_box) {
  FailureAnalysis f;
  if (answers_class(record.task) && record.target)
    f.class_miss = !trace.pred_class || *trace.pred_class != record.target->cls;
  if (!is_coordinate_task(record.task) || !record.target || trace.j_star < 0) return f;
  const int m = static_cast<int>(trace.proposals.size());
  if (trace.j_star >= m)
    throw std::runtime_error("trace of " + record.id + ": field 'j_star': expected an index below the " +
                             std::to_string(m) + " proposals (got " + std::to_string(trace.j_star) + ")");

  f.box_known = target_box != nullptr;
  for (int j = 0; j < m; ++j) {
    if (!is_positive_proposal(trace.proposals[j].p, record.target->xy, target_box)) continue;
    ++f.num_positive;
    if (j == trace.j_star) f.j_star_positive = true;
    if (f.best_positive < 0 || trace.proposals[j].alpha > trace.proposals[f.best_positive].alpha) f.best_positive = j;
  }
  if (f.best_positive >= 0) {
    f.best_positive_rank = 1;
    for (const auto& pr : trace.proposals)
      if (pr.alpha > trace.proposals[f.best_positive].alpha) ++f.best_positive_rank;
  }

  if (!trace.pred_xy) {
    f.loc = LocFailure::no_prediction;
    return f;
  }
  double err = std::hypot(static_cast<double>((*trace.pred_xy)[0]) - record.target->xy[0],
                          static_cast<double>((*trace.pred_xy)[1]) - record.target->xy[1]);
  if (err <= kRefineTolerance)
    f.loc = LocFailure::none;
  else if (f.num_positive == 0)
    f.loc = LocFailure::proposal_miss;
  else if (!f.j_star_positive)
    f.loc = LocFailure::retrieval_miss;
  else
    f.loc = LocFailure::refinement_miss;
  return f;
}

FailureCounts count_failures(const std::vector<FailureAnalysis>& analyses, const std::vector<int>& rows) {
  FailureCounts c;
  for (int r : rows) {
    const FailureAnalysis& f = analyses.at(static_cast<size_t>(r));
    ++c.total;
    ++c.by_loc[static_cast<int>(f.loc)];
    if (f.class_miss) ++c.class_miss;
  }
  return c;
}

}  // namespace model
