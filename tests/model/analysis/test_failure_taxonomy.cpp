#include "model/analysis/failure_taxonomy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "analysis_fixtures.h"

namespace model {
namespace {

using testing::coord_record;
using testing::proposal;
using testing::prl_trace;

// A 4 m x 2 m car at (10, 0): enlarged half-extents 2.5 along x, 1.5 along y.
Box car_box(double yaw = 0.0) {
  Box b;
  b.cls = ObjectClass::car;
  b.category = "vehicle.car";
  b.x = 10;
  b.y = 0;
  b.l = 4;
  b.w = 2;
  b.h = 1.5;
  b.yaw = yaw;
  b.num_lidar_pts = 50;
  b.token = "tok-a";
  return b;
}

TEST(FailureTaxonomy, EnlargedBoxBoundaries) {
  Box b = car_box();
  std::array<double, 2> c{10, 0};
  EXPECT_TRUE(is_positive_proposal({12.5f, 0.0f}, c, &b));   // on the enlarged edge along l
  EXPECT_FALSE(is_positive_proposal({12.51f, 0.0f}, c, &b));
  EXPECT_TRUE(is_positive_proposal({7.5f, 0.0f}, c, &b));
  EXPECT_TRUE(is_positive_proposal({10.0f, 1.5f}, c, &b));   // on the enlarged edge along w
  EXPECT_FALSE(is_positive_proposal({10.0f, 1.51f}, c, &b));
  EXPECT_TRUE(is_positive_proposal({12.5f, -1.5f}, c, &b));  // the corner
  EXPECT_FALSE(is_positive_proposal({12.4f, 1.6f}, c, &b));  // inside along l, just outside across
}

TEST(FailureTaxonomy, EnlargedBoxFollowsYaw) {
  Box b = car_box(M_PI / 2);  // length along +y now
  std::array<double, 2> c{10, 0};
  EXPECT_TRUE(is_positive_proposal({10.0f, 2.4f}, c, &b));
  EXPECT_FALSE(is_positive_proposal({10.0f, 2.6f}, c, &b));
  EXPECT_TRUE(is_positive_proposal({11.4f, 0.0f}, c, &b));
  EXPECT_FALSE(is_positive_proposal({11.6f, 0.0f}, c, &b));
}

TEST(FailureTaxonomy, FallbackRadiusWithoutBox) {
  std::array<double, 2> c{10, 0};
  EXPECT_TRUE(is_positive_proposal({12.0f, 0.0f}, c, nullptr));  // exactly 2.0 m
  EXPECT_FALSE(is_positive_proposal({12.01f, 0.0f}, c, nullptr));
  EXPECT_FALSE(is_positive_proposal({11.5f, 1.5f}, c, nullptr));  // 2.12 m: inside the box margin, outside 2 m
}

TEST(FailureTaxonomy, ProposalMiss) {
  QaRecord r = coord_record("a", Task::localization, 10, 0);
  Box b = car_box();
  Trace t = prl_trace("a", 20.0f, 5.0f);
  t.proposals = {proposal(20, 5, 0.7f), proposal(-5, 3, 0.2f), proposal(13, 0, 0.1f)};
  t.j_star = 0;
  FailureAnalysis f = classify_failure(r, t, &b);
  EXPECT_EQ(f.loc, LocFailure::proposal_miss);
  EXPECT_TRUE(f.box_known);
  EXPECT_EQ(f.num_positive, 0);
  EXPECT_EQ(f.best_positive, -1);
  EXPECT_EQ(f.best_positive_rank, 0);
}

TEST(FailureTaxonomy, RetrievalMissReportsAlphaRankOfBestPositive) {
  QaRecord r = coord_record("a", Task::single_step, 10, 0);
  Box b = car_box();
  Trace t = prl_trace("a", -5.0f, 3.0f);
  t.pred_class = "car";
  t.proposals = {proposal(-5, 3, 0.4f), proposal(10.5f, 0.2f, 0.1f), proposal(30, 0, 0.3f), proposal(9, -1, 0.2f)};
  t.j_star = 0;
  FailureAnalysis f = classify_failure(r, t, &b);
  EXPECT_EQ(f.loc, LocFailure::retrieval_miss);
  EXPECT_EQ(f.num_positive, 2);
  EXPECT_EQ(f.best_positive, 3);
  EXPECT_EQ(f.best_positive_rank, 3);  // behind 0.4 and 0.3
  EXPECT_FALSE(f.j_star_positive);
  EXPECT_FALSE(f.class_miss);
}

TEST(FailureTaxonomy, RankTiesShareTheBetterRank) {
  QaRecord r = coord_record("a", Task::localization, 10, 0);
  Trace t = prl_trace("a", -5.0f, 3.0f);
  t.proposals = {proposal(-5, 3, 0.4f), proposal(-9, 3, 0.3f), proposal(10, 0, 0.3f)};
  t.j_star = 0;
  FailureAnalysis f = classify_failure(r, t, nullptr);
  EXPECT_EQ(f.loc, LocFailure::retrieval_miss);
  EXPECT_FALSE(f.box_known);
  EXPECT_EQ(f.best_positive_rank, 2);
}

TEST(FailureTaxonomy, RefinementMissJustPastTolerance) {
  QaRecord r = coord_record("a", Task::localization, 10, 0);
  Box b = car_box();
  Trace t = prl_trace("a", 10.5001f, 0.0f);
  t.proposals = {proposal(10.2f, 0, 0.8f), proposal(-5, 3, 0.2f)};
  t.j_star = 0;
  FailureAnalysis f = classify_failure(r, t, &b);
  EXPECT_EQ(f.loc, LocFailure::refinement_miss);
  EXPECT_TRUE(f.j_star_positive);
  EXPECT_EQ(f.best_positive_rank, 1);
}

TEST(FailureTaxonomy, ExactlyHalfMetreIsNotAMiss) {
  QaRecord r = coord_record("a", Task::localization, 10, 0);
  Box b = car_box();
  Trace t = prl_trace("a", 10.5f, 0.0f);
  t.proposals = {proposal(10.2f, 0, 0.8f)};
  t.j_star = 0;
  EXPECT_EQ(classify_failure(r, t, &b).loc, LocFailure::none);
}

TEST(FailureTaxonomy, CorrectAnswerIsNotAFailureEvenFromANegativeProposal) {
  // p^ is refined within N_ref (2.5 m of p_j*) and may land on target from a proposal outside P+.
  QaRecord r = coord_record("a", Task::localization, 10, 0);
  Box b = car_box();
  Trace t = prl_trace("a", 10.1f, 0.0f);
  t.proposals = {proposal(12.6f, 0, 0.8f)};
  t.j_star = 0;
  FailureAnalysis f = classify_failure(r, t, &b);
  EXPECT_EQ(f.loc, LocFailure::none);
  EXPECT_EQ(f.num_positive, 0);
}

TEST(FailureTaxonomy, ClassMiss) {
  QaRecord r = coord_record("a", Task::multi_step, 10, 0, "truck");
  Trace t = prl_trace("a", 10.0f, 0.0f);
  t.proposals = {proposal(10, 0, 1.0f)};
  t.j_star = 0;
  t.pred_class = "bus";
  FailureAnalysis f = classify_failure(r, t, nullptr);
  EXPECT_TRUE(f.class_miss);
  EXPECT_EQ(f.loc, LocFailure::none);
  t.pred_class = "truck";
  EXPECT_FALSE(classify_failure(r, t, nullptr).class_miss);
  // Localization answers no class: never a class miss.
  QaRecord loc = coord_record("b", Task::localization, 10, 0, "truck");
  EXPECT_FALSE(classify_failure(loc, t, nullptr).class_miss);
}

TEST(FailureTaxonomy, NotApplicableAndNoPrediction) {
  QaRecord r = coord_record("a", Task::localization, 10, 0);
  Trace t = prl_trace("a", 10.0f, 0.0f);
  t.j_star = -1;  // a variant without PRL
  EXPECT_EQ(classify_failure(r, t, nullptr).loc, LocFailure::not_applicable);

  t.proposals = {proposal(10, 0, 1.0f)};
  t.j_star = 0;
  t.pred_xy.reset();
  EXPECT_EQ(classify_failure(r, t, nullptr).loc, LocFailure::no_prediction);

  QaRecord m;
  m.id = "m";
  m.task = Task::maneuver;
  EXPECT_EQ(classify_failure(m, t, nullptr).loc, LocFailure::not_applicable);
}

TEST(FailureTaxonomy, BadJStarIsAnError) {
  QaRecord r = coord_record("a", Task::localization, 10, 0);
  Trace t = prl_trace("a", 10.0f, 0.0f);
  t.proposals = {proposal(10, 0, 1.0f)};
  t.j_star = 3;
  EXPECT_THROW(classify_failure(r, t, nullptr), std::runtime_error);
}

TEST(FailureTaxonomy, CountsOverSelectedRows) {
  std::vector<FailureAnalysis> fs(5);
  fs[0].loc = LocFailure::proposal_miss;
  fs[1].loc = LocFailure::retrieval_miss;
  fs[1].class_miss = true;
  fs[2].loc = LocFailure::retrieval_miss;
  fs[3].loc = LocFailure::refinement_miss;
  fs[4].loc = LocFailure::none;
  fs[4].class_miss = true;
  FailureCounts c = count_failures(fs, {1, 2, 4});
  EXPECT_EQ(c.total, 3);
  EXPECT_EQ(c.count(LocFailure::retrieval_miss), 2);
  EXPECT_EQ(c.count(LocFailure::proposal_miss), 0);
  EXPECT_EQ(c.count(LocFailure::none), 1);
  EXPECT_EQ(c.class_miss, 2);
  EXPECT_EQ(count_failures(fs, {0, 1, 2, 3, 4}).count(LocFailure::refinement_miss), 1);
}

}  // namespace
}  // namespace model
