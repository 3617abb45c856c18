// score_traces (what `score` prints) over hand-built records and traces: the counts per task,
// the split, the failure taxonomy with and without the target box, refused inputs; and the
// cross-record checks of check-traces.
#include <gtest/gtest.h>

#include "analysis_fixtures.h"
#include "model/analysis/eval_report.h"
#include "model/analysis/report_merge.h"

#include <nlohmann/json.hpp>
#include "model/analysis/trace_checks.h"

namespace {

using namespace model;
using namespace model::testing;

// A localization record at (10, 0) and a trace whose j* proposal sits on the target.
Trace hit_trace(const std::string& id, float px) {
  Trace t = prl_trace(id, px, 0);
  t.token_c = {{9.5f, 0}, {10.5f, 0}};
  t.proposals = {proposal(10, 0, 0.75f), proposal(30, 0, 0.25f)};
  t.proposals[0].s = 2, t.proposals[1].s = 1;
  t.j_star = 0;
  t.beta_index = {0, 1};
  t.beta = {0.5f, 0.5f};
  t.lm_ms = 2, t.prl_ms = 1, t.encoder_ms = 90;
  return t;
}

}  // namespace

TEST(ScoreTraces, CountsEveryTraceOfTheSplitOnce) {
  std::vector<QaRecord> recs = {coord_record("a", Task::localization, 10, 0), coord_record("b", Task::localization, 10, 0),
                                coord_record("c", Task::localization, 10, 0)};
  recs[2].split = "train";
  std::vector<Trace> traces = {hit_trace("a", 10.2f), hit_trace("b", 11.5f), hit_trace("c", 10)};
  ScoreOptions opt;
  opt.split = "val";
  const EvalReport rep = score_traces(traces, recs, {}, opt, "t.jsonl");
  const TaskMetrics& m = rep.tasks[static_cast<int>(Task::localization)];
  EXPECT_EQ(rep.queries, 2);
  EXPECT_EQ(rep.scans, 1);
  EXPECT_EQ(m.n, 2);
  EXPECT_EQ(m.within[0], 1);  // 0.2 m
  EXPECT_EQ(m.within[1], 1);  // 1.5 m misses 1 m
  EXPECT_EQ(m.within[2], 2);
  EXPECT_EQ(m.failures.total, 2);
  EXPECT_EQ(m.failures.count(LocFailure::none), 1);
  EXPECT_EQ(m.failures.count(LocFailure::refinement_miss), 1);
  EXPECT_DOUBLE_EQ(rep.mean_query_ms, 3);
  EXPECT_DOUBLE_EQ(rep.mean_encode_ms, 90);
  EXPECT_NE(report_tables(rep).find("from the traces' timing_ms"), std::string::npos);
  EXPECT_EQ(report_to_json(rep).find("peak_rss_mb"), std::string::npos);
}

// A model with a learned offset can leave the hull: its report says the ceiling columns are
// no bound, in the tables, the JSON, and a merged report of its shards.
TEST(ScoreTraces, ACeilingThatIsNoBoundIsSaidSo) {
  std::vector<QaRecord> recs = {coord_record("a", Task::localization, 10, 0)};
  std::vector<Trace> traces = {hit_trace("a", 10.2f)};
  ScoreOptions opt;
  opt.split = "val";
  EvalReport rep = score_traces(traces, recs, {}, opt, "t.jsonl");
  auto bound_in_json = [](const EvalReport& r) {
    const auto j = nlohmann::json::parse(report_to_json(r));
    return j.at("tasks").at("localization").at("prl_ceiling").at("is_a_bound").get<bool>();
  };
  EXPECT_EQ(report_tables(rep).find("not a bound"), std::string::npos);
  EXPECT_TRUE(bound_in_json(rep));
  rep.ceiling_is_bound = false;
  rep.timing_from_traces = false;  // as eval writes it: with its own latency and memory
  EXPECT_NE(report_tables(rep).find("not a bound on this model"), std::string::npos);
  EXPECT_FALSE(bound_in_json(rep));
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(report_to_json(rep));
  add_merge_data_json(rep, j);
  const EvalReport back = shard_report_from_json(j.dump(), "shard.json");
  EXPECT_FALSE(back.ceiling_is_bound);
  EXPECT_FALSE(merge_shard_reports({back}, {"shard.json"}).ceiling_is_bound);
}

TEST(ScoreTraces, TheTargetBoxDecidesPositivesWhereTheScanIsKnown) {
  // The j* centre is 2.5 m from the target centre: outside the 2 m rule, inside a long box.
  std::vector<QaRecord> recs = {coord_record("a", Task::localization, 10, 0)};
  Trace t = hit_trace("a", 13);
  t.proposals[0].p = {12.5f, 0};
  Scene sc;
  sc.sample_token = "s0";
  Box b;
  b.token = "tok-a";
  b.x = 10, b.y = 0, b.l = 6, b.w = 2, b.yaw = 0;
  sc.boxes = {b};
  const EvalReport without = score_traces({t}, recs, {}, {}, "t");
  const EvalReport with = score_traces({t}, recs, {sc}, {}, "t");
  EXPECT_EQ(without.tasks[0].failures.count(LocFailure::proposal_miss), 1);
  EXPECT_EQ(with.tasks[0].failures.count(LocFailure::refinement_miss), 1);
}

// Where each argmax-alpha proposal landed is counted where the scan is known, printed, written
// to the JSON, and summed over shards by merge-reports.
TEST(ScoreTraces, ArgmaxLandingIsCountedPrintedAndMerged) {
  std::vector<QaRecord> recs = {coord_record("a", Task::localization, 10, 0),
                                coord_record("b", Task::localization, 10, 0)};
  recs[1].target->annotation_token = "tok-a";  // both name the car at (10, 0)
  Trace ta = hit_trace("a", 10.2f);            // argmax at (10, 0): the target
  Trace tb = hit_trace("b", 30);
  tb.proposals[0].alpha = 0.1f, tb.proposals[1].alpha = 0.9f;  // argmax at (30, 0): a truck
  Scene sc;
  sc.sample_token = "s0";
  Box car, truck;
  car.token = "tok-a", car.cls = ObjectClass::car, car.x = 10, car.l = 4, car.w = 2;
  truck.token = "tok-t", truck.cls = ObjectClass::truck, truck.x = 30, truck.l = 8, truck.w = 2.5;
  sc.boxes = {car, truck};
  EvalReport rep = score_traces({ta, tb}, recs, {sc}, {}, "t");
  rep.timing_from_traces = false;  // as eval writes a shard: with its own latency and memory
  EXPECT_EQ(rep.object_shares.landed(ArgmaxLanding::target), 1);
  EXPECT_EQ(rep.object_shares.landed(ArgmaxLanding::other_class), 1);
  EXPECT_NE(report_tables(rep).find("| localization | 2 | 50.0 % | 0.0 % | 0.0 % | 50.0 % |"), std::string::npos)
      << report_tables(rep);
  const auto j = nlohmann::json::parse(report_to_json(rep));
  EXPECT_EQ(j.at("object_shares").at("argmax_landing").at("localization").at("other_class").get<int>(), 1);
  EXPECT_EQ(j.at("object_shares").at("argmax_landing").at("all").at("target").get<int>(), 1);
  rep.shard_count = 2;
  std::vector<EvalReport> shards;
  for (int i = 0; i < 2; ++i) {
    rep.shard_index = i;
    nlohmann::ordered_json shard = nlohmann::ordered_json::parse(report_to_json(rep));
    add_merge_data_json(rep, shard);
    shards.push_back(shard_report_from_json(shard.dump(), "shard.json"));
  }
  const EvalReport merged = merge_shard_reports(shards, {"s0.json", "s1.json"});
  EXPECT_EQ(merged.object_shares.landed(ArgmaxLanding::target), 2);
  EXPECT_EQ(merged.object_shares.landing[static_cast<int>(Task::localization)][static_cast<int>(ArgmaxLanding::other_class)], 2);
  EXPECT_EQ(score_traces({ta, tb}, recs, {}, {}, "t").object_shares.landed(), 0) << "no scan, no landing";
}

TEST(ScoreTraces, RefusesUnknownAndRepeatedIds) {
  std::vector<QaRecord> recs = {coord_record("a", Task::localization, 10, 0)};
  try {
    score_traces({hit_trace("zz", 10)}, recs, {}, {}, "t.jsonl");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "t.jsonl: qa_id 'zz' is not a record of the QA file");
  }
  EXPECT_THROW(score_traces({hit_trace("a", 10), hit_trace("a", 10)}, recs, {}, {}, "t"), std::runtime_error);
}

TEST(CheckTraceSet, NamesIdsSumsAndArgmax) {
  std::vector<QaRecord> recs = {coord_record("a", Task::localization, 10, 0)};
  Trace good = hit_trace("a", 10);
  Trace unknown = hit_trace("x", 10);
  Trace again = hit_trace("a", 10);
  again.proposals[0].alpha = 0.5f;   // alpha sums to 0.75
  again.j_star = 1;                  // s_1 = 1 < s_0 = 2
  again.sample_token = "other";
  const auto p = check_trace_set({good, unknown, again}, {2, 3, 4}, "t.jsonl", &recs, nullptr);
  std::vector<std::string> msgs;
  for (const auto& x : p) msgs.push_back(x.message());
  ASSERT_EQ(msgs.size(), 5u) << ::testing::PrintToString(msgs);
  EXPECT_EQ(msgs[0], "t.jsonl:3: qa_id: the id of a record of the QA file, no record 'x'");
  EXPECT_EQ(msgs[1], "t.jsonl:4: qa_id: one trace per question, 'a' also at line 2");
  EXPECT_EQ(msgs[2], "t.jsonl:4: proposals.alpha: a softmax over the proposals (summing to 1), sums to 0.75");
  EXPECT_EQ(msgs[3], "t.jsonl:4: j_star: an argmax of s (s = 2), proposal 1 has s = 1");
  EXPECT_EQ(msgs[4], "t.jsonl:4: sample_token: the QA record's sample_token 's0', got 'other'");
}
