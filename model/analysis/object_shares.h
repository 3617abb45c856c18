// Zero-shot readout on any dataroot: do the network's proposals land on annotated objects?
// The share of proposal centres inside any annotated box (any category, QA-ignored ones
// included) enlarged by 0.5 m, and the same for the argmax-alpha proposal of each
// coordinate question. On a world the model has not seen, a drop shows here first.
#pragma once

#include <string>

#include "model/qa_record.h"
#include "model/scene.h"
#include "model/trace.h"

namespace model {

constexpr double kObjectShareMargin = 0.5;  // m added to each side of the box footprint

// Is the BEV point inside any box of the scene grown by `margin` on each side?
bool on_annotated_object(const Scene& scene, const Vec2f& xy, double margin = kObjectShareMargin);

// Index of the proposal with the largest alpha (first one on ties), -1 when there is none.
int argmax_alpha(const Trace& trace);

// Where a coordinate question's argmax-alpha proposal lands, by the box (grown by 0.5 m) that
// holds its centre, the one with the nearest centre where several do.
enum class ArgmaxLanding {
  target,       // the target's own box (the target within 2.0 m where its box is unknown)
  named,        // the reference or intermediate object the question names (relational tasks):
                // the model stopped on a hop instead of going on to the target
  same_class,   // another object of the target's class (e.g. a farther car for "closest car")
  other_class,  // an object of another of the 8 QA classes: a class confusion
  not_qa,       // an annotated object of no QA class (barrier, traffic cone, ...)
  nothing,      // no annotated object
};
constexpr int kNumArgmaxLandings = 6;
const char* argmax_landing_name(ArgmaxLanding l);  // "target", "same_class", ...
// The landing in words, as the report's table heads it and the studio says it: "on the target",
// "on another QA class", ...
const char* argmax_landing_words(ArgmaxLanding l);

// `target_box` is the scene box of the record's target, or null where unknown.
ArgmaxLanding argmax_landing(const Scene& scene, const QaRecord& record, const Box* target_box, const Vec2f& p);

struct ObjectShares {
  int tokens = 0, tokens_on_object = 0;        // over scans: the point tokens the LM and PRL see
  int proposals = 0, proposals_on_object = 0;  // over scans: every proposal of one trace per scan
  int questions = 0, argmax_on_object = 0;     // coordinate questions with proposals
  // Of those questions with a target, by task and ArgmaxLanding (indices: the enums' values).
  int landing[kNumTasks][kNumArgmaxLandings] = {};
  int landed(ArgmaxLanding l) const {  // over every task
    int n = 0;
    for (const auto& t : landing) n += t[static_cast<int>(l)];
    return n;
  }
  int landed(Task t) const {  // every landing of one task
    int n = 0;
    for (int v : landing[static_cast<int>(t)]) n += v;
    return n;
  }
  int landed() const {
    int n = 0;
    for (int t = 0; t < kNumTasks; ++t) n += landed(static_cast<Task>(t));
    return n;
  }
  double token_share() const { return tokens ? double(tokens_on_object) / tokens : 0.0; }
  double proposal_share() const { return proposals ? double(proposals_on_object) / proposals : 0.0; }
  double argmax_share() const { return questions ? double(argmax_on_object) / questions : 0.0; }
};

// Adds one scan's point tokens and proposals (from any of its traces: neither depends on the
// question) to `into`. The token share says whether a low proposal share is lost at token
// selection (the segmentation head) or at the proposal scores a_i.
void add_scan_proposals(const Scene& scene, const Trace& trace, ObjectShares& into);
// Adds one coordinate question's argmax-alpha proposal to `into` (and where it landed, when the
// record names a target; `target_box` as in argmax_landing).
void add_question_argmax(const Scene& scene, const QaRecord& record, const Box* target_box, const Trace& trace,
                         ObjectShares& into);

// "proposals on annotated objects (box + 0.5 m): 21.0 % of 96; argmax-alpha proposal on an
// object: 3 of 9 coordinate questions (33.3 %); point tokens on objects: 18.0 % of 384"
std::string object_shares_line(const ObjectShares& s);
// Where the argmax-alpha proposals landed, as a Markdown table: a row per coordinate task with
// questions, then all of them, each with its count and the share of each ArgmaxLanding; empty
// when no question had a target.
std::string argmax_landing_table(const ObjectShares& s);

}  // namespace model
