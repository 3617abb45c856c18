// The report of answered queries: per-task counts, the failure taxonomy, the PRL ceiling, and
// its JSON and Markdown forms. Shared by `eval` (live answers) and `score` (a traces file).
#include "model/analysis/eval_report.h"

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "model/analysis/query_metrics.h"
#include "model/analysis/report_merge.h"
#include "model/record_index.h"

namespace model {

namespace {

void score(const QaRecord& r, const Trace& tr, const QueryMetrics& q, TaskMetrics& m) {
  ++m.n;
  if (is_coordinate_task(r.task)) {
    if (q.error_m) {
      m.sum_error_m += *q.error_m;
      m.errors_m.push_back(*q.error_m);
      ++m.with_coordinate;
      for (int k = 0; k < 3; ++k) m.within[k] += q.hit[k];
    } else {
      ++m.no_coordinate;
    }
  }
  if (r.target && tr.pred_class && *tr.pred_class == r.target->cls) ++m.class_correct;
  if (tr.answer_text == r.answer) ++m.exact;
}

// Failure taxonomy of a coordinate answer where PRL ran (the trace has a j*).
void classify(const QaRecord& r, const Trace& tr, const QueryMetrics& q, const Box* box, double r_agg,
              TaskMetrics& m) {
  if (!is_coordinate_task(r.task) || !r.target || tr.j_star < 0) return;
  const FailureAnalysis fa = classify_failure(r, tr, box);
  if (fa.loc == LocFailure::not_applicable) return;
  ++m.failures.total;
  ++m.failures.by_loc[static_cast<int>(fa.loc)];
  m.failures.class_miss += fa.class_miss;
  if (fa.loc == LocFailure::retrieval_miss) m.best_positive_ranks.push_back(fa.best_positive_rank);
  const PrlCeiling c = prl_ceiling(tr, r.target->xy, r_agg);
  for (int k = 0; k < 3; ++k) {
    m.prl_within[k] += q.hit[k];
    m.ceiling_given_j_star[k] += c.given_j_star <= kHitRadii[k];
    m.ceiling_best_proposal[k] += c.best_proposal <= kHitRadii[k];
  }
}

double median(std::vector<int> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double pct(int a, int n) { return n ? 100.0 * a / n : 0.0; }

}  // namespace

void add_query(EvalReport& rep, const QaRecord& record, const Trace& trace, const Box* target_box) {
  const QueryMetrics q = compute_query_metrics(record, &trace);
  TaskMetrics& m = rep.tasks[static_cast<int>(record.task)];
  score(record, trace, q, m);
  classify(record, trace, q, target_box, trace.prl ? trace.prl->r_agg : kPaperRAgg, m);
}

void add_object_shares(EvalReport& rep, const Scene& scene, const QaRecord& record, const Trace& trace,
                       bool first_of_scan) {
  if (trace.proposals.empty()) return;
  if (first_of_scan) add_scan_proposals(scene, trace, rep.object_shares);
  if (is_coordinate_task(record.task))
    add_question_argmax(scene, record, record.target ? find_box(scene, *record.target) : nullptr, trace,
                        rep.object_shares);
}

EvalReport score_traces(const std::vector<Trace>& traces, const std::vector<QaRecord>& records,
                        const std::vector<Scene>& scenes, const ScoreOptions& opt, const std::string& traces_path) {
  const RecordIndex index(&scenes, &records);
  EvalReport rep;
  rep.split = opt.split;
  rep.timing_from_traces = true;
  std::set<std::string> models, variants, scans, seen, shares_scans;
  double sum_q = 0, sum_e = 0;
  for (const Trace& t : traces) {
    if (t.offset) rep.ceiling_is_bound = false;  // the model adds an offset: p^ can leave the hull
    const QaRecord* rec = index.record(t.qa_id);
    if (!rec) throw std::runtime_error(traces_path + ": qa_id '" + t.qa_id + "' is not a record of the QA file");
    const QaRecord& r = *rec;
    if (!seen.insert(t.qa_id).second)
      throw std::runtime_error(traces_path + ": qa_id '" + t.qa_id + "' has two traces (check-traces lists them)");
    if (opt.split != "all" && r.split != opt.split) continue;
    add_query(rep, r, t, index.target_box(r));
    if (const Scene* s = index.scene_of(r)) {
      add_object_shares(rep, *s, r, t, !shares_scans.count(r.sample_token));
      if (!t.proposals.empty()) shares_scans.insert(r.sample_token);
    }
    ++rep.queries;
    models.insert(t.model);
    variants.insert(t.variant);
    sum_q += t.lm_ms + t.prl_ms;
    if (scans.insert(r.sample_token).second) sum_e += t.encoder_ms;
  }
  auto joined = [](const std::set<std::string>& s) {
    std::string out;
    for (const auto& x : s) out += (out.empty() ? "" : ", ") + x;
    return out;
  };
  rep.checkpoint = joined(models);
  rep.variant = joined(variants);
  rep.scans = static_cast<int>(scans.size());
  rep.mean_query_ms = rep.queries ? sum_q / rep.queries : 0;
  rep.mean_encode_ms = rep.scans ? sum_e / rep.scans : 0;
  return rep;
}

std::string report_to_json(const EvalReport& r) {
  nlohmann::ordered_json j;
  j["checkpoint"] = r.checkpoint;
  j["variant"] = r.variant;
  j["split"] = r.split;
  j["queries"] = r.queries;
  j["scans"] = r.scans;
  j["skipped_unknown_words"] = r.skipped_unknown_words;
  j["skipped_no_scan"] = r.skipped_no_scan;
  auto& t = j["tasks"];
  for (int k = 0; k < kNumTasks; ++k) {
    const auto& m = r.tasks[k];
    nlohmann::ordered_json o;
    o["n"] = m.n;
    const Task task = static_cast<Task>(k);
    if (is_coordinate_task(task)) {
      o["acc_0.5m"] = pct(m.within[0], m.n);
      o["acc_1m"] = pct(m.within[1], m.n);
      o["acc_2m"] = pct(m.within[2], m.n);
      o["mean_error_m"] = m.with_coordinate ? m.sum_error_m / m.with_coordinate : 0.0;
      o["no_coordinate"] = m.no_coordinate;
      if (m.failures.total) {
        auto& f = o["failures"];
        for (LocFailure k : {LocFailure::none, LocFailure::no_prediction, LocFailure::proposal_miss,
                             LocFailure::retrieval_miss, LocFailure::refinement_miss})
          f[loc_failure_name(k)] = m.failures.count(k);
        f["median_best_positive_rank"] = median(m.best_positive_ranks);
        auto& c = o["prl_ceiling"];
        for (int k = 0; k < 3; ++k) {
          c["given_j_star"].push_back(pct(m.ceiling_given_j_star[k], m.failures.total));
          c["best_proposal"].push_back(pct(m.ceiling_best_proposal[k], m.failures.total));
        }
        c["is_a_bound"] = r.ceiling_is_bound;
      }
    }
    if (task == Task::single_step || task == Task::multi_step || task == Task::object_identification)
      o["class_acc"] = pct(m.class_correct, m.n);
    if (task == Task::maneuver) o["acc"] = pct(m.exact, m.n);
    t[task_name(task)] = o;
  }
  if (!r.shard_timings.empty()) {
    add_shard_timings_json(r, j);
  } else {
    j["mean_query_ms_batch1"] = r.mean_query_ms;
    j["mean_encode_ms"] = r.mean_encode_ms;
    if (r.timing_from_traces) j["timing_from"] = "traces";  // timing_ms as the model wrote it
    else j["peak_rss_mb"] = r.peak_rss_mb;
  }
  if (r.object_shares.proposals > 0) {
    auto& z = j["object_shares"];
    z["proposals"] = r.object_shares.proposals;
    z["proposal_share"] = r.object_shares.proposal_share();
    z["coordinate_questions"] = r.object_shares.questions;
    z["argmax_alpha_share"] = r.object_shares.argmax_share();
    if (r.object_shares.landed() > 0) {  // per task with questions, then over all of them
      auto& l = z["argmax_landing"];
      for (int t = 0; t < kNumTasks; ++t) {
        if (r.object_shares.landed(static_cast<Task>(t)) == 0) continue;
        for (int k = 0; k < kNumArgmaxLandings; ++k)
          l[task_name(static_cast<Task>(t))][argmax_landing_name(static_cast<ArgmaxLanding>(k))] =
              r.object_shares.landing[t][k];
      }
      for (int k = 0; k < kNumArgmaxLandings; ++k)
        l["all"][argmax_landing_name(static_cast<ArgmaxLanding>(k))] = r.object_shares.landed(static_cast<ArgmaxLanding>(k));
    }
    if (r.object_shares.tokens > 0) {
      z["tokens"] = r.object_shares.tokens;
      z["token_share"] = r.object_shares.token_share();
    }
  }
  if (r.shard_count > 1 && r.shard_timings.empty()) add_merge_data_json(r, j);
  return j.dump(2);
}

std::string report_tables(const EvalReport& r) {
  std::ostringstream os;
  char b[256];
  os << "checkpoint " << r.checkpoint << " (" << r.variant << "), split " << r.split << ": " << r.queries
     << " queries on " << r.scans << " scans\n\n";
  if (r.object_shares.proposals > 0) os << "zero-shot readout: " << object_shares_line(r.object_shares) << "\n\n";
  if (r.object_shares.landed() > 0) os << argmax_landing_table(r.object_shares) << "\n";
  os << "| task | n | acc@0.5 m | acc@1 m | acc@2 m | mean error (m) |\n|---|---|---|---|---|---|\n";
  for (Task t : {Task::localization, Task::single_step, Task::multi_step}) {
    const auto& m = r.tasks[static_cast<int>(t)];
    std::snprintf(b, sizeof b, "| %s | %d | %.1f | %.1f | %.1f | %.2f |\n", task_name(t), m.n, pct(m.within[0], m.n),
                  pct(m.within[1], m.n), pct(m.within[2], m.n), m.with_coordinate ? m.sum_error_m / m.with_coordinate : 0.0);
    os << b;
  }
  bool any_prl = false;
  for (Task t : {Task::localization, Task::single_step, Task::multi_step})
    any_prl |= r.tasks[static_cast<int>(t)].failures.total > 0;
  if (any_prl) {  // where PRL lost the queries that missed by more than 0.5 m
    os << "\n| task (PRL) | n | within 0.5 m | proposal miss | retrieval miss (median alpha rank of best P+) | "
          "refinement miss |\n|---|---|---|---|---|---|\n";
    for (Task t : {Task::localization, Task::single_step, Task::multi_step}) {
      const auto& m = r.tasks[static_cast<int>(t)];
      const auto& f = m.failures;
      std::snprintf(b, sizeof b, "| %s | %d | %.1f %% | %.1f %% | %.1f %% (%.0f) | %.1f %% |\n", task_name(t), f.total,
                    pct(f.count(LocFailure::none), f.total), pct(f.count(LocFailure::proposal_miss), f.total),
                    pct(f.count(LocFailure::retrieval_miss), f.total), median(m.best_positive_ranks),
                    pct(f.count(LocFailure::refinement_miss), f.total));
      os << b;
    }
    os << "\n| PRL ceiling: within 0.5 / 1 / 2 m at best | n | model | best beta, this j* | best proposal and beta |"
          "\n|---|---|---|---|---|\n";
    for (Task t : {Task::localization, Task::single_step, Task::multi_step}) {
      const auto& m = r.tasks[static_cast<int>(t)];
      const int n = m.failures.total;
      auto three = [&](const std::array<int, 3>& a) {
        char c[64];
        std::snprintf(c, sizeof c, "%.1f / %.1f / %.1f", pct(a[0], n), pct(a[1], n), pct(a[2], n));
        return std::string(c);
      };
      os << "| " << task_name(t) << " | " << n << " | " << three(m.prl_within) << " | " << three(m.ceiling_given_j_star)
         << " | " << three(m.ceiling_best_proposal) << " |\n";
    }
    if (!r.ceiling_is_bound)
      os << "\nThis model adds a learned offset to p^, which can leave the hull of N_ref: the ceiling "
            "columns measure the hull, not a bound on this model.\n";
  }
  os << "\n| exact match | n | acc (%) |\n|---|---|---|\n";
  auto row = [&](const char* name, int n, int a) {
    std::snprintf(b, sizeof b, "| %s | %d | %.1f |\n", name, n, pct(a, n));
    os << b;
  };
  const auto& oi = r.tasks[static_cast<int>(Task::object_identification)];
  const auto& ss = r.tasks[static_cast<int>(Task::single_step)];
  const auto& ms = r.tasks[static_cast<int>(Task::multi_step)];
  const auto& mv = r.tasks[static_cast<int>(Task::maneuver)];
  row("object identification", oi.n, oi.class_correct);
  row("class, single-step", ss.n, ss.class_correct);
  row("class, multi-step", ms.n, ms.class_correct);
  row("maneuver", mv.n, mv.exact);
  if (!r.shard_timings.empty())
    b[0] = '\0';  // the shards' lines follow below
  else if (r.timing_from_traces)
    std::snprintf(b, sizeof b,
                  "\nmean per-query latency from the traces' timing_ms (lm + prl): %.2f ms; mean new-scan encoding "
                  "(encoder): %.1f ms\n",
                  r.mean_query_ms, r.mean_encode_ms);
  else
    std::snprintf(b, sizeof b,
                  "\nmean per-query latency at batch 1: %.2f ms (scan encoded); mean new-scan encoding: %.1f ms; "
                  "peak memory (VmHWM): %.0f MB\n",
                  r.mean_query_ms, r.mean_encode_ms, r.peak_rss_mb);
  os << b << (r.shard_timings.empty() ? "" : shard_timings_lines(r));
  if (r.skipped_unknown_words || r.skipped_no_scan)
    os << "skipped: " << r.skipped_unknown_words << " records with unknown words, " << r.skipped_no_scan
       << " records whose keyframe is not in the dataroot\n";
  return os.str();
}

}  // namespace model
