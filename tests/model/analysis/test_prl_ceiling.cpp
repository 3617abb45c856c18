#include "model/analysis/prl_ceiling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "analysis_fixtures.h"

namespace model {
namespace {

using testing::prl_trace;
using testing::proposal;

TEST(PrlCeiling, HullDistanceInsideOnAndOutside) {
  const std::vector<Vec2f> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}, {0.5f, 1.5f}};
  EXPECT_DOUBLE_EQ(distance_to_convex_hull(square, {1.0, 1.0}), 0.0);
  EXPECT_DOUBLE_EQ(distance_to_convex_hull(square, {2.0, 1.0}), 0.0);  // on an edge
  EXPECT_DOUBLE_EQ(distance_to_convex_hull(square, {0.0, 0.0}), 0.0);  // a vertex
  EXPECT_DOUBLE_EQ(distance_to_convex_hull(square, {3.0, 1.0}), 1.0);
  EXPECT_DOUBLE_EQ(distance_to_convex_hull(square, {1.0, -0.5}), 0.5);
  EXPECT_DOUBLE_EQ(distance_to_convex_hull(square, {3.0, 3.0}), std::sqrt(2.0));  // nearest is a corner
}

TEST(PrlCeiling, DegenerateHulls) {
  EXPECT_EQ(distance_to_convex_hull({}, {0.0, 0.0}), kNoHull);
  EXPECT_DOUBLE_EQ(distance_to_convex_hull({{3, 4}}, {0.0, 0.0}), 5.0);
  EXPECT_DOUBLE_EQ(distance_to_convex_hull({{3, 4}, {3, 4}}, {0.0, 0.0}), 5.0);  // duplicates
  // Collinear points are a segment: the distance is to the segment, not to a polygon.
  const std::vector<Vec2f> line{{0, 0}, {1, 0}, {2, 0}};
  EXPECT_DOUBLE_EQ(distance_to_convex_hull(line, {1.0, 0.0}), 0.0);
  EXPECT_DOUBLE_EQ(distance_to_convex_hull(line, {1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(distance_to_convex_hull(line, {4.0, 0.0}), 2.0);
}

// A 4 m x 2 m car centred at (10, 0), seen by a sensor at the origin.
TEST(PrlCeiling, OneVisibleFaceCannotReachTheBoxCentre) {
  // Straight behind it, only the rear face x = 8 is hit: no beta brings p^ nearer than 2 m.
  const std::vector<Vec2f> rear{{8, -1}, {8, -0.5f}, {8, 0}, {8, 0.5f}, {8, 1}};
  EXPECT_DOUBLE_EQ(distance_to_convex_hull(rear, {10.0, 0.0}), 2.0);
  // Seen from an angle, the rear and one side face form an L whose hull reaches the centre:
  // the diagonal from (8, 1) to (12, -1) passes through (10, 0).
  std::vector<Vec2f> l_shape = rear;
  for (float x : {9.0f, 10.0f, 11.0f, 12.0f}) l_shape.push_back({x, -1});
  EXPECT_NEAR(distance_to_convex_hull(l_shape, {10.0, 0.0}), 0.0, 1e-9);
}

TEST(PrlCeiling, GivenJStarUsesNRefAndBestProposalSearchesAll) {
  Trace t = prl_trace("q1", 0, 0);
  // Tokens 0-2 around (0, 0); tokens 3-5 around the target at (10, 0).
  t.token_c = {{-1, 0}, {1, 0}, {0, 1}, {9, -1}, {11, -1}, {10, 1}};
  t.proposals = {proposal(0, 0, 0.7f), proposal(10, 0, 0.3f)};
  t.j_star = 0;
  t.beta_index = {0, 1, 2};
  t.beta = {0.2f, 0.3f, 0.5f};
  const PrlCeiling c = prl_ceiling(t, {10.0, 0.0}, 2.5);
  EXPECT_DOUBLE_EQ(c.given_j_star, 9.0);  // the hull of tokens 0-2 ends at (1, 0)
  EXPECT_DOUBLE_EQ(c.best_proposal, 0.0);  // proposal 1's neighbourhood encloses the target
  EXPECT_EQ(c.best_proposal_j, 1);
  // With r_agg too small to reach any token, no proposal has a neighbourhood.
  EXPECT_EQ(prl_ceiling(t, {10.0, 0.0}, 0.5).best_proposal, kNoHull);
}

TEST(PrlCeiling, NotApplicableWithoutPrlAndBadIndexNamed) {
  Trace t = prl_trace("q2", 0, 0);
  t.token_c = {{0, 0}};
  const PrlCeiling none = prl_ceiling(t, {0.0, 0.0}, 2.5);  // j_star = -1
  EXPECT_EQ(none.given_j_star, kNoHull);
  EXPECT_EQ(none.best_proposal, kNoHull);
  t.j_star = 0;
  t.proposals = {proposal(0, 0, 1.0f)};
  t.beta_index = {3};
  t.beta = {1.0f};
  try {
    prl_ceiling(t, {0.0, 0.0}, 2.5);
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("q2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("beta.index"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace model
