// Evaluation loop (scan by scan, questions answered one at a time) and its report.
#include "model/net/evaluator.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <algorithm>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "model/analysis/query_metrics.h"
#include "model/dataset.h"

namespace model {

double peak_rss_mb() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

namespace {

void score(const QaRecord& r, const Trace& tr, const QueryMetrics& q, TaskMetrics& m) {
  ++m.n;
  if (is_coordinate_task(r.task)) {
    if (q.error_m) {
      m.sum_error_m += *q.error_m;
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
void classify(const QaRecord& r, const Trace& tr, const QueryMetrics& q, const Scene& sc, double r_agg,
              TaskMetrics& m) {
  if (!is_coordinate_task(r.task) || !r.target || tr.j_star < 0) return;
  const FailureAnalysis fa = classify_failure(r, tr, find_box(sc, r.target->annotation_token));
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

EvalReport evaluate(InferenceSession& session, std::vector<Scene>& scenes, const std::vector<QaRecord>& records,
                    const EvalOptions& opt) {
  EvalReport rep;
  rep.checkpoint = session.checkpoint_path();
  rep.variant = variant_name(session.variant());
  rep.split = opt.split;
  std::map<std::string, Scene*> by_token;
  for (auto& s : scenes) by_token[s.sample_token] = &s;
  std::map<std::string, std::vector<const QaRecord*>> per_scan;
  int taken = 0;
  for (const auto& r : records) {
    if (opt.split != "all" && r.split != opt.split) continue;
    if (opt.limit > 0 && taken >= opt.limit) break;
    if (!by_token.count(r.sample_token)) { ++rep.skipped_no_scan; continue; }
    per_scan[r.sample_token].push_back(&r);
    ++taken;
  }
  std::vector<Trace> traces;
  double sum_q = 0, sum_e = 0;
  int done = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto& [token, recs] : per_scan) {
    Scene& sc = *by_token[token];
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
      const QueryMetrics q = compute_query_metrics(*r, &tr);
      TaskMetrics& m = rep.tasks[static_cast<int>(r->task)];
      score(*r, tr, q, m);
      classify(*r, tr, q, sc, session.config().r_agg, m);
      if (!opt.traces_path.empty()) traces.push_back(std::move(tr));
      ++done;
    }
    if (!opt.quiet && (rep.scans % 50 == 0)) {
      double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("eval: %d scans, %d queries, %.1f queries/s\n", rep.scans, done, done / std::max(1e-9, el));
      std::fflush(stdout);
    }
  }
  rep.mean_query_ms = rep.queries ? sum_q / rep.queries : 0;
  rep.mean_encode_ms = rep.scans ? sum_e / rep.scans : 0;
  rep.peak_rss_mb = peak_rss_mb();
  if (!opt.traces_path.empty()) write_traces_jsonl(opt.traces_path, traces);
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
      }
    }
    if (task == Task::single_step || task == Task::multi_step || task == Task::object_identification)
      o["class_acc"] = pct(m.class_correct, m.n);
    if (task == Task::maneuver) o["acc"] = pct(m.exact, m.n);
    t[task_name(task)] = o;
  }
  j["mean_query_ms_batch1"] = r.mean_query_ms;
  j["mean_encode_ms"] = r.mean_encode_ms;
  j["peak_rss_mb"] = r.peak_rss_mb;
  return j.dump(2);
}

std::string report_tables(const EvalReport& r) {
  std::ostringstream os;
  char b[256];
  os << "checkpoint " << r.checkpoint << " (" << r.variant << "), split " << r.split << ": " << r.queries
     << " queries on " << r.scans << " scans\n\n";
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
  std::snprintf(b, sizeof b,
                "\nmean per-query latency at batch 1: %.2f ms (scan encoded); mean new-scan encoding: %.1f ms; "
                "peak memory (VmHWM): %.0f MB\n",
                r.mean_query_ms, r.mean_encode_ms, r.peak_rss_mb);
  os << b;
  if (r.skipped_unknown_words || r.skipped_no_scan)
    os << "skipped: " << r.skipped_unknown_words << " records with unknown words, " << r.skipped_no_scan
       << " records whose keyframe is not in the dataroot\n";
  return os.str();
}

}  // namespace model
