// Proposal-on-object shares, shared by `eval` and the studio's record panel.
#include "model/analysis/object_shares.h"

#include <cmath>
#include <cstdio>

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
constexpr const char* kLandingNames[kNumArgmaxLandings] = {"target", "same_class", "other_class", "not_qa", "nothing"};
constexpr double kTargetRadiusNoBox = 2.0;  // m: "the target" where its box is unknown (the P+ rule)
}  // namespace

const char* argmax_landing_name(ArgmaxLanding l) { return kLandingNames[static_cast<int>(l)]; }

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
  if (record.target) ++into.landing[static_cast<int>(argmax_landing(scene, record, target_box, trace.proposals[j].p))];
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

std::string argmax_landing_line(const ObjectShares& s) {
  const int n = s.landed();
  if (n == 0) return {};
  const int* l = s.landing;
  char b[400];
  std::snprintf(b, sizeof b,
                "argmax-alpha proposal of %d coordinate questions with a target: on the target %d (%.1f %%), on another "
                "of its class %d, on another QA class %d, on an object of no QA class %d, on no object %d",
                n, l[0], 100.0 * l[0] / n, l[1], l[2], l[3], l[4]);
  return b;
}

}  // namespace model
