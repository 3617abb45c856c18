// Accuracy over the rows of the triage view, per task, as the paper's tables count it
// (docs/model.md): share within 0.5 / 1 / 2 m for coordinate tasks, exact match of the
// class word and of yes/no; plus mean and median error. For the header line above the table.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "model/analysis/triage_table.h"

namespace model {

struct TaskSummary {
  int rows = 0;                 // rows of this task in the view
  int answered = 0;             // rows with a trace
  std::array<int, 3> hits{};    // error within kHitRadii[k] (coordinate tasks)
  int with_error = 0;           // rows with an error (a p^ and a target)
  int class_right = 0, class_total = 0;    // class word (tasks answering a class)
  int answer_right = 0, answer_total = 0;  // yes / no (maneuver)
  int correct = 0;              // QueryMetrics::correct
  std::optional<double> mean_error, median_error;
  // hits[k] / answered in percent (over the answered rows); nullopt when none answered.
  std::optional<double> hit_percent(int k) const;
};

struct TriageSummary {
  std::array<TaskSummary, kNumTasks> by_task{};
  TaskSummary all;  // every task together
  const TaskSummary& task(Task t) const { return by_task[static_cast<int>(t)]; }
};

// Over `view`, indices into `rows` (what triage_view returned).
TriageSummary summarize_triage(const std::vector<TriageRow>& rows, const std::vector<int>& view);

}  // namespace model
