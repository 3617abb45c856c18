// The live model: a side's source (checkpoint or backend, on its worker thread) answers the
// selected record or a typed question; results are taken in once a frame, and the one-line
// summary of the last answer is printed.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>

#include "app/studio/studio_actions.h"

namespace app {

namespace {

// What a finished job changes: the side's answer or error, the status line.
void apply_live_result(AppState& s, int side, LiveResult r) {
  Side& sd = s.sides[side];
  if (r.kind != LiveJobKind::answer) {
    sd.error = r.error;
    s.status = r.error.empty() ? std::string("live ") + side_name(side) + ": " + r.description + " ready" : r.error;
    return;
  }
  sd.error = r.error;
  s.live.unknown_words = r.unknown_words;
  if (!r.error.empty()) s.status = std::string("live ") + side_name(side) + ": " + r.error;
  if (!r.answer) return;
  sd.live = std::move(r.answer->trace);
  sd.live_for = r.for_id;
  sd.timing = std::move(*r.answer);
  sd.timing.trace = model::Trace{};
  s.triage.dirty = true;
}

}  // namespace

void open_backend_action(AppState& s, int side, const std::string& command) {
  Side& sd = s.sides[side];
  sd.error.clear();
  BackendOptions o;
  o.command = command;
  o.timeout = std::chrono::milliseconds(static_cast<long long>(s.args.backend_timeout * 1000.0 + 0.5));
  sd.worker = std::make_unique<LiveWorker>(make_backend_source(std::move(o)));
  LiveJob start;
  start.kind = LiveJobKind::start;
  sd.worker->submit(std::move(start));
  if (side > 0) s.live.compare = true;
  s.status = std::string("live ") + side_name(side) + ": starting " + sd.worker->description();
}

void restart_backend_action(AppState& s, int side) {
  Side& sd = s.sides[side];
  if (!sd.worker || !sd.worker->restartable()) return;
  sd.worker->restart();
  sd.error.clear();
  s.status = std::string("live ") + side_name(side) + ": restarting " + sd.worker->description();
}

void run_live(AppState& s, int side, const std::string& question) {
  Side& sd = s.sides[side];
  sd.error.clear();
  const model::QaRecord* r = selected_record(s);
  const std::string q = question.empty() ? (r ? r->question : std::string()) : question;
  if (q.empty()) {
    sd.error = "select a record or type a question";
    return;
  }
  if (!sd.worker) {
    sd.error = "nothing runs live on this side (Open... > checkpoint, or --backend CMD)";
    return;
  }
  LiveJob job;
  job.kind = LiveJobKind::answer;
  job.scene = s.data.scene;
  job.question = q;
  job.qa_id = question.empty() && r ? r->id : std::string();
  job.for_id = job.qa_id;
  sd.worker->submit(std::move(job));
}

bool poll_live(AppState& s) {
  bool any = false;
  for (int side = 0; side < kNumSides; ++side) {
    if (!s.sides[side].worker) continue;
    while (auto r = s.sides[side].worker->poll()) {
      const bool answer = r->kind == LiveJobKind::answer;
      apply_live_result(s, side, std::move(*r));
      std::fprintf(stderr, "%s\n", answer ? live_summary(s, side).c_str() : s.status.c_str());
      any = true;
    }
  }
  return any;
}

void wait_live(AppState& s, int side) {
  if (!s.sides[side].worker) return;
  while (auto r = s.sides[side].worker->wait()) {
    const bool answer = r->kind == LiveJobKind::answer;
    apply_live_result(s, side, std::move(*r));
    if (!answer) s.startup_log.push_back(s.status);
  }
}

std::string live_summary(const AppState& s, int side) {
  const Side& sd = s.sides[side];
  const std::string who = std::string("live ") + side_name(side);
  const std::string& err = sd.error;
  if (!err.empty()) {
    std::string line = who + ": " + err;
    if (!s.live.unknown_words.empty()) {
      line += "; unknown words:";
      for (const auto& w : s.live.unknown_words) line += " '" + w + "'";
    }
    return line;
  }
  const auto& t = sd.live;
  if (!t) return who + ": no answer yet";
  const auto& for_id = sd.live_for;
  const LiveAnswer& timing = sd.timing;
  char buf[160];
  std::string line = who + " on " + (for_id.empty() ? std::string("the typed question") : for_id) + ": answer '" +
                     t->answer_text + "'";
  if (t->pred_class) line += ", class " + *t->pred_class;
  if (t->pred_xy) {
    std::snprintf(buf, sizeof buf, ", p^ = (%.2f, %.2f)", (*t->pred_xy)[0], (*t->pred_xy)[1]);
    line += buf;
  }
  float amax = 0;
  for (const auto& p : t->proposals) amax = std::max(amax, p.alpha);
  std::snprintf(buf, sizeof buf, "; %zu proposals (alpha max %.3f, j* = %d), |N_ref| = %zu (beta), %zu point tokens (a_i)",
                t->proposals.size(), amax, t->j_star, t->beta_index.size(), t->token_a.size());
  line += buf;
  std::snprintf(buf, sizeof buf, "; encode %s%.1f ms, answer %.1f ms", timing.encoding_cached ? "(cached) " : "",
                timing.encode_ms, timing.answer_ms);
  line += buf;
  if (!timing.snapped.empty()) {
    line += "; snapped to the 0.25 m grid:";
    for (const auto& c : timing.snapped) line += " " + c;
  }
  return line;
}

}  // namespace app
