// merge_data in and out of a report's JSON, and the merge of n shard reports.
#include "model/analysis/report_merge.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace model {

namespace {

using ojson = nlohmann::ordered_json;

constexpr LocFailure kLocOrder[] = {LocFailure::none, LocFailure::no_prediction, LocFailure::proposal_miss,
                                    LocFailure::retrieval_miss, LocFailure::refinement_miss};

ojson three(const std::array<int, 3>& a) { return ojson::array({a[0], a[1], a[2]}); }

[[noreturn]] void bad(const std::string& path, const std::string& field, const std::string& expected) {
  throw std::runtime_error(path + ": " + field + ": expected " + expected);
}

const nlohmann::json& need(const nlohmann::json& o, const char* key, const std::string& path,
                           const std::string& where) {
  if (!o.is_object() || !o.contains(key)) bad(path, where + key, "a field (is this a shard report of eval --shard?)");
  return o.at(key);
}

int get_int(const nlohmann::json& o, const char* key, const std::string& path, const std::string& where) {
  const auto& v = need(o, key, path, where);
  if (!v.is_number_integer() || v.get<long long>() < 0) bad(path, where + key, "a non-negative integer");
  return v.get<int>();
}

double get_num(const nlohmann::json& o, const char* key, const std::string& path, const std::string& where) {
  const auto& v = need(o, key, path, where);
  if (!v.is_number()) bad(path, where + key, "a number");
  return v.get<double>();
}

std::array<int, 3> get_three(const nlohmann::json& o, const char* key, const std::string& path,
                             const std::string& where) {
  const auto& v = need(o, key, path, where);
  if (!v.is_array() || v.size() != 3) bad(path, where + key, "an array of 3 integers");
  std::array<int, 3> a{};
  for (int k = 0; k < 3; ++k) {
    if (!v[k].is_number_integer() || v[k].get<long long>() < 0) bad(path, where + key, "an array of 3 integers");
    a[k] = v[k].get<int>();
  }
  return a;
}

std::string shard_name(int i, int n) { return std::to_string(i) + "/" + std::to_string(n); }

}  // namespace

void add_merge_data_json(const EvalReport& r, ojson& j) {
  auto& d = j["merge_data"];
  d["shard"] = shard_name(r.shard_index, r.shard_count);
  d["shard_index"] = r.shard_index;
  d["shard_count"] = r.shard_count;
  d["ceiling_is_bound"] = r.ceiling_is_bound;
  for (int k = 0; k < kNumTasks; ++k) {
    const TaskMetrics& m = r.tasks[k];
    ojson o;
    o["n"] = m.n;
    o["within"] = three(m.within);
    o["no_coordinate"] = m.no_coordinate;
    o["class_correct"] = m.class_correct;
    o["exact"] = m.exact;
    o["with_coordinate"] = m.with_coordinate;
    o["errors_m"] = m.errors_m;  // shortest round-trip doubles: re-summed exactly
    o["failures_total"] = m.failures.total;
    for (LocFailure f : kLocOrder) o["failures_by_loc"].push_back(m.failures.count(f));
    o["failures_class_miss"] = m.failures.class_miss;
    o["best_positive_ranks"] = m.best_positive_ranks;
    o["prl_within"] = three(m.prl_within);
    o["ceiling_given_j_star"] = three(m.ceiling_given_j_star);
    o["ceiling_best_proposal"] = three(m.ceiling_best_proposal);
    d["tasks"][task_name(static_cast<Task>(k))] = o;
  }
  auto& z = d["object_shares"];
  z["proposals"] = r.object_shares.proposals;
  z["proposals_on_object"] = r.object_shares.proposals_on_object;
  z["questions"] = r.object_shares.questions;
  z["argmax_on_object"] = r.object_shares.argmax_on_object;
  z["tokens"] = r.object_shares.tokens;
  z["tokens_on_object"] = r.object_shares.tokens_on_object;
  auto& l = z["argmax_landing"];  // every task, so that a shard without some task still merges
  for (int t = 0; t < kNumTasks; ++t)
    for (int k = 0; k < kNumArgmaxLandings; ++k)
      l[task_name(static_cast<Task>(t))][argmax_landing_name(static_cast<ArgmaxLanding>(k))] = r.object_shares.landing[t][k];
}

void add_shard_timings_json(const EvalReport& r, ojson& j) {
  auto& s = j["shards"];
  s = ojson::array();
  for (const ShardTiming& t : r.shard_timings) {
    ojson o;
    o["shard"] = shard_name(t.index, t.count);
    o["queries"] = t.queries;
    o["scans"] = t.scans;
    o["mean_query_ms_batch1"] = t.mean_query_ms;
    o["mean_encode_ms"] = t.mean_encode_ms;
    o["peak_rss_mb"] = t.peak_rss_mb;
    s.push_back(o);
  }
}

std::string shard_timings_lines(const EvalReport& r) {
  std::ostringstream os;
  os << "\n";
  char b[256];
  for (const ShardTiming& t : r.shard_timings) {
    std::snprintf(b, sizeof b,
                  "shard %d/%d (%d queries, %d scans): mean per-query latency at batch 1: %.2f ms; mean new-scan "
                  "encoding: %.1f ms; peak memory (VmHWM): %.0f MB\n",
                  t.index, t.count, t.queries, t.scans, t.mean_query_ms, t.mean_encode_ms, t.peak_rss_mb);
    os << b;
  }
  return os.str();
}

EvalReport shard_report_from_json(const std::string& text, const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse errors, and numbers beyond a double (1e999)
    throw std::runtime_error(path + ": not JSON (" + std::string(e.what()) + ")");
  }
  if (!j.is_object()) bad(path, "report", "a JSON object");
  EvalReport r;
  for (auto [key, into] : {std::pair<const char*, std::string*>{"checkpoint", &r.checkpoint},
                           {"variant", &r.variant}, {"split", &r.split}}) {
    const auto& v = need(j, key, path, "");
    if (!v.is_string()) bad(path, key, "a string");
    *into = v.get<std::string>();
  }
  if (j.contains("merge_data") && j["merge_data"].is_object() && j["merge_data"].contains("ceiling_is_bound")) {
    const auto& v = j["merge_data"]["ceiling_is_bound"];
    if (!v.is_boolean()) bad(path, "merge_data.ceiling_is_bound", "true or false");
    r.ceiling_is_bound = v.get<bool>();
  }
  r.queries = get_int(j, "queries", path, "");
  r.scans = get_int(j, "scans", path, "");
  r.skipped_unknown_words = get_int(j, "skipped_unknown_words", path, "");
  r.skipped_no_scan = get_int(j, "skipped_no_scan", path, "");
  r.mean_query_ms = get_num(j, "mean_query_ms_batch1", path, "");
  r.mean_encode_ms = get_num(j, "mean_encode_ms", path, "");
  r.peak_rss_mb = get_num(j, "peak_rss_mb", path, "");
  const auto& d = need(j, "merge_data", path, "");
  r.shard_index = get_int(d, "shard_index", path, "merge_data.");
  r.shard_count = get_int(d, "shard_count", path, "merge_data.");
  if (r.shard_count < 1 || r.shard_index >= r.shard_count)
    bad(path, "merge_data.shard_index", "0 <= index < shard_count");
  const auto& tasks = need(d, "tasks", path, "merge_data.");
  for (int k = 0; k < kNumTasks; ++k) {
    const std::string where = std::string("merge_data.tasks.") + task_name(static_cast<Task>(k)) + ".";
    const auto& o = need(tasks, task_name(static_cast<Task>(k)), path, "merge_data.tasks.");
    TaskMetrics& m = r.tasks[k];
    m.n = get_int(o, "n", path, where);
    m.within = get_three(o, "within", path, where);
    m.no_coordinate = get_int(o, "no_coordinate", path, where);
    m.class_correct = get_int(o, "class_correct", path, where);
    m.exact = get_int(o, "exact", path, where);
    m.with_coordinate = get_int(o, "with_coordinate", path, where);
    const auto& errs = need(o, "errors_m", path, where);
    if (!errs.is_array() || static_cast<int>(errs.size()) != m.with_coordinate)
      bad(path, where + "errors_m", "an array of with_coordinate numbers");
    for (const auto& e : errs) {
      if (!e.is_number() || !(e.get<double>() >= 0)) bad(path, where + "errors_m", "non-negative numbers");
      m.errors_m.push_back(e.get<double>());
      m.sum_error_m += m.errors_m.back();
    }
    m.failures.total = get_int(o, "failures_total", path, where);
    const auto& by_loc = need(o, "failures_by_loc", path, where);
    if (!by_loc.is_array() || by_loc.size() != std::size(kLocOrder))
      bad(path, where + "failures_by_loc", "an array of " + std::to_string(std::size(kLocOrder)) + " integers");
    for (size_t i = 0; i < std::size(kLocOrder); ++i) {
      if (!by_loc[i].is_number_integer() || by_loc[i].get<long long>() < 0)
        bad(path, where + "failures_by_loc", "non-negative integers");
      m.failures.by_loc[static_cast<int>(kLocOrder[i])] = by_loc[i].get<int>();
    }
    m.failures.class_miss = get_int(o, "failures_class_miss", path, where);
    const auto& ranks = need(o, "best_positive_ranks", path, where);
    if (!ranks.is_array()) bad(path, where + "best_positive_ranks", "an array of integers");
    for (const auto& x : ranks) {
      if (!x.is_number_integer()) bad(path, where + "best_positive_ranks", "integers");
      m.best_positive_ranks.push_back(x.get<int>());
    }
    m.prl_within = get_three(o, "prl_within", path, where);
    m.ceiling_given_j_star = get_three(o, "ceiling_given_j_star", path, where);
    m.ceiling_best_proposal = get_three(o, "ceiling_best_proposal", path, where);
  }
  const auto& z = need(d, "object_shares", path, "merge_data.");
  r.object_shares.proposals = get_int(z, "proposals", path, "merge_data.object_shares.");
  r.object_shares.proposals_on_object = get_int(z, "proposals_on_object", path, "merge_data.object_shares.");
  r.object_shares.questions = get_int(z, "questions", path, "merge_data.object_shares.");
  r.object_shares.argmax_on_object = get_int(z, "argmax_on_object", path, "merge_data.object_shares.");
  // Reports written before the token share existed have none: counted as no tokens.
  if (z.contains("tokens")) {
    r.object_shares.tokens = get_int(z, "tokens", path, "merge_data.object_shares.");
    r.object_shares.tokens_on_object = get_int(z, "tokens_on_object", path, "merge_data.object_shares.");
  }
  // ... nor where the argmax landed: counted as no question with a target.
  if (z.contains("argmax_landing")) {
    for (int t = 0; t < kNumTasks; ++t) {
      const char* task = task_name(static_cast<Task>(t));
      const std::string where = std::string("merge_data.object_shares.argmax_landing.") + task + ".";
      const auto& l = need(z.at("argmax_landing"), task, path, "merge_data.object_shares.argmax_landing.");
      for (int k = 0; k < kNumArgmaxLandings; ++k)
        r.object_shares.landing[t][k] = get_int(l, argmax_landing_name(static_cast<ArgmaxLanding>(k)), path, where);
    }
  }
  return r;
}

EvalReport merge_shard_reports(const std::vector<EvalReport>& shards, const std::vector<std::string>& paths) {
  if (shards.empty()) throw std::runtime_error("merge-reports: no shard reports given");
  const EvalReport& first = shards[0];
  const int n = first.shard_count;
  std::vector<int> by_index(n, -1);
  for (size_t s = 0; s < shards.size(); ++s) {
    const EvalReport& r = shards[s];
    const std::string& p = paths[s];
    if (r.shard_count != n)
      throw std::runtime_error(p + ": shard " + shard_name(r.shard_index, r.shard_count) + " is not of the " +
                               std::to_string(n) + " shards of " + paths[0]);
    if (r.checkpoint != first.checkpoint || r.variant != first.variant || r.split != first.split)
      throw std::runtime_error(p + ": checkpoint/variant/split '" + r.checkpoint + "' (" + r.variant + "), " + r.split +
                               " differ from " + paths[0] + "'s '" + first.checkpoint + "' (" + first.variant +
                               "), " + first.split);
    if (by_index[r.shard_index] >= 0)
      throw std::runtime_error(p + ": shard " + shard_name(r.shard_index, n) + " was already given as " +
                               paths[by_index[r.shard_index]]);
    by_index[r.shard_index] = static_cast<int>(s);
  }
  for (int i = 0; i < n; ++i)
    if (by_index[i] < 0) throw std::runtime_error("merge-reports: shard " + shard_name(i, n) + " is missing");
  EvalReport m;
  m.checkpoint = first.checkpoint;
  m.variant = first.variant;
  m.split = first.split;
  m.ceiling_is_bound = first.ceiling_is_bound;
  m.shard_count = n;
  for (int i = 0; i < n; ++i) {  // in shard order: the unsharded run's order of scans
    const EvalReport& r = shards[by_index[i]];
    m.queries += r.queries;
    m.scans += r.scans;
    m.skipped_unknown_words += r.skipped_unknown_words;
    m.skipped_no_scan += r.skipped_no_scan;
    for (int k = 0; k < kNumTasks; ++k) {
      TaskMetrics& a = m.tasks[k];
      const TaskMetrics& b = r.tasks[k];
      a.n += b.n;
      a.no_coordinate += b.no_coordinate;
      a.class_correct += b.class_correct;
      a.exact += b.exact;
      a.with_coordinate += b.with_coordinate;
      for (double e : b.errors_m) {
        a.sum_error_m += e;
        a.errors_m.push_back(e);
      }
      a.failures.total += b.failures.total;
      for (int f = 0; f < kNumLocFailures; ++f) a.failures.by_loc[f] += b.failures.by_loc[f];
      a.failures.class_miss += b.failures.class_miss;
      a.best_positive_ranks.insert(a.best_positive_ranks.end(), b.best_positive_ranks.begin(),
                                   b.best_positive_ranks.end());
      for (int t = 0; t < 3; ++t) {
        a.within[t] += b.within[t];
        a.prl_within[t] += b.prl_within[t];
        a.ceiling_given_j_star[t] += b.ceiling_given_j_star[t];
        a.ceiling_best_proposal[t] += b.ceiling_best_proposal[t];
      }
    }
    m.object_shares.proposals += r.object_shares.proposals;
    m.object_shares.proposals_on_object += r.object_shares.proposals_on_object;
    m.object_shares.questions += r.object_shares.questions;
    m.object_shares.argmax_on_object += r.object_shares.argmax_on_object;
    m.object_shares.tokens += r.object_shares.tokens;
    m.object_shares.tokens_on_object += r.object_shares.tokens_on_object;
    for (int t = 0; t < kNumTasks; ++t)
      for (int k = 0; k < kNumArgmaxLandings; ++k) m.object_shares.landing[t][k] += r.object_shares.landing[t][k];
    m.shard_timings.push_back({r.shard_index, n, r.queries, r.scans, r.mean_query_ms, r.mean_encode_ms, r.peak_rss_mb});
  }
  return m;
}

}  // namespace model
