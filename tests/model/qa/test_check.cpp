// check_qa_record: every generated record passes; each broken field is named.
#include <gtest/gtest.h>

#include "model/qa/check.h"
#include "model/qa/sampling.h"
#include "scene_builder.h"

using namespace model;
using qa_test::box;

namespace {

bool mentions(const std::vector<std::string>& errs, const std::string& what) {
  for (const auto& e : errs)
    if (e.find(what) != std::string::npos) return true;
  return false;
}

std::string joined(const std::vector<std::string>& errs) {
  std::string s;
  for (const auto& e : errs) s += e + "; ";
  return s;
}

}  // namespace

TEST(QaCheck, GeneratedRecordsPass) {
  QaOptions opt;
  opt.localization = 8;
  opt.object_identification = 50;
  opt.object_identification_prob = 1.0;
  opt.single_step = 100;
  opt.multi_step = 100;
  long checked = 0;
  for (int k = 0; k < 30; ++k) {
    Scene s = qa_test::random_scene(1000 + k, "kf" + std::to_string(k), "train");
    KeyframeQa q = sample_keyframe(s, opt);
    for (const QaRecord& r : q.records) {
      EXPECT_TRUE(check_qa_record(s, r).empty()) << r.id << ": " << joined(check_qa_record(s, r));
      ++checked;
    }
    for (const ManeuverDraw& d : draw_maneuvers(s, opt))
      EXPECT_TRUE(check_qa_record(s, make_maneuver(s, d.maneuver, d.feasible, d.k)).empty());
  }
  EXPECT_GT(checked, 100);
}

TEST(QaCheck, NamesEachBrokenRule) {
  Scene s = qa_test::scene();
  s.boxes = {box("r", 0, 0), box("m", 0, 5), box("t", 6, 5, ObjectClass::truck), box("c2", 0, 5.5),
             box("far", 30, 30)};
  EligibleSet e = eligible_objects(s);
  auto idx = [&](const char* tok) {
    for (int i = 0; i < e.size(); ++i)
      if (s.boxes[e.box[i]].token == tok) return i;
    return -1;
  };
  // (r, front) -> m is crowded by c2 (0.5 m away) and ambiguous.
  QaRecord ss = make_single_step(s, e, idx("r"), QaRelation::front, idx("m"), 0);
  EXPECT_TRUE(mentions(check_qa_record(s, ss), "is not a valid pair: ambiguity"));

  // Localization of the car: r is nearest (0 m) but c2/m are at 5 m -> fine; the truck too.
  QaRecord loc = make_localization(s, e, idx("m"), 0);
  EXPECT_TRUE(mentions(check_qa_record(s, loc), "target is not the nearest car"));

  QaRecord loc_ok = make_localization(s, e, idx("t"), 0);
  EXPECT_TRUE(check_qa_record(s, loc_ok).empty()) << joined(check_qa_record(s, loc_ok));
  loc_ok.question = "Where is the closest truck?";
  EXPECT_TRUE(mentions(check_qa_record(s, loc_ok), "question"));

  QaRecord oid = make_identification(s, e, idx("far"), 0);
  EXPECT_TRUE(check_qa_record(s, oid).empty());
  oid.target->cls = "bus";
  EXPECT_TRUE(mentions(check_qa_record(s, oid), "target.class bus but the box is car"));
  oid = make_identification(s, e, idx("m"), 0);
  EXPECT_TRUE(mentions(check_qa_record(s, oid), "not isolated: the car at ("));  // in words, not a token
  oid.query_xy = std::array<double, 2>{1.0, 1.0};
  EXPECT_TRUE(mentions(check_qa_record(s, oid), "query_xy"));

  QaRecord bad = make_identification(s, e, idx("far"), 0);
  bad.target->annotation_token = "nope";
  EXPECT_TRUE(mentions(check_qa_record(s, bad), "not an eligible object"));
  bad = make_identification(s, e, idx("far"), 0);
  bad.target->xy = {29.0, 30.0};
  EXPECT_TRUE(mentions(check_qa_record(s, bad), "target.xy"));
  bad.sample_token = "other";
  EXPECT_TRUE(mentions(check_qa_record(s, bad), "sample_token"));

  QaRecord mv = make_maneuver(s, QaManeuver::straight, true, 0);  // r at the origin blocks it
  EXPECT_TRUE(mentions(check_qa_record(s, mv), "feasible true, geometry says false"));
  mv = make_maneuver(s, QaManeuver::right, true, 0);
  EXPECT_TRUE(check_qa_record(s, mv).empty()) << joined(check_qa_record(s, mv));
  mv.answer = "no";
  EXPECT_TRUE(mentions(check_qa_record(s, mv), "answer"));
}

TEST(QaCheck, MultiStepRules) {
  Scene s = qa_test::scene();
  s.boxes = {box("r", 0, 0), box("m", 0, 5)};
  EligibleSet e = eligible_objects(s);
  QaRecord ms = make_multi_step(s, e, Chain{0, 1, 0, QaRelation::front, QaRelation::back}, 0);
  auto errs = check_qa_record(s, ms);
  EXPECT_TRUE(mentions(errs, "target is the reference"));
  EXPECT_TRUE(mentions(errs, "opposite"));
  ms.relations = {"front"};
  EXPECT_TRUE(mentions(check_qa_record(s, ms), "relations"));
}
