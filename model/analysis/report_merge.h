// Sharded evaluation: `eval --shard i/n` reports one contiguous block of scans, with the raw
// counts and lists its tables come from ("merge_data"); `merge-reports` reads the n shard
// reports back and combines them into the report of the unsharded run. Counts add up, the
// mean error re-sums the shards' errors in the unsharded order, the median alpha rank is taken
// over the merged list; latency and memory stay per shard (they do not add across machines).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "model/analysis/eval_report.h"

namespace model {

// Appends "merge_data" (a shard report's raw counts, errors and ranks) to a report's JSON.
void add_merge_data_json(const EvalReport& r, nlohmann::ordered_json& j);
// Appends "shards" (each shard's queries, scans, latency and memory) to a merged report's JSON.
void add_shard_timings_json(const EvalReport& r, nlohmann::ordered_json& j);
// The tables' latency lines of a merged report, one per shard.
std::string shard_timings_lines(const EvalReport& r);

// A shard report's JSON (written by report_to_json) back into an EvalReport. Throws
// std::runtime_error "path: field: expected ..." for anything else.
EvalReport shard_report_from_json(const std::string& text, const std::string& path);

// The shards of one run (any order) -> the unsharded report. Throws std::runtime_error naming
// the file when the shards do not make one run: different checkpoint, variant, split or shard
// count, a shard given twice, or a shard missing.
EvalReport merge_shard_reports(const std::vector<EvalReport>& shards, const std::vector<std::string>& paths);

}  // namespace model
