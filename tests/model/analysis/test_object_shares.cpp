// Proposal-on-object shares: box + 0.5 m in BEV, any category, argmax alpha per question.
#include "model/analysis/object_shares.h"

#include <gtest/gtest.h>

#include "model/classes.h"

namespace {

model::Scene one_box_scene() {
  model::Scene s;
  model::Box b;
  b.category = "movable_object.barrier";  // a category the QA ignores still counts
  b.x = 10, b.y = 0, b.l = 2, b.w = 1, b.yaw = 0;
  s.boxes.push_back(b);
  return s;
}

model::Trace trace_with(std::vector<std::pair<model::Vec2f, float>> props) {
  model::Trace t;
  for (auto& [p, a] : props) {
    model::TraceProposal tp;
    tp.p = p, tp.alpha = a;
    t.proposals.push_back(tp);
  }
  return t;
}

TEST(ObjectShares, BoxGrownByHalfAMetre) {
  const auto s = one_box_scene();
  EXPECT_TRUE(model::on_annotated_object(s, {10, 0}));
  EXPECT_TRUE(model::on_annotated_object(s, {11.45f, 0}));   // 1 m half length + 0.45
  EXPECT_FALSE(model::on_annotated_object(s, {11.55f, 0}));
  EXPECT_TRUE(model::on_annotated_object(s, {10, 0.95f}));   // 0.5 m half width + 0.45
  EXPECT_FALSE(model::on_annotated_object(s, {10, 1.05f}));
  EXPECT_FALSE(model::on_annotated_object(s, {10, 1.05f}, 0.0));
}

TEST(ObjectShares, ScanProposalsAndArgmaxPerQuestion) {
  const auto s = one_box_scene();
  const auto t1 = trace_with({{{10, 0}, 0.1f}, {{0, 0}, 0.7f}, {{30, 5}, 0.2f}, {{10.5f, 0.3f}, 0.0f}});
  const auto t2 = trace_with({{{10, 0}, 0.9f}, {{0, 0}, 0.05f}, {{30, 5}, 0.05f}, {{10.5f, 0.3f}, 0.0f}});
  model::ObjectShares sh;
  model::add_scan_proposals(s, t1, sh);
  EXPECT_EQ(sh.proposals, 4);
  EXPECT_EQ(sh.proposals_on_object, 2);
  EXPECT_DOUBLE_EQ(sh.proposal_share(), 0.5);
  EXPECT_EQ(model::argmax_alpha(t1), 1);
  const model::QaRecord no_target;  // a record without a target: no landing counted
  model::add_question_argmax(s, no_target, nullptr, t1, sh);  // argmax at the origin: off
  model::add_question_argmax(s, no_target, nullptr, t2, sh);  // argmax on the box: on
  model::add_question_argmax(s, no_target, nullptr, model::Trace{}, sh);  // no proposals: not counted
  EXPECT_EQ(sh.questions, 2);
  EXPECT_EQ(sh.argmax_on_object, 1);
  const std::string line = model::object_shares_line(sh);
  EXPECT_NE(line.find("50.0 % of 4"), std::string::npos) << line;
  EXPECT_NE(line.find("1 of 2"), std::string::npos) << line;
  EXPECT_EQ(line.find("point tokens"), std::string::npos) << "no tokens in these traces: " << line;
  EXPECT_EQ(sh.landed(), 0);
  EXPECT_EQ(model::argmax_landing_table(sh), "");
}

// Where the argmax lands: the target's box, another car, another QA class, a barrier, nothing;
// the nearest box centre decides where grown boxes overlap, and without the target's box the
// 2 m rule says "the target".
TEST(ObjectShares, ArgmaxLandingNamesWhatTheRetrievedProposalIsOn) {
  model::Scene s = one_box_scene();  // a barrier at (10, 0)
  auto box = [&](model::ObjectClass c, double x, double y, const char* token) {
    model::Box b;
    b.cls = c;
    b.category = model::class_name(c);
    b.x = x, b.y = y, b.l = 4, b.w = 2, b.yaw = 0, b.token = token;
    s.boxes.push_back(b);
  };
  box(model::ObjectClass::car, 0, 10, "target");
  box(model::ObjectClass::car, 0, 20, "other car");
  box(model::ObjectClass::truck, 0, 30, "truck");
  box(model::ObjectClass::pedestrian, 0, 12.4, "pedestrian");  // its grown box overlaps the target's
  model::QaRecord r;
  r.task = model::Task::localization;
  r.target = model::QaObject{"car", {0, 10}, "target"};
  const model::Box* target = &s.boxes[1];
  using L = model::ArgmaxLanding;
  EXPECT_EQ(model::argmax_landing(s, r, target, {0.5f, 10.2f}), L::target);
  EXPECT_EQ(model::argmax_landing(s, r, target, {0, 11.0f}), L::target) << "nearer the target's centre";
  EXPECT_EQ(model::argmax_landing(s, r, target, {0, 11.4f}), L::other_class) << "nearer the pedestrian's";
  EXPECT_EQ(model::argmax_landing(s, r, target, {1, 20}), L::same_class);
  EXPECT_EQ(model::argmax_landing(s, r, target, {0, 31}), L::other_class);
  EXPECT_EQ(model::argmax_landing(s, r, target, {10, 0}), L::not_qa);
  EXPECT_EQ(model::argmax_landing(s, r, target, {-30, -30}), L::nothing);
  EXPECT_EQ(model::argmax_landing(s, r, nullptr, {1.5f, 11}), L::target) << "no box: within 2 m";
  EXPECT_EQ(model::argmax_landing(s, r, nullptr, {0, 20}), L::same_class);
  // A relational question: the reference it names (the pedestrian) is "named", before its class.
  model::QaRecord rel = r;
  rel.task = model::Task::single_step;
  rel.reference = model::QaObject{"pedestrian", {0, 12.4}, "pedestrian"};
  EXPECT_EQ(model::argmax_landing(s, rel, target, {0, 11.4f}), L::named);
  EXPECT_EQ(model::argmax_landing(s, rel, target, {0, 31}), L::other_class) << "the truck is named by nobody";
  rel.intermediate = model::QaObject{"truck", {0, 30}, "truck"};
  EXPECT_EQ(model::argmax_landing(s, rel, target, {0, 31}), L::named);
  EXPECT_EQ(model::argmax_landing(s, rel, nullptr, {0, 11.5f}), L::target) << "no boxes: the target's 2 m first";

  model::ObjectShares sh;
  for (model::Vec2f p : {model::Vec2f{0, 10}, model::Vec2f{0, 10.5f}, model::Vec2f{0, 20}, model::Vec2f{10, 0},
                         model::Vec2f{-30, -30}})
    model::add_question_argmax(s, r, target, trace_with({{p, 0.9f}, {{50, 50}, 0.1f}}), sh);
  EXPECT_EQ(sh.questions, 5);
  EXPECT_EQ(sh.landed(), 5);
  const int* loc = sh.landing[static_cast<int>(model::Task::localization)];
  EXPECT_EQ(loc[static_cast<int>(L::target)], 2);
  EXPECT_EQ(loc[static_cast<int>(L::same_class)], 1);
  EXPECT_EQ(loc[static_cast<int>(L::not_qa)], 1);
  EXPECT_EQ(loc[static_cast<int>(L::nothing)], 1);
  r.task = model::Task::single_step;  // a second task gets its own row
  model::add_question_argmax(s, r, target, trace_with({{{0, 31}, 0.9f}}), sh);
  EXPECT_EQ(sh.landing[static_cast<int>(model::Task::single_step)][static_cast<int>(L::other_class)], 1);
  EXPECT_EQ(sh.landed(L::target), 2);
  EXPECT_EQ(sh.landed(), 6);
  const std::string table = model::argmax_landing_table(sh);
  EXPECT_EQ(table.rfind("| where the argmax-alpha proposal lands | n | on the target | on the reference or intermediate | "
                        "on another of its class | on another QA class | on an object of no QA class | on no object |\n"
                        "|---|---|---|---|---|---|---|---|\n",
                        0),
            0u)
      << table;
  EXPECT_STREQ(model::argmax_landing_words(L::other_class), "on another QA class");  // the studio's words too
  EXPECT_NE(table.find("| localization | 5 | 40.0 % | 0.0 % | 20.0 % | 0.0 % | 20.0 % | 20.0 % |"), std::string::npos)
      << table;
  EXPECT_NE(table.find("| single_step | 1 | 0.0 % | 0.0 % | 0.0 % | 100.0 % | 0.0 % | 0.0 % |"), std::string::npos) << table;
  EXPECT_NE(table.find("| all | 6 | 33.3 % |"), std::string::npos) << table;
  EXPECT_EQ(table.find("multi_step"), std::string::npos) << "no row for a task without questions";
}

TEST(ObjectShares, PointTokensOnObjectsAreCountedOncePerScan) {
  const auto s = one_box_scene();
  auto t = trace_with({{{10, 0}, 1.0f}});
  t.token_c = {{10, 0}, {10.4f, 0.2f}, {0, 0}, {20, 20}, {11.55f, 0}};
  model::ObjectShares sh;
  model::add_scan_proposals(s, t, sh);
  EXPECT_EQ(sh.tokens, 5);
  EXPECT_EQ(sh.tokens_on_object, 2);
  EXPECT_DOUBLE_EQ(sh.token_share(), 0.4);
  const std::string line = model::object_shares_line(sh);
  EXPECT_NE(line.find("point tokens on objects: 40.0 % of 5"), std::string::npos) << line;
}

}  // namespace
