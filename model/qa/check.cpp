// One record against the rules, rule by rule in the order of docs/qa_rules.md, so that each
// problem is named by the rule it breaks.
#include "model/qa/check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "model/qa/pair_rule.h"
#include "model/qa/tasks.h"

namespace model {

namespace {

std::string num(double v, int prec = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", prec, v);
  return buf;
}

std::optional<QaRelation> relation_from_name(const std::string& s) {
  for (QaRelation r : kRelations)
    if (s == relation_name(r)) return r;
  return std::nullopt;
}

std::optional<QaManeuver> maneuver_from_name(const std::string& s) {
  for (int i = 0; i < kNumManeuvers; ++i)
    if (s == maneuver_name(static_cast<QaManeuver>(i))) return static_cast<QaManeuver>(i);
  return std::nullopt;
}

struct Checker {
  const Scene& scene;
  const QaRecord& rec;
  EligibleSet e;
  std::map<std::string, int> by_token;
  std::vector<std::string> errs;
  std::optional<PairTable> table;

  Checker(const Scene& s, const QaRecord& r) : scene(s), rec(r), e(eligible_objects(s)) {
    for (int i = 0; i < e.size(); ++i) by_token[scene.boxes[e.box[i]].token] = i;
  }

  const Box& box(int i) const { return scene.boxes[e.box[i]]; }
  // An object in words, as the questions name it: "the car at (3.25, 10.50)".
  std::string describe(int i) const {
    return "the " + std::string(class_name(e.cls[i])) + " at " + format_xy(e.x[i], e.y[i]);
  }
  const PairTable& pairs() {
    if (!table) table = build_pair_table(e);
    return *table;
  }

  // The eligible object a record field names, or -1 (with the reason added).
  int object(const std::optional<QaObject>& v, const char* field) {
    if (!v) {
      errs.push_back(std::string(field) + " missing");
      return -1;
    }
    auto it = by_token.find(v->annotation_token);
    if (it == by_token.end()) {
      errs.push_back(std::string(field) + ", the " + v->cls + " at " + format_xy(v->xy[0], v->xy[1]) +
                     ", is not an eligible object of this keyframe (annotation '" + v->annotation_token + "')");
      return -1;
    }
    const Box& b = box(it->second);
    if (std::fabs(v->xy[0] - b.x) > 1e-2 || std::fabs(v->xy[1] - b.y) > 1e-2)
      errs.push_back(std::string(field) + ".xy (" + num(v->xy[0]) + ", " + num(v->xy[1]) +
                     ") is not the box centre (" + num(b.x) + ", " + num(b.y) + ")");
    if (v->cls != class_name(b.cls))
      errs.push_back(std::string(field) + ".class " + v->cls + " but the box is " + std::string(class_name(b.cls)));
    return it->second;
  }

  void want_text(const std::string& what, const std::string& got, const std::string& want) {
    if (got != want) errs.push_back(what + " '" + got + "', want '" + want + "'");
  }

  // "(reference, front) is not a valid pair: ambiguity (...)" style reason, or "".
  std::string pair_problem(int r, QaRelation d, int expect, const char* step, const char* role) {
    const PairResult& p = pairs().at(r, d);
    const std::string which = std::string(step) + relation_name(d) + ")";
    if (!p.valid()) {
      std::string why = pair_reject_name(p.reject);
      if (p.reject == PairReject::ambiguity)
        why += " (2nd candidate " + num(p.dist2, 2) + " m vs " + num(p.dist1, 2) + " m)";
      else if (p.other >= 0)
        why += " (" + describe(p.other) + ")";
      return which + " is not a valid pair: " + why;
    }
    if (p.target != expect) return std::string("the ") + role + " should be " + describe(p.target);
    return "";
  }

  void localization() {
    const int t = object(rec.target, "target");
    if (t < 0) return;
    std::vector<std::pair<double, int>> same;
    for (int i = 0; i < e.size(); ++i)
      if (e.cls[i] == e.cls[t]) same.push_back({std::hypot(e.x[i], e.y[i]), i});
    std::stable_sort(same.begin(), same.end(), [](auto& a, auto& b) { return a.first < b.first; });
    const std::string cls(class_name(e.cls[t]));
    if (same[0].second != t) errs.push_back("target is not the nearest " + cls);
    if (same.size() > 1 && same[1].first - same[0].first < kQaLocMargin)
      errs.push_back("ambiguous nearest " + cls + " (" + num(same[0].first, 2) + " vs " + num(same[1].first, 2) +
                     " m)");
    want_text("question", rec.question, localization_question(e.cls[t]));
    want_text("answer", rec.answer, "<loc>");
  }

  void identification() {
    const int t = object(rec.target, "target");
    if (t < 0) return;
    if (!rec.query_xy) errs.push_back("query_xy missing");
    else if (std::fabs((*rec.query_xy)[0] - quantize_coord(e.x[t])) > 1e-6 ||
             std::fabs((*rec.query_xy)[1] - quantize_coord(e.y[t])) > 1e-6)
      errs.push_back("query_xy (" + num((*rec.query_xy)[0], 2) + ", " + num((*rec.query_xy)[1], 2) +
                     ") is not the quantized centre");
    for (int o = 0; o < e.size(); ++o) {
      const double d = bev_dist(e.x[o], e.y[o], e.x[t], e.y[t]);
      if (o != t && d < kQaIsolationRadius) {
        errs.push_back("not isolated: " + describe(o) + " within " + num(d, 2) + " m");
        break;
      }
    }
    want_text("question", rec.question, identification_question(e.x[t], e.y[t]));
    want_text("answer", rec.answer, std::string(class_name(e.cls[t])));
  }

  void steps() {
    const bool single = rec.task == Task::single_step;
    const int r = object(rec.reference, "reference");
    const int t = object(rec.target, "target");
    const size_t want_n = single ? 1 : 2;
    std::vector<QaRelation> rels;
    for (const std::string& s : rec.relations)
      if (auto rel = relation_from_name(s)) rels.push_back(*rel);
    if (rec.relations.size() != want_n || rels.size() != want_n) {
      std::string list;
      for (const std::string& s : rec.relations) list += (list.empty() ? "" : ", ") + s;
      errs.push_back("relations [" + list + "]: want " + std::to_string(want_n) +
                     " of front, back, left, right");
      return;
    }
    if (r < 0 || t < 0) return;
    std::string want_q;
    if (single) {
      std::string p = pair_problem(r, rels[0], t, "(reference, ", "target");
      if (!p.empty()) errs.push_back(p);
      want_q = single_step_question(rels[0], e.cls[r], e.x[r], e.y[r]);
    } else {
      const int m = object(rec.intermediate, "intermediate");
      want_q = multi_step_question(rels[0], rels[1], e.cls[r], e.x[r], e.y[r]);
      if (m >= 0) {
        std::string p = pair_problem(r, rels[0], m, "step 1 (reference, ", "intermediate");
        if (!p.empty()) errs.push_back(p);
        p = pair_problem(m, rels[1], t, "step 2 (intermediate, ", "target");
        if (!p.empty()) errs.push_back(p);
        if (t == r) errs.push_back("target is the reference");
        if (rels[1] == opposite(rels[0])) errs.push_back("second relation is the opposite of the first");
      }
    }
    want_text("question", rec.question, want_q);
    want_text("answer", rec.answer, std::string(class_name(e.cls[t])) + " <loc>");
  }

  void maneuver() {
    const std::optional<QaManeuver> m = rec.maneuver ? maneuver_from_name(*rec.maneuver) : std::nullopt;
    if (!m) {
      errs.push_back("maneuver '" + rec.maneuver.value_or("null") + "': want straight, left or right");
      return;
    }
    const bool want = maneuver_feasible(e, *m);
    if (!rec.feasible || *rec.feasible != want)
      errs.push_back(std::string("feasible ") + (rec.feasible ? (*rec.feasible ? "true" : "false") : "null") +
                     ", geometry says " + (want ? "true" : "false"));
    want_text("question", rec.question, maneuver_question(*m));
    want_text("answer", rec.answer, rec.feasible && *rec.feasible ? "yes" : "no");
  }
};

}  // namespace

std::vector<std::string> check_qa_record(const Scene& scene, const QaRecord& record) {
  if (record.sample_token != scene.sample_token)
    return {"sample_token " + record.sample_token + " is not this scene's " + scene.sample_token};
  Checker c(scene, record);
  if (!scene.lidar_path.empty() && record.lidar_path != scene.lidar_path)
    c.errs.push_back("lidar_path '" + record.lidar_path + "' is not the keyframe's '" + scene.lidar_path + "'");
  switch (record.task) {
    case Task::localization: c.localization(); break;
    case Task::object_identification: c.identification(); break;
    case Task::single_step:
    case Task::multi_step: c.steps(); break;
    case Task::maneuver: c.maneuver(); break;
  }
  return c.errs;
}

}  // namespace model
