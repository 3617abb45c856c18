// Evaluation of a checkpoint on QA records (SPEC-MODEL section 5): accuracy within 0.5 / 1 /
// 2 m for the coordinate tasks, exact match for classes and maneuvers, mean per-query latency
// at batch 1 (scan already encoded), mean scan encoding time and peak memory. Torch-free.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "model/analysis/failure_taxonomy.h"
#include "model/analysis/object_shares.h"
#include "model/analysis/prl_ceiling.h"
#include "model/net/inference.h"
#include "model/qa_record.h"
#include "model/scene.h"
#include "model/trace.h"

namespace model {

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
};

struct EvalOptions {
  std::string split = "val";    // "val" | "train" | "all"
  std::string traces_path;      // "" = no traces
  int limit = 0;                // > 0: at most this many records (a quick check)
  bool quiet = false;
};

struct EvalReport {
  std::string checkpoint, variant, split;
  std::array<TaskMetrics, kNumTasks> tasks{};
  int queries = 0, scans = 0, skipped_unknown_words = 0, skipped_no_scan = 0;
  double mean_query_ms = 0;     // answer() at batch 1 on an encoded scan
  double mean_encode_ms = 0;    // new scan: grid sampling + encoder + prefix + proposals
  double peak_rss_mb = 0;       // VmHWM of this process
  ObjectShares object_shares;   // zero-shot readout: proposals (and argmax-alpha) on annotated objects
};

// Scenes need not have points; they are loaded (and freed) scan by scan.
EvalReport evaluate(InferenceSession& session, std::vector<Scene>& scenes, const std::vector<QaRecord>& records,
                    const EvalOptions& opt);

std::string report_to_json(const EvalReport& r);
// The paper's tables (Markdown): coordinate tasks x thresholds, class / maneuver accuracy,
// latency and memory.
std::string report_tables(const EvalReport& r);

// VmHWM of this process in MB (0 where /proc is unavailable).
double peak_rss_mb();

}  // namespace model
