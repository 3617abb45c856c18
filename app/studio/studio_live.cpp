// The live model: a side's checkpoint answers the selected record or a typed question, and the
// one-line summary of its last answer printed at start-up.
#include <algorithm>
#include <cstdio>
#include <exception>

#include "app/studio/studio_actions.h"

namespace app {

void run_live(AppState& s, int side, const std::string& question) {
  Side& sd = s.sides[side];
  LiveModel& m = sd.model;
  std::string& err = sd.error;
  auto& out = sd.live;
  auto& out_for = sd.live_for;
  auto& timing = sd.timing;
  err.clear();
  const model::QaRecord* r = selected_record(s);
  const std::string q = question.empty() ? (r ? r->question : std::string()) : question;
  if (q.empty()) {
    err = "select a record or type a question";
    return;
  }
  if (!m.loaded()) {
    err = "no checkpoint loaded on this side (Open... > checkpoint)";
    return;
  }
  try {
    LiveAnswer a = m.answer(s.data.scene, q, question.empty() && r ? r->id : std::string());
    out = std::move(a.trace);
    out_for = question.empty() && r ? r->id : std::string();
    timing = a;
    timing.trace = model::Trace{};
    s.triage.dirty = true;
  } catch (const LiveError& e) {
    err = e.what();
    s.live.unknown_words = e.unknown_words;
  } catch (const std::exception& e) {
    err = e.what();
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
  return line + buf;
}

}  // namespace app
