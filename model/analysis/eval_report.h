// The paper's tables over answered queries (docs/model.md), torch-free: accuracy within
// 0.5 / 1 / 2 m for the coordinate tasks, exact match for classes and maneuvers, the failure
// taxonomy and the PRL ceiling. `eval` adds its model's queries here as it answers them, and
// `score` adds the queries of anyone's traces file: one code path, the same numbers.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "model/analysis/failure_taxonomy.h"
#include "model/analysis/object_shares.h"
#include "model/analysis/prl_ceiling.h"
#include "model/qa_record.h"
#include "model/scene.h"
#include "model/trace.h"

namespace model {

// r_agg for traces that do not say theirs (format 1): the paper's value.
constexpr double kPaperRAgg = 2.5;

struct TaskMetrics {
  int n = 0;
  std::array<int, 3> within{};  // hits within 0.5, 1.0, 2.0 m (coordinate tasks)
  int no_coordinate = 0;        // answers without a parsable coordinate (counted as misses)
  int class_correct = 0;        // class word == target class (single/multi-step, object id)
  int exact = 0;                // answer text == record answer (maneuver)
  double sum_error_m = 0;       // over answers with a coordinate
  int with_coordinate = 0;
  // PRL variants, coordinate tasks: where each query was lost (model/analysis/failure_taxonomy.h).
  FailureCounts failures;
  std::vector<int> best_positive_ranks;  // alpha rank of the best P+ proposal on retrieval misses
  // PRL ceiling (model/analysis/prl_ceiling.h), over the same queries as `failures`: how many
  // could be within 0.5 / 1 / 2 m with the best beta for this j*, and with the best proposal.
  std::array<int, 3> prl_within{};  // the model's own hits over these queries
  std::array<int, 3> ceiling_given_j_star{};
  std::array<int, 3> ceiling_best_proposal{};
  // Each coordinate answer's error in answer order: merge-reports re-sums them in the unsharded
  // order, so a merged mean error is the unsharded one to the last bit.
  std::vector<double> errors_m;
};

// One shard's own latency and memory (they do not add up across machines).
struct ShardTiming {
  int index = 0, count = 1, queries = 0, scans = 0;
  double mean_query_ms = 0, mean_encode_ms = 0, peak_rss_mb = 0;
};

struct EvalReport {
  std::string checkpoint, variant, split;
  std::array<TaskMetrics, kNumTasks> tasks{};
  int queries = 0, scans = 0, skipped_unknown_words = 0, skipped_no_scan = 0;
  double mean_query_ms = 0;     // answer() at batch 1 on an encoded scan
  double mean_encode_ms = 0;    // new scan: grid sampling + encoder + prefix + proposals
  double peak_rss_mb = 0;       // VmHWM of this process
  // score: latency is the traces' own timing_ms (lm + prl, and encoder per scan), memory unknown.
  bool timing_from_traces = false;
  ObjectShares object_shares;   // zero-shot readout: proposals (and argmax-alpha) on annotated objects
  // false where the model adds a learned offset to p^ (prl_keype_offset, _hops_offset): p^ can
  // then leave the hull of N_ref, and the "PRL ceiling" columns are no bound on it.
  bool ceiling_is_bound = true;
  // eval --shard i/n: the report of shard i (count 1 = the whole run). A shard report also
  // writes the raw data merge-reports needs ("merge_data").
  int shard_index = 0, shard_count = 1;
  // A merged report (model/analysis/report_merge.h): each shard's timing, in shard order; its
  // JSON and tables list these instead of one latency and memory.
  std::vector<ShardTiming> shard_timings;
};

// Adds one answered query to rep.tasks (not to rep.queries or the timings). `target_box` is the
// scene box of record.target (null where unknown: the failure taxonomy then takes the 2 m rule).
// The ceiling uses the trace's prl.r_agg, else kPaperRAgg.
void add_query(EvalReport& rep, const QaRecord& record, const Trace& trace, const Box* target_box);

// Adds one answered query to the zero-shot readout (model/analysis/object_shares.h): the scan's
// proposals when `first_of_scan` (their centres do not depend on the question), and the
// argmax-alpha proposal of a coordinate question.
void add_object_shares(EvalReport& rep, const Scene& scene, const QaRecord& record, const Trace& trace,
                       bool first_of_scan);

struct ScoreOptions {
  std::string split = "all";  // "val" | "train" | "all": which records of the QA file count
};

// The report of a traces file against its QA records: every trace whose qa_id is a record of
// the split is scored, in file order; `scenes` (may be empty) give the target boxes. Throws
// std::runtime_error naming the traces file for a qa_id that is not in the QA file.
EvalReport score_traces(const std::vector<Trace>& traces, const std::vector<QaRecord>& records,
                        const std::vector<Scene>& scenes, const ScoreOptions& opt, const std::string& traces_path);

std::string report_to_json(const EvalReport& r);
// The paper's tables (Markdown): coordinate tasks x thresholds, class / maneuver accuracy,
// latency and memory.
std::string report_tables(const EvalReport& r);

}  // namespace model
