#include "model/analysis/query_metrics.h"

#include <cmath>
#include <string>

namespace model {

namespace {

std::string trimmed(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  size_t e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

}  // namespace

bool is_coordinate_task(Task t) {
  return t == Task::localization || t == Task::single_step || t == Task::multi_step;
}

bool answers_class(Task t) {
  return t == Task::object_identification || t == Task::single_step || t == Task::multi_step;
}

QueryMetrics compute_query_metrics(const QaRecord& record, const Trace* trace, double correct_radius_m) {
  QueryMetrics m;
  if (record.target) m.distance_from_ego = std::hypot(record.target->xy[0], record.target->xy[1]);
  if (!trace) return m;
  m.has_trace = true;
  bool correct = true;
  if (is_coordinate_task(record.task) && record.target) {
    if (trace->pred_xy) {
      // Geometry in double from the stored values, as the QA rules do (docs/qa_rules.md section 1).
      double dx = static_cast<double>((*trace->pred_xy)[0]) - record.target->xy[0];
      double dy = static_cast<double>((*trace->pred_xy)[1]) - record.target->xy[1];
      m.error_m = std::hypot(dx, dy);
      for (int k = 0; k < 3; ++k) m.hit[k] = *m.error_m <= kHitRadii[k];
      correct = correct && *m.error_m <= correct_radius_m;
    } else {
      correct = false;
    }
  }
  if (answers_class(record.task) && record.target) {
    m.class_correct = trace->pred_class && *trace->pred_class == record.target->cls;
    correct = correct && *m.class_correct;
  }
  if (record.task == Task::maneuver) {
    m.answer_correct = trimmed(trace->answer_text) == trimmed(record.answer);
    correct = correct && *m.answer_correct;
  }
  m.correct = correct;
  return m;
}

}  // namespace model
