// Proposal-on-object shares: box + 0.5 m in BEV, any category, argmax alpha per question.
#include "model/analysis/object_shares.h"

#include <gtest/gtest.h>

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
  model::add_question_argmax(s, t1, sh);  // argmax at the origin: off
  model::add_question_argmax(s, t2, sh);  // argmax on the box: on
  model::add_question_argmax(s, model::Trace{}, sh);  // no proposals: not counted
  EXPECT_EQ(sh.questions, 2);
  EXPECT_EQ(sh.argmax_on_object, 1);
  const std::string line = model::object_shares_line(sh);
  EXPECT_NE(line.find("50.0 % of 4"), std::string::npos) << line;
  EXPECT_NE(line.find("1 of 2"), std::string::npos) << line;
  EXPECT_EQ(line.find("point tokens"), std::string::npos) << "no tokens in these traces: " << line;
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
