// What `check-traces` checks beyond the reader (model/trace.h, which checks each record on
// its own): ids against the QA file, one trace per id, the softmaxes summing to 1, j* an argmax
// of s, and token centres and coordinates inside the scan when the scans are at hand.
#pragma once

#include <string>
#include <vector>

#include "model/qa_record.h"
#include "model/scene.h"
#include "model/trace.h"

namespace model {

// How far past the scan's xy extent a coordinate may lie (m): token centres are voxel means
// and stay inside; a predicted centre may sit behind the face the LiDAR saw.
constexpr double kTokenExtentMargin = 1.0;
constexpr double kPredictionExtentMargin = 5.0;
// |sum alpha - 1| and |sum beta - 1| allowed (float32 softmax, written in shortest form).
constexpr double kSoftmaxSumTolerance = 1e-3;

// `lines[i]` is the file line of `traces[i]` (TraceReadResult). `records` may be null (no QA
// file). `scenes` may be empty; else each trace's scan is looked up by sample_token (the
// trace's, or its QA record's), its points loaded once, and the extent checked.
std::vector<TraceProblem> check_trace_set(const std::vector<Trace>& traces, const std::vector<int>& lines,
                                          const std::string& path, const std::vector<QaRecord>* records,
                                          std::vector<Scene>* scenes);

}  // namespace model
