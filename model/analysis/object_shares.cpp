// Proposal-on-object shares, shared by `eval` and the studio's record panel.
#include "model/analysis/object_shares.h"

#include <cmath>
#include <cstdio>
#include <optional>

#include "model/classes.h"

namespace model {

bool on_annotated_object(const Scene& scene, const Vec2f& xy, double margin) {
  for (const Box& b : scene.boxes)
    if (b.contains_xy(xy[0], xy[1], margin)) return true;
  return false;
}

int argmax_alpha(const Trace& trace) {
  int best = -1;
  for (int j = 0; j < static_cast<int>(trace.proposals.size()); ++j)
    if (best < 0 || trace.proposals[j].alpha > trace.proposals[best].alpha) best = j;
  return best;
}

void add_scan_proposals(const Scene& scene, const Trace& trace, ObjectShares& into) {
  for (const Vec2f& c : trace.token_c) {
    ++into.tokens;
    into.tokens_on_object += on_annotated_object(scene, c);
  }
  for (const TraceProposal& p : trace.proposals) {
    ++into.proposals;
    into.proposals_on_object += on_annotated_object(scene, p.p);
  }
}

namespace {
constexpr const char* kLandingNames[kNumArgmaxLandings] = {"target",      "named",  "same_class",
                                                            "other_class", "not_qa", "nothing"};

// Is `hit` (or, without a box, the point p) the object `o` names?
bool is_object(const std::optional<QaObject>& o, const Box* hit, const Vec2f& p) {
  if (!o) return false;
  if (hit) return !o->annotation_token.empty() && hit->token == o->annotation_token;
  return std::hypot(p[0] - o->xy[0], p[1] - o->xy[1]) <= 2.0;
}
constexpr double kTargetRadiusNoBox = 2.0;  // m: "the target" where its box is unknown (the P+ rule)
}  // namespace

const char* argmax_landing_name(ArgmaxLanding l) { return kLandingNames[static_cast<int>(l)]; }

const char* argmax_landing_words(ArgmaxLanding l) {
  static constexpr const char* kWords[kNumArgmaxLandings] = {
      "on the target",         "on the reference or intermediate", "on another of its class",
      "on another QA class", "on an object of no QA class",        "on no object"};
  return kWords[static_cast<int>(l)];
}

ArgmaxLanding argmax_landing(const Scene& scene, const QaRecord& record, const Box* target_box, const Vec2f& p) {
  const Box* hit = nullptr;
  double best = 0;
  for (const Box& b : scene.boxes) {
    if (!b.contains_xy(p[0], p[1], kObjectShareMargin)) continue;
    const double d = std::hypot(p[0] - b.x, p[1] - b.y);
    if (!hit || d < best) hit = &b, best = d;
  }
  if (record.target) {
    if (target_box ? hit == target_box
                   : std::hypot(p[0] - record.target->xy[0], p[1] - record.target->xy[1]) <= kTargetRadiusNoBox)
      return ArgmaxLanding::target;
  }
  if (is_object(record.reference, hit, p) || is_object(record.intermediate, hit, p)) return ArgmaxLanding::named;
  if (!hit) return ArgmaxLanding::nothing;
  if (hit->cls == ObjectClass::none) return ArgmaxLanding::not_qa;
  return record.target && class_name(hit->cls) == record.target->cls ? ArgmaxLanding::same_class : ArgmaxLanding::other_class;
}

void add_question_argmax(const Scene& scene, const QaRecord& record, const Box* target_box, const Trace& trace,
                         ObjectShares& into) {
  const int j = argmax_alpha(trace);
  if (j < 0) return;
  ++into.questions;
  into.argmax_on_object += on_annotated_object(scene, trace.proposals[j].p);
  if (record.target)
    ++into.landing[static_cast<int>(record.task)]
                  [static_cast<int>(argmax_landing(scene, record, target_box, trace.proposals[j].p))];
}

std::string object_shares_line(const ObjectShares& s) {
  char b[320];
  int n = std::snprintf(b, sizeof b,
                        "proposals on annotated objects (box + 0.5 m): %.1f %% of %d; argmax-alpha proposal on an object: "
                        "%d of %d coordinate questions (%.1f %%)",
                        100.0 * s.proposal_share(), s.proposals, s.argmax_on_object, s.questions,
                        100.0 * s.argmax_share());
  if (s.tokens > 0 && n > 0 && n < static_cast<int>(sizeof b))
    std::snprintf(b + n, sizeof b - n, "; point tokens on objects: %.1f %% of %d", 100.0 * s.token_share(), s.tokens);
  return b;
}

std::string argmax_landing_table(const ObjectShares& s) {
  if (s.landed() == 0) return {};
  std::string out = "| where the argmax-alpha proposal lands | n |";
  for (int k = 0; k < kNumArgmaxLandings; ++k) out += std::string(" ") + argmax_landing_words(static_cast<ArgmaxLanding>(k)) + " |";
  out += "\n|---|---|";
  for (int k = 0; k < kNumArgmaxLandings; ++k) out += "---|";
  out += "\n";
  auto row = [&out](const std::string& name, const int (&l)[kNumArgmaxLandings], int n) {
    if (n == 0) return;
    char b[64];
    out += "| " + name + " | " + std::to_string(n) + " |";
    for (int v : l) {
      std::snprintf(b, sizeof b, " %.1f %% |", 100.0 * v / n);
      out += b;
    }
    out += "\n";
  };
  int all[kNumArgmaxLandings] = {};
  for (int k = 0; k < kNumArgmaxLandings; ++k) all[k] = s.landed(static_cast<ArgmaxLanding>(k));
  for (int t = 0; t < kNumTasks; ++t) row(task_name(static_cast<Task>(t)), s.landing[t], s.landed(static_cast<Task>(t)));
  row("all", all, s.landed());
  return out;
}

}  // namespace model
