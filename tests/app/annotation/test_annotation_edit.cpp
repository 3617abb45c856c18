#include "app/studio/annotation/annotation_edit.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "annotation_fixtures.h"

namespace app {
namespace {

using model::ObjectClass;
using model::Task;
using testing::box;
using testing::sample_records;

RecordState state_of(Task task) {
  for (const auto& r : sample_records())
    if (r.task == task) return RecordState{r, {}};
  throw std::logic_error("no such task in the fixture");
}

TEST(AnnotationEdit, Label) {
  RecordState s = state_of(Task::single_step);
  RecordState t = with_label(s, model::LabelStatus::wrong, "target is the wrong bus");
  EXPECT_EQ(t.label.status, model::LabelStatus::wrong);
  EXPECT_EQ(t.label.note, "target is the wrong bus");
  EXPECT_EQ(model::to_json_line(t.record), model::to_json_line(s.record));
  EXPECT_FALSE(same_state(s, t));
}

TEST(AnnotationEdit, CorrectTargetSnapsToTheBoxAndFollowsItsClass) {
  RecordState s = state_of(Task::single_step);
  RecordState t = with_target_box(s, box(ObjectClass::truck, "vehicle.truck", 0.75, 17.5, "box-other"));
  ASSERT_TRUE(t.record.target);
  EXPECT_EQ(t.record.target->cls, "truck");
  EXPECT_EQ(t.record.target->xy[0], 0.75);
  EXPECT_EQ(t.record.target->xy[1], 17.5);
  EXPECT_EQ(t.record.target->annotation_token, "box-other");
  EXPECT_EQ(t.record.answer, "truck <loc>");
  EXPECT_EQ(t.record.question, s.record.question);  // the reference is unchanged
  EXPECT_EQ(t.record.reference->annotation_token, "box-car");
}

TEST(AnnotationEdit, CorrectTargetRefusesIgnoredBoxesAndManeuvers) {
  RecordState s = state_of(Task::single_step);
  EXPECT_THROW(with_target_box(s, box(ObjectClass::none, "movable_object.barrier", 1, 1, "b")), std::invalid_argument);
  EXPECT_THROW(with_target_box(s, box(ObjectClass::car, "vehicle.car", 1, 1, "")), std::invalid_argument);
  EXPECT_THROW(with_target_box(state_of(Task::maneuver), box(ObjectClass::car, "vehicle.car", 1, 1, "b")),
               std::invalid_argument);
}

TEST(AnnotationEdit, ChangeClassRewritesAnswerAndTemplatedQuestion) {
  RecordState loc = with_class(state_of(Task::localization), ObjectClass::construction_vehicle);
  EXPECT_EQ(loc.record.target->cls, "construction_vehicle");
  EXPECT_EQ(loc.record.question, "Where is the closest construction_vehicle to the ego vehicle?");
  EXPECT_EQ(loc.record.answer, "<loc>");

  RecordState oid = with_class(state_of(Task::object_identification), ObjectClass::bus);
  EXPECT_EQ(oid.record.answer, "bus");
  RecordState multi = with_class(state_of(Task::multi_step), ObjectClass::bicycle);
  EXPECT_EQ(multi.record.answer, "bicycle <loc>");
  EXPECT_EQ(multi.record.intermediate->cls, "bus");  // only the target changes

  // A localization question the annotator rewrote by hand is left alone.
  RecordState hand = with_question(state_of(Task::localization), "Which car is nearest?");
  EXPECT_EQ(with_class(hand, ObjectClass::bus).record.question, "Which car is nearest?");

  EXPECT_THROW(with_class(state_of(Task::maneuver), ObjectClass::car), std::invalid_argument);
  EXPECT_THROW(with_class(state_of(Task::localization), ObjectClass::none), std::invalid_argument);
}

TEST(AnnotationEdit, FlipManeuver) {
  RecordState s = state_of(Task::maneuver);
  RecordState t = with_maneuver_flipped(s);
  EXPECT_EQ(*t.record.feasible, false);
  EXPECT_EQ(t.record.answer, "no");
  RecordState u = with_maneuver_flipped(t);
  EXPECT_TRUE(same_state(u, s));
  EXPECT_THROW(with_maneuver_flipped(state_of(Task::single_step)), std::invalid_argument);
}

TEST(AnnotationEdit, EditQuestion) {
  RecordState s = state_of(Task::single_step);
  EXPECT_EQ(with_question(s, "What is behind the car at (1.50, 8.25)?").record.question,
            "What is behind the car at (1.50, 8.25)?");
  EXPECT_THROW(with_question(s, "  "), std::invalid_argument);
  EXPECT_THROW(with_question(s, "two\nlines"), std::invalid_argument);
}

TEST(AnnotationEdit, KindNamesRoundTrip) {
  for (int k = 0; k < kNumEditKinds; ++k) {
    auto kind = static_cast<EditKind>(k);
    EXPECT_EQ(edit_kind_from_name(edit_kind_name(kind)), kind);
  }
  EXPECT_FALSE(edit_kind_from_name("delete"));
}

}  // namespace
}  // namespace app
