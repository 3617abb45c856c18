#include "model/analysis/query_metrics.h"

#include <gtest/gtest.h>

#include "analysis_fixtures.h"

namespace model {
namespace {

using testing::coord_record;
using testing::prl_trace;

TEST(QueryMetrics, ErrorAndHitsOnEachThresholdBoundary) {
  QaRecord r = coord_record("a", Task::localization, 0.0, 10.0);
  struct Case {
    float py;
    bool h05, h1, h2;
  } cases[] = {{10.5f, true, true, true},   {10.5001f, false, true, true}, {11.0f, false, true, true},
               {11.001f, false, false, true}, {12.0f, false, false, true}, {12.001f, false, false, false}};
  for (const Case& c : cases) {
    Trace t = prl_trace("a", 0.0f, c.py);
    QueryMetrics m = compute_query_metrics(r, &t);
    ASSERT_TRUE(m.error_m);
    EXPECT_NEAR(*m.error_m, c.py - 10.0, 1e-6);
    EXPECT_EQ(m.hit[0], c.h05) << c.py;
    EXPECT_EQ(m.hit[1], c.h1) << c.py;
    EXPECT_EQ(m.hit[2], c.h2) << c.py;
    EXPECT_EQ(*m.correct, c.h05) << c.py;
  }
}

TEST(QueryMetrics, DistanceFromEgoWithoutTrace) {
  QaRecord r = coord_record("a", Task::single_step, 3.0, 4.0);
  QueryMetrics m = compute_query_metrics(r, nullptr);
  EXPECT_FALSE(m.has_trace);
  ASSERT_TRUE(m.distance_from_ego);
  EXPECT_DOUBLE_EQ(*m.distance_from_ego, 5.0);
  EXPECT_FALSE(m.error_m);
  EXPECT_FALSE(m.correct);
  EXPECT_FALSE(m.class_correct);
}

TEST(QueryMetrics, SingleStepNeedsClassAndLocation) {
  QaRecord r = coord_record("a", Task::single_step, 0.0, 10.0, "truck");
  Trace t = prl_trace("a", 0.0f, 10.2f);
  t.pred_class = "truck";
  QueryMetrics m = compute_query_metrics(r, &t);
  EXPECT_TRUE(*m.class_correct);
  EXPECT_TRUE(*m.correct);

  t.pred_class = "car";
  m = compute_query_metrics(r, &t);
  EXPECT_FALSE(*m.class_correct);
  EXPECT_FALSE(*m.correct);
  EXPECT_TRUE(m.hit[0]);

  t.pred_class.reset();  // no class predicted is a wrong class, not an unknown one
  m = compute_query_metrics(r, &t);
  EXPECT_FALSE(*m.class_correct);
}

TEST(QueryMetrics, CorrectRadiusIsAParameter) {
  QaRecord r = coord_record("a", Task::localization, 0.0, 10.0);
  Trace t = prl_trace("a", 0.0f, 11.5f);
  EXPECT_FALSE(*compute_query_metrics(r, &t).correct);
  EXPECT_TRUE(*compute_query_metrics(r, &t, 2.0).correct);
}

TEST(QueryMetrics, MissingPredictionIsIncorrect) {
  QaRecord r = coord_record("a", Task::multi_step, 0.0, 10.0);
  Trace t = prl_trace("a", 0.0f, 10.0f);
  t.pred_xy.reset();
  t.pred_class = "car";
  QueryMetrics m = compute_query_metrics(r, &t);
  EXPECT_FALSE(m.error_m);
  EXPECT_FALSE(m.hit[2]);
  EXPECT_FALSE(*m.correct);
}

TEST(QueryMetrics, ObjectIdentificationIsClassOnly) {
  QaRecord r = coord_record("a", Task::object_identification, 5.0, 5.0, "bus");
  r.answer = "bus";
  Trace t;
  t.qa_id = "a";
  t.answer_text = "bus";
  t.pred_class = "bus";
  QueryMetrics m = compute_query_metrics(r, &t);
  EXPECT_FALSE(m.error_m);
  EXPECT_TRUE(*m.class_correct);
  EXPECT_TRUE(*m.correct);
}

TEST(QueryMetrics, ManeuverIsYesNoMatch) {
  QaRecord r;
  r.id = "m";
  r.task = Task::maneuver;
  r.answer = "yes";
  r.maneuver = "left";
  r.feasible = true;
  Trace t;
  t.answer_text = "yes";
  QueryMetrics m = compute_query_metrics(r, &t);
  EXPECT_FALSE(m.distance_from_ego);
  EXPECT_TRUE(*m.answer_correct);
  EXPECT_TRUE(*m.correct);
  t.answer_text = "no";
  m = compute_query_metrics(r, &t);
  EXPECT_FALSE(*m.answer_correct);
  EXPECT_FALSE(*m.correct);
}

}  // namespace
}  // namespace model
