#include "app/studio/annotation/annotation_edit.h"

#include <stdexcept>

namespace app {

namespace {

constexpr const char* kKindNames[kNumEditKinds] = {"set_label", "correct_target", "change_class", "flip_maneuver",
                                                   "edit_question"};

[[noreturn]] void refuse(const model::QaRecord& r, const std::string& why) {
  throw std::invalid_argument("record " + r.id + ": " + why);
}

std::string localization_question(const std::string& cls) {
  return "Where is the closest " + cls + " to the ego vehicle?";  // docs/qa_rules.md section 5
}

// Keeps the answer, and a localization question still in template form, in step with the class.
void follow_class(model::QaRecord& r, const std::string& old_cls, const std::string& new_cls) {
  switch (r.task) {
    case model::Task::object_identification: r.answer = new_cls; break;
    case model::Task::single_step:
    case model::Task::multi_step: r.answer = new_cls + " <loc>"; break;
    case model::Task::localization:
      if (r.question == localization_question(old_cls)) r.question = localization_question(new_cls);
      break;
    case model::Task::maneuver: break;
  }
}

}  // namespace

bool same_state(const RecordState& a, const RecordState& b) {
  return a.label.status == b.label.status && a.label.note == b.label.note &&
         model::to_json_line(a.record) == model::to_json_line(b.record);
}

const char* edit_kind_name(EditKind k) { return kKindNames[static_cast<int>(k)]; }

std::optional<EditKind> edit_kind_from_name(const std::string& name) {
  for (int i = 0; i < kNumEditKinds; ++i)
    if (name == kKindNames[i]) return static_cast<EditKind>(i);
  return std::nullopt;
}

RecordState with_label(const RecordState& s, model::LabelStatus status, const std::string& note) {
  RecordState out = s;
  out.label.status = status;
  out.label.note = note;
  return out;
}

RecordState with_target_box(const RecordState& s, const model::Box& box) {
  const model::QaRecord& r = s.record;
  if (r.task == model::Task::maneuver) refuse(r, "a maneuver record has no target to correct");
  if (box.cls == model::ObjectClass::none)
    refuse(r, "box " + box.token + " is a '" + box.category + "', a category docs/qa_rules.md ignores; pick a box of one of the eight classes");
  if (box.token.empty()) refuse(r, "the picked box has no annotation token");
  RecordState out = s;
  std::string new_cls(model::class_name(box.cls));
  std::string old_cls = r.target ? r.target->cls : new_cls;
  out.record.target = model::QaObject{new_cls, {box.x, box.y}, box.token};
  follow_class(out.record, old_cls, new_cls);
  return out;
}

RecordState with_class(const RecordState& s, model::ObjectClass cls) {
  const model::QaRecord& r = s.record;
  if (!r.target) refuse(r, "the record has no target whose class could change");
  if (cls == model::ObjectClass::none) refuse(r, "expected one of the eight docs/qa_rules.md classes");
  RecordState out = s;
  std::string new_cls(model::class_name(cls));
  out.record.target->cls = new_cls;
  follow_class(out.record, r.target->cls, new_cls);
  return out;
}

RecordState with_maneuver_flipped(const RecordState& s) {
  const model::QaRecord& r = s.record;
  if (r.task != model::Task::maneuver || !r.feasible) refuse(r, "only a maneuver record with 'feasible' set can be flipped");
  RecordState out = s;
  out.record.feasible = !*r.feasible;
  out.record.answer = *out.record.feasible ? "yes" : "no";
  return out;
}

RecordState with_question(const RecordState& s, const std::string& question) {
  if (question.find_first_not_of(" \t") == std::string::npos) refuse(s.record, "the question must not be empty");
  if (question.find_first_of("\r\n") != std::string::npos) refuse(s.record, "the question must be one line");
  RecordState out = s;
  out.record.question = question;
  return out;
}

}  // namespace app
