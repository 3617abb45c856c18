// The studio's triage table as data: one row per QA record (with its trace when there is one),
// a filter and a sort that return row indices. The GUI only draws what these functions return.
#pragma once

#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "model/analysis/failure_taxonomy.h"
#include "model/analysis/label_status.h"
#include "model/analysis/query_metrics.h"
#include "model/qa_record.h"
#include "model/trace.h"

namespace model {

struct TriageRow {
  int record = -1;         // index into the QA record list
  std::string id;
  Task task = Task::localization;
  std::vector<std::string> relations;
  std::string relations_text;  // "front", "front, left"; "" where none
  std::string cls;             // target class, "" where the record has no target
  QueryMetrics metrics;
  FailureAnalysis failure;     // default (not_applicable) without a trace
  LabelStatus label = LabelStatus::unreviewed;
  std::string search_text;     // lower-case id, question, answer, class, prediction, note
};

// `trace` and `target_box` may be null.
TriageRow make_triage_row(int record_index, const QaRecord& record, const Trace* trace, const Box* target_box,
                          LabelStatus label, const std::string& label_note);

// qa_id -> trace; throws std::runtime_error naming the id when two traces answer the same query.
std::unordered_map<std::string, const Trace*> index_traces(const std::vector<Trace>& traces);

enum class Correctness { any, correct, incorrect };

// Comparing two models on the same records (side A and side B): rows where one is right and the
// other wrong ("right" is QueryMetrics::correct; rows without both answers match neither).
enum class Comparison { any, a_right_b_wrong, a_wrong_b_right };

struct TriageFilter {
  std::optional<Task> task;
  std::optional<std::string> cls;        // target class
  std::optional<std::string> relation;   // any step of the record uses it
  Correctness correctness = Correctness::any;  // rows without a trace match neither correct nor incorrect
  std::optional<double> error_above;     // error_m > X (rows without an error never match)
  std::optional<std::pair<double, double>> error_range;  // error_m in [lo, hi): a histogram bar
  std::optional<LabelStatus> label;
  std::optional<LocFailure> failure;
  bool class_miss_only = false;
  Comparison comparison = Comparison::any;  // needs side B's rows (triage_view's rows_b)
  std::optional<std::pair<double, double>> difference_range;  // error B - A in [lo, hi): a bar
  std::string text;                      // every whitespace-separated word, case-insensitive, in search_text
};

// error_b and error_diff (error B - error A) need side B's rows; without them they are empty.
enum class TriageColumn {
  record, id, task, relations, cls, distance, error, hit_05, hit_1, hit_2, class_correct, label, failure,
  error_b, error_diff
};
constexpr int kNumTriageColumns = 15;
const char* triage_column_name(TriageColumn c);  // header text, e.g. "error (m)"

struct TriageSort {
  TriageColumn column = TriageColumn::record;  // file order
  bool ascending = true;
};

// error B - error A of one record, where both sides have an error (negative: B is closer).
std::optional<double> error_difference(const TriageRow& a, const TriageRow& b);

// `b` is the same record's row on side B, or null when nothing is compared (then the
// comparison and difference filters match no row).
bool row_matches(const TriageRow& row, const TriageFilter& filter, const TriageRow* b = nullptr);
// Indices into `rows` that match, in the order of `sort`. Rows without a value in the sort
// column (no trace, no target) go last in either direction; ties keep the record order.
// `rows_b`, when given, holds side B's row of each record (same size and order as `rows`).
std::vector<int> triage_view(const std::vector<TriageRow>& rows, const TriageFilter& filter, const TriageSort& sort,
                             const std::vector<TriageRow>* rows_b = nullptr);

}  // namespace model
