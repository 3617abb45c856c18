// Per-query measurements of one answered QA record (docs/model.md): the error of p^
// against the target centre, hits within 0.5 / 1 / 2 m, class and yes/no exact match, and the
// target's distance from the ego (the sensor origin).
#pragma once

#include <optional>

#include "model/qa_record.h"
#include "model/trace.h"

namespace model {

// The thresholds of docs/model.md; a query is a hit at r when error <= r.
constexpr double kHitRadii[3] = {0.5, 1.0, 2.0};

// localization, single_step, multi_step: the answer holds a coordinate (<loc>).
bool is_coordinate_task(Task t);
// object_identification, single_step, multi_step: the answer holds a class word.
bool answers_class(Task t);

struct QueryMetrics {
  bool has_trace = false;
  std::optional<double> error_m;            // ||p^ - target.xy||, coordinate tasks with a p^
  bool hit[3] = {false, false, false};      // error_m <= kHitRadii[k]
  std::optional<bool> class_correct;        // pred_class == target.class (tasks answering a class)
  std::optional<bool> answer_correct;       // maneuver: answer_text == "yes"/"no" of the record
  std::optional<double> distance_from_ego;  // ||target.xy|| where the record has a target
  // Every part of the answer right: location within correct_radius_m and the class where the task
  // answers one; the class for object_identification; yes/no for maneuver. Unset without a trace.
  std::optional<bool> correct;
};

// `trace` may be null (the query was not answered); then only distance_from_ego is set.
QueryMetrics compute_query_metrics(const QaRecord& record, const Trace* trace, double correct_radius_m = 0.5);

}  // namespace model
