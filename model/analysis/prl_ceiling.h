// How close PRL's coordinate could come at best, given the point tokens of a scan: the
// "ceiling" that tells a geometry limit from a model error.
//
// p^ = sum_{i in N_ref} beta_i c_i (docs/model.md) is a convex combination of the N_ref
// token centres, so no beta can put p^ outside their convex hull. A LiDAR sees only the faces
// of an object turned towards it, so the hull often stops short of the box centre; the
// distance from the target centre to that hull is the smallest error any beta can reach.
//   given_j_star     the hull of the trace's own N_ref (the j* the model chose);
//   best_proposal    the smallest such distance over every proposal j, with
//                    N(j) = {i : ||c_i - p_j|| <= r_agg}: perfect alpha and beta.
#pragma once

#include <array>
#include <limits>
#include <vector>

#include "model/trace.h"

namespace model {

constexpr double kNoHull = std::numeric_limits<double>::infinity();

// Distance from q to the convex hull of pts (0 inside or on it); kNoHull for no points.
double distance_to_convex_hull(const std::vector<Vec2f>& pts, const std::array<double, 2>& q);

struct PrlCeiling {
  double given_j_star = kNoHull;   // m; kNoHull where PRL did not run or N_ref is empty
  double best_proposal = kNoHull;  // m; kNoHull where no proposal has a token within r_agg
  int best_proposal_j = -1;        // the proposal that reaches best_proposal
};

// `target` is the target centre; `r_agg` the aggregation radius the trace was made with.
PrlCeiling prl_ceiling(const Trace& trace, const std::array<double, 2>& target, double r_agg);

}  // namespace model
