// Evaluation loop (scan by scan, questions answered one at a time) and its report.
#include "model/net/evaluator.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <algorithm>
#include <map>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "model/dataset.h"
#include "model/process_memory.h"
#include "model/progress.h"
#include "model/qa/generator.h"
#include "model/record_index.h"

namespace model {


EvalReport evaluate(InferenceSession& session, std::vector<Scene>& scenes, const std::vector<QaRecord>& records,
                    const EvalOptions& opt) {
  EvalReport rep;
  rep.checkpoint = session.checkpoint_path();
  rep.variant = variant_name(session.variant());
  rep.ceiling_is_bound = !variant_has_offset(session.variant());
  rep.split = opt.split;
  const RecordIndex index(&scenes, &records);
  std::map<std::string, std::vector<const QaRecord*>> per_scan;
  int taken = 0;
  for (const auto& r : records) {
    if (opt.split != "all" && r.split != opt.split) continue;
    if (opt.limit > 0 && taken >= opt.limit) break;
    if (!index.scene_index(r.sample_token)) {
      if (opt.shard_index == 0) ++rep.skipped_no_scan;
      continue;
    }
    per_scan[r.sample_token].push_back(&r);
    ++taken;
  }
  rep.shard_index = opt.shard_index;
  rep.shard_count = opt.shard_count;
  if (opt.shard_count > 1) {  // keep the shard's block of scans
    const auto [begin, end] =
        shard_range(per_scan.size(), QaShard{opt.shard_index, opt.shard_count});
    auto first = std::next(per_scan.begin(), static_cast<long>(begin));
    auto last = std::next(per_scan.begin(), static_cast<long>(end));
    per_scan.erase(last, per_scan.end());
    per_scan.erase(per_scan.begin(), first);
  }
  // Streamed: one scan block per scan, so memory stays flat in the number of questions.
  std::optional<TraceWriter> traces;
  if (!opt.traces_path.empty()) traces.emplace(opt.traces_path, std::vector<std::string>{});
  double sum_q = 0, sum_e = 0;
  int done = 0;
  Progress progress("eval", static_cast<int64_t>(per_scan.size()), "scans",
                    !opt.quiet && Progress::stderr_is_terminal());
  int64_t scans_seen = 0;
  for (auto& [token, recs] : per_scan) {
    progress.update(scans_seen++, std::to_string(done) + " questions");
    Scene& sc = scenes[*index.scene_index(token)];
    const bool had = !sc.points.empty();
    if (!had) {
      try {
        load_points(sc);
      } catch (const DataError& e) {  // a damaged scan (a NaN point) skips its keyframe, as at load time
        std::fprintf(stderr, "eval: %s -> keyframe skipped (%zu records)\n", e.what(), recs.size());
        rep.skipped_no_scan += static_cast<int>(recs.size());
        continue;
      }
    }
    const auto te = std::chrono::steady_clock::now();
    session.encode(sc);
    sum_e += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - te).count();
    ++rep.scans;
    if (!had) { sc.points.clear(); sc.points.shrink_to_fit(); }
    bool scan_proposals_counted = false;
    for (const QaRecord* r : recs) {
      Trace tr;
      const auto tq = std::chrono::steady_clock::now();
      try {
        tr = session.answer(r->question, r->id);
      } catch (const UnknownWordsError&) {
        ++rep.skipped_unknown_words;
        continue;
      }
      sum_q += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - tq).count();
      ++rep.queries;
      add_query(rep, *r, tr, r->target ? find_box(sc, *r->target) : nullptr);
      if (traces) traces->add(tr);
      add_object_shares(rep, sc, *r, tr, !scan_proposals_counted);
      scan_proposals_counted |= !tr.proposals.empty();
      ++done;
    }
  }
  progress.update(scans_seen, std::to_string(done) + " questions");
  progress.finish();
  rep.mean_query_ms = rep.queries ? sum_q / rep.queries : 0;
  rep.mean_encode_ms = rep.scans ? sum_e / rep.scans : 0;
  rep.peak_rss_mb = resident_memory().peak_mb;
  // A run that answered nothing fails in the caller: its traces file is not left behind (the
  // uncommitted writer removes its temp file). A shard may be empty and still writes one.
  if (traces && (rep.queries > 0 || opt.shard_count > 1)) traces->commit();
  return rep;
}

}  // namespace model
