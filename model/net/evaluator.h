// Evaluation of a checkpoint on QA records (docs/model.md): accuracy within 0.5 / 1 /
// 2 m for the coordinate tasks, exact match for classes and maneuvers, mean per-query latency
// at batch 1 (scan already encoded), mean scan encoding time and peak memory. Torch-free.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "model/analysis/eval_report.h"
#include "model/net/inference.h"
#include "model/qa_record.h"
#include "model/scene.h"
#include "model/trace.h"

namespace model {

struct EvalOptions {
  std::string split = "val";    // "val" | "train" | "all"
  std::string traces_path;      // "" = no traces
  int limit = 0;                // > 0: at most this many records (a quick check)
  bool quiet = false;
  // --shard i/n: only the i-th contiguous block of the run's scans (in the order the run
  // encodes them: by sample token), so each scan is encoded by one shard. The records the
  // dataroot has no scan for are counted by shard 0.
  int shard_index = 0, shard_count = 1;
};

// Scenes need not have points; they are loaded (and freed) scan by scan.
EvalReport evaluate(InferenceSession& session, std::vector<Scene>& scenes, const std::vector<QaRecord>& records,
                    const EvalOptions& opt);

}  // namespace model
