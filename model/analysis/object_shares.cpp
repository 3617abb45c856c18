// Proposal-on-object shares, shared by `eval` and the studio's record panel.
#include "model/analysis/object_shares.h"

#include <cmath>
#include <cstdio>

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

void add_question_argmax(const Scene& scene, const Trace& trace, ObjectShares& into) {
  const int j = argmax_alpha(trace);
  if (j < 0) return;
  ++into.questions;
  into.argmax_on_object += on_annotated_object(scene, trace.proposals[j].p);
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

}  // namespace model
