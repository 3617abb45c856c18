// After an edit the studio re-checks the corrected record with model/qa's check_qa_record
// (through spec_qa_checker): a hand-built keyframe where an edit breaks a rule and the next fixes it.
#include <gtest/gtest.h>

#include "annotation_fixtures.h"
#include "app/studio/annotation/annotation_store.h"

namespace app {
namespace {

using model::ObjectClass;
using testing::box;

bool mentions(const std::vector<std::string>& errs, const std::string& text) {
  for (const auto& e : errs)
    if (e.find(text) != std::string::npos) return true;
  return false;
}

TEST(QaRecheck, EditsAreJudgedByTheSpecQaRules) {
  testing::TempDir dir;
  std::string qa = dir.file("qa.jsonl");
  testing::write_sample_qa(qa);
  AnnotationStore s(qa);
  model::Scene scene;
  scene.dataset = "sim";
  scene.sample_token = "s0";
  scene.boxes = {box(ObjectClass::car, "vehicle.car", 1.5, 8.25, "box-car"),
                 box(ObjectClass::car, "vehicle.car", 3.0, 20.0, "box-car2"),
                 box(ObjectClass::truck, "vehicle.truck", -4.02, 12.2, "box-truck")};
  const RecordChecker check = spec_qa_checker();
  const size_t loc = 0, man = 4;

  EXPECT_EQ(s.recheck(loc, scene, check), std::vector<std::string>{});
  s.change_class(loc, ObjectClass::truck);  // the class no longer matches the box
  auto errs = s.recheck(loc, scene, check);
  EXPECT_TRUE(mentions(errs, "target.class truck but the box is car")) << ::testing::PrintToString(errs);
  s.correct_target(loc, scene.boxes[2]);  // snap to the truck: the nearest truck, question follows
  EXPECT_EQ(s.recheck(loc, scene, check), std::vector<std::string>{});
  EXPECT_EQ(s.record(loc).question, "Where is the closest truck to the ego vehicle?");

  // The truck's footprint lies in the left-lane corridor: "yes" is wrong, the flip fixes it.
  EXPECT_TRUE(mentions(s.recheck(man, scene, check), "geometry says false"));
  s.flip_maneuver(man);
  EXPECT_EQ(s.recheck(man, scene, check), std::vector<std::string>{});
}

}  // namespace
}  // namespace app
