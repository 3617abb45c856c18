// Zero-shot readout on any dataroot: do the network's proposals land on annotated objects?
// The share of proposal centres inside any annotated box (any category, QA-ignored ones
// included) enlarged by 0.5 m, and the same for the argmax-alpha proposal of each
// coordinate question. On a world the model has not seen, a drop shows here first.
#pragma once

#include <string>

#include "model/scene.h"
#include "model/trace.h"

namespace model {

constexpr double kObjectShareMargin = 0.5;  // m added to each side of the box footprint

// Is the BEV point inside any box of the scene grown by `margin` on each side?
bool on_annotated_object(const Scene& scene, const Vec2f& xy, double margin = kObjectShareMargin);

// Index of the proposal with the largest alpha (first one on ties), -1 when there is none.
int argmax_alpha(const Trace& trace);

struct ObjectShares {
  int tokens = 0, tokens_on_object = 0;        // over scans: the point tokens the LM and PRL see
  int proposals = 0, proposals_on_object = 0;  // over scans: every proposal of one trace per scan
  int questions = 0, argmax_on_object = 0;     // coordinate questions with proposals
  double token_share() const { return tokens ? double(tokens_on_object) / tokens : 0.0; }
  double proposal_share() const { return proposals ? double(proposals_on_object) / proposals : 0.0; }
  double argmax_share() const { return questions ? double(argmax_on_object) / questions : 0.0; }
};

// Adds one scan's point tokens and proposals (from any of its traces: neither depends on the
// question) to `into`. The token share says whether a low proposal share is lost at token
// selection (the segmentation head) or at the proposal scores a_i.
void add_scan_proposals(const Scene& scene, const Trace& trace, ObjectShares& into);
// Adds one coordinate question's argmax-alpha proposal to `into`.
void add_question_argmax(const Scene& scene, const Trace& trace, ObjectShares& into);

// "proposals on annotated objects (box + 0.5 m): 21.0 % of 96; argmax-alpha proposal on an
// object: 3 of 9 coordinate questions (33.3 %); point tokens on objects: 18.0 % of 384"
std::string object_shares_line(const ObjectShares& s);

}  // namespace model
