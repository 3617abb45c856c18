// Task rules and record templates (docs/qa_rules.md section 5). Templates are exact strings:
// {class} keeps its underscore, coordinates are q(v) with two decimals.
#include "model/qa/tasks.h"

#include <cmath>
#include <string>

namespace model {

namespace {

QaObject qa_object(const Scene& s, const EligibleSet& e, int i) {
  const Box& b = s.boxes[e.box[i]];
  QaObject o;
  o.cls = std::string(class_name(b.cls));
  o.xy = {b.x, b.y};
  o.annotation_token = b.token;
  return o;
}

QaRecord base_record(const Scene& s, Task task, int k) {
  QaRecord r;
  r.id = s.sample_token + "/" + task_name(task) + "/" + std::to_string(k);
  r.dataset = s.dataset;
  r.split = s.split;
  r.sample_token = s.sample_token;
  r.lidar_path = s.lidar_path;
  r.task = task;
  return r;
}

std::string cls_str(ObjectClass c) { return std::string(class_name(c)); }

}  // namespace

std::vector<int> localization_targets(const EligibleSet& e, QaFilterCounts* counts) {
  // Nearest and 2nd-nearest instance of each class to the origin (the sensor).
  int best[kNumClasses], n_of[kNumClasses] = {};
  double d1[kNumClasses], d2[kNumClasses];
  for (int i = 0; i < e.size(); ++i) {
    const int c = class_index(e.cls[i]);
    const double d = std::hypot(e.x[i], e.y[i]);
    if (n_of[c] == 0 || d < d1[c]) {
      d2[c] = n_of[c] == 0 ? INFINITY : d1[c];
      d1[c] = d;
      best[c] = i;
    } else if (d < d2[c]) {
      d2[c] = d;
    }
    ++n_of[c];
  }
  std::vector<int> out;
  for (int c = 0; c < kNumClasses; ++c) {
    if (n_of[c] == 0) continue;
    if (counts) ++counts->loc_classes;
    if (n_of[c] >= 2 && d2[c] - d1[c] < kQaLocMargin) {
      if (counts) ++counts->loc_ambiguity;
      continue;
    }
    out.push_back(best[c]);
  }
  return out;
}

std::vector<int> identification_targets(const EligibleSet& e, const PairTable& tab, QaFilterCounts* counts) {
  std::vector<int> out;
  for (int i = 0; i < e.size(); ++i) {
    if (counts) ++counts->objid_objects;
    if (tab.isolated[i]) out.push_back(i);
    else if (counts) ++counts->objid_crowding;
  }
  return out;
}

bool maneuver_feasible(const EligibleSet& e, QaManeuver m) {
  const Corridor c = corridor(m);
  for (const Footprint& f : e.footprint)
    if (footprint_hits_rect(f, c)) return false;
  return true;
}

bool maneuver_feasible(const Scene& scene, QaManeuver m) {
  const Corridor c = corridor(m);
  for (const Box& b : scene.boxes)
    if (is_eligible(b) && footprint_hits_rect(make_footprint(b.x, b.y, b.l, b.w, b.yaw), c)) return false;
  return true;
}

std::string localization_question(ObjectClass c) {
  return "Where is the closest " + cls_str(c) + " to the ego vehicle?";
}

std::string identification_question(double x, double y) { return "What object is at " + format_xy(x, y) + "?"; }

std::string single_step_question(QaRelation d, ObjectClass ref, double rx, double ry) {
  return std::string("What is ") + relation_text(d) + " the " + cls_str(ref) + " at " + format_xy(rx, ry) + "?";
}

std::string multi_step_question(QaRelation d1, QaRelation d2, ObjectClass ref, double rx, double ry) {
  return std::string("What is ") + relation_text(d2) + " the object " + relation_text(d1) + " the " +
         cls_str(ref) + " at " + format_xy(rx, ry) + "?";
}

QaRecord make_localization(const Scene& s, const EligibleSet& e, int t, int k) {
  QaRecord r = base_record(s, Task::localization, k);
  r.question = localization_question(e.cls[t]);
  r.answer = "<loc>";
  r.target = qa_object(s, e, t);
  return r;
}

QaRecord make_identification(const Scene& s, const EligibleSet& e, int o, int k) {
  QaRecord r = base_record(s, Task::object_identification, k);
  r.question = identification_question(e.x[o], e.y[o]);
  r.answer = cls_str(e.cls[o]);
  r.target = qa_object(s, e, o);
  r.query_xy = std::array<double, 2>{quantize_coord(e.x[o]), quantize_coord(e.y[o])};
  return r;
}

QaRecord make_single_step(const Scene& s, const EligibleSet& e, int ref, QaRelation d, int t, int k) {
  QaRecord r = base_record(s, Task::single_step, k);
  r.question = single_step_question(d, e.cls[ref], e.x[ref], e.y[ref]);
  r.answer = cls_str(e.cls[t]) + " <loc>";
  r.target = qa_object(s, e, t);
  r.reference = qa_object(s, e, ref);
  r.relations = {relation_name(d)};
  return r;
}

QaRecord make_multi_step(const Scene& s, const EligibleSet& e, const Chain& c, int k) {
  QaRecord r = base_record(s, Task::multi_step, k);
  r.question = multi_step_question(c.d1, c.d2, e.cls[c.r], e.x[c.r], e.y[c.r]);
  r.answer = cls_str(e.cls[c.t]) + " <loc>";
  r.target = qa_object(s, e, c.t);
  r.reference = qa_object(s, e, c.r);
  r.intermediate = qa_object(s, e, c.m);
  r.relations = {relation_name(c.d1), relation_name(c.d2)};
  return r;
}

QaRecord make_maneuver(const Scene& s, QaManeuver m, bool feasible, int k) {
  QaRecord r = base_record(s, Task::maneuver, k);
  r.question = maneuver_question(m);
  r.answer = feasible ? "yes" : "no";
  r.maneuver = maneuver_name(m);
  r.feasible = feasible;
  return r;
}

}  // namespace model
