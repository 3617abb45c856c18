#include "model/analysis/triage_table.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "analysis_fixtures.h"

namespace model {
namespace {

using testing::coord_record;
using testing::proposal;
using testing::prl_trace;

// Five records: three answered (errors 0.2, 3.0, 1.0), one unanswered, one maneuver.
struct Fixture {
  std::vector<QaRecord> records;
  std::vector<Trace> traces;
  std::vector<TriageRow> rows;

  Fixture() {
    records.push_back(coord_record("s0/localization/0", Task::localization, 0, 10, "car"));
    records.push_back(coord_record("s0/single_step/0", Task::single_step, 5, 20, "truck"));
    records[1].relations = {"front"};
    records.push_back(coord_record("s1/multi_step/0", Task::multi_step, -8, 2, "pedestrian"));
    records[2].relations = {"left", "back"};
    records.push_back(coord_record("s1/localization/0", Task::localization, 0, 3, "bus"));
    QaRecord man;
    man.id = "s1/maneuver/0";
    man.task = Task::maneuver;
    man.question = "Can the ego vehicle continue straight?";
    man.answer = "no";
    records.push_back(man);

    traces.push_back(prl_trace("s0/localization/0", 0.0f, 10.2f));
    traces.push_back(prl_trace("s0/single_step/0", 5.0f, 23.0f));
    traces.back().pred_class = "truck";
    traces.back().proposals = {proposal(5, 23, 0.9f), proposal(5, 20, 0.1f)};
    traces.back().j_star = 0;
    traces.push_back(prl_trace("s1/multi_step/0", -8.0f, 3.0f));
    traces.back().pred_class = "car";
    traces.push_back(prl_trace("s1/maneuver/0", 0, 0));
    traces.back().pred_xy.reset();
    traces.back().answer_text = "no";

    auto by_id = index_traces(traces);
    LabelStatus labels[] = {LabelStatus::verified, LabelStatus::wrong, LabelStatus::unreviewed,
                            LabelStatus::unreviewed, LabelStatus::ambiguous};
    for (size_t i = 0; i < records.size(); ++i) {
      auto it = by_id.find(records[i].id);
      rows.push_back(make_triage_row(static_cast<int>(i), records[i], it == by_id.end() ? nullptr : it->second,
                                     nullptr, labels[i], i == 1 ? "Box is Offset" : ""));
    }
  }

  std::vector<int> view(const TriageFilter& f, TriageSort s = {}) const { return triage_view(rows, f, s); }
};

TEST(TriageTable, RowsCarryMetricsAndFailure) {
  Fixture fx;
  EXPECT_EQ(fx.rows[1].relations_text, "front");
  EXPECT_EQ(fx.rows[2].relations_text, "left, back");
  EXPECT_NEAR(*fx.rows[1].metrics.error_m, 3.0, 1e-6);
  EXPECT_EQ(fx.rows[1].failure.loc, LocFailure::retrieval_miss);
  EXPECT_TRUE(fx.rows[2].failure.class_miss);
  EXPECT_FALSE(fx.rows[3].metrics.has_trace);
}

TEST(TriageTable, NoFilterKeepsRecordOrder) {
  Fixture fx;
  EXPECT_EQ(fx.view({}), (std::vector<int>{0, 1, 2, 3, 4}));
}

TEST(TriageTable, FilterByTaskClassRelation) {
  Fixture fx;
  TriageFilter f;
  f.task = Task::localization;
  EXPECT_EQ(fx.view(f), (std::vector<int>{0, 3}));
  f = {};
  f.cls = "truck";
  EXPECT_EQ(fx.view(f), (std::vector<int>{1}));
  f = {};
  f.relation = "back";  // the second step of a multi-step record counts
  EXPECT_EQ(fx.view(f), (std::vector<int>{2}));
}

TEST(TriageTable, FilterByCorrectnessSkipsUnanswered) {
  Fixture fx;
  TriageFilter f;
  f.correctness = Correctness::correct;
  EXPECT_EQ(fx.view(f), (std::vector<int>{0, 4}));
  f.correctness = Correctness::incorrect;
  EXPECT_EQ(fx.view(f), (std::vector<int>{1, 2}));
}

TEST(TriageTable, FilterByErrorAboveAndRange) {
  Fixture fx;
  TriageFilter f;
  f.error_above = 1.0;  // strictly above: the 1.0 m record stays out
  EXPECT_EQ(fx.view(f), (std::vector<int>{1}));
  f.error_above = 0.99;
  EXPECT_EQ(fx.view(f), (std::vector<int>{1, 2}));
  f = {};
  f.error_range = {{0.0, 1.0}};
  EXPECT_EQ(fx.view(f), (std::vector<int>{0}));
}

TEST(TriageTable, FilterByLabelFailureAndText) {
  Fixture fx;
  TriageFilter f;
  f.label = LabelStatus::unreviewed;
  EXPECT_EQ(fx.view(f), (std::vector<int>{2, 3}));
  f = {};
  f.failure = LocFailure::retrieval_miss;
  EXPECT_EQ(fx.view(f), (std::vector<int>{1}));
  f = {};
  f.class_miss_only = true;
  EXPECT_EQ(fx.view(f), (std::vector<int>{2}));
  f = {};
  f.text = "  OFFSET truck ";  // every word, any case, note included
  EXPECT_EQ(fx.view(f), (std::vector<int>{1}));
  f.text = "offset bus";
  EXPECT_TRUE(fx.view(f).empty());
  f.text = "s1/";
  EXPECT_EQ(fx.view(f), (std::vector<int>{2, 3, 4}));
}

TEST(TriageTable, FiltersCombine) {
  Fixture fx;
  TriageFilter f;
  f.task = Task::localization;
  f.label = LabelStatus::verified;
  EXPECT_EQ(fx.view(f), (std::vector<int>{0}));
}

TEST(TriageTable, SortByErrorPutsMissingLastBothWays) {
  Fixture fx;
  TriageSort s{TriageColumn::error, true};
  EXPECT_EQ(fx.view({}, s), (std::vector<int>{0, 2, 1, 3, 4}));
  s.ascending = false;
  EXPECT_EQ(fx.view({}, s), (std::vector<int>{1, 2, 0, 3, 4}));
}

TEST(TriageTable, SortByOtherColumns) {
  Fixture fx;
  EXPECT_EQ(fx.view({}, {TriageColumn::distance, true}), (std::vector<int>{3, 2, 0, 1, 4}));
  EXPECT_EQ(fx.view({}, {TriageColumn::cls, true}), (std::vector<int>{3, 0, 2, 1, 4}));
  EXPECT_EQ(fx.view({}, {TriageColumn::id, false}), (std::vector<int>{2, 4, 3, 1, 0}));
  EXPECT_EQ(fx.view({}, {TriageColumn::record, false}), (std::vector<int>{4, 3, 2, 1, 0}));
  // Tasks in docs/qa_rules.md order; ties keep record order.
  EXPECT_EQ(fx.view({}, {TriageColumn::task, true}), (std::vector<int>{0, 3, 1, 2, 4}));
  EXPECT_EQ(fx.view({}, {TriageColumn::label, true}), (std::vector<int>{2, 3, 0, 1, 4}));
  EXPECT_EQ(fx.view({}, {TriageColumn::hit_2, false}), (std::vector<int>{0, 2, 1, 3, 4}));
  EXPECT_EQ(fx.view({}, {TriageColumn::relations, true}), (std::vector<int>{0, 3, 4, 1, 2}));
  for (int c = 0; c < kNumTriageColumns; ++c)
    EXPECT_EQ(fx.view({}, {static_cast<TriageColumn>(c), true}).size(), 5u) << triage_column_name(static_cast<TriageColumn>(c));
}

// Side B answers the same records: record 0 worse (2.0 m against 0.2 m), record 1 right where A
// is wrong (0.3 m, class truck), no answer for record 2, maneuver "yes" where A says "no".
std::vector<TriageRow> side_b_rows(const Fixture& fx) {
  std::vector<Trace> b;
  b.push_back(prl_trace("s0/localization/0", 0.0f, 12.0f));
  b.push_back(prl_trace("s0/single_step/0", 5.0f, 20.3f));
  b.back().pred_class = "truck";
  b.push_back(prl_trace("s1/maneuver/0", 0, 0));
  b.back().pred_xy.reset();
  b.back().answer_text = "yes";
  auto by_id = index_traces(b);
  std::vector<TriageRow> rows;
  for (size_t i = 0; i < fx.records.size(); ++i) {
    auto it = by_id.find(fx.records[i].id);
    rows.push_back(make_triage_row(static_cast<int>(i), fx.records[i], it == by_id.end() ? nullptr : it->second,
                                   nullptr, LabelStatus::unreviewed, ""));
  }
  return rows;
}

TEST(TriageTable, ComparisonFiltersAndColumnsUseSideB) {
  Fixture fx;
  const auto b = side_b_rows(fx);
  EXPECT_NEAR(*error_difference(fx.rows[0], b[0]), 1.8, 1e-5);
  EXPECT_NEAR(*error_difference(fx.rows[1], b[1]), -2.7, 1e-5);
  EXPECT_FALSE(error_difference(fx.rows[2], b[2])) << "B has no answer";
  TriageFilter f;
  f.comparison = Comparison::a_right_b_wrong;
  EXPECT_EQ(triage_view(fx.rows, f, {}, &b), (std::vector<int>{0, 4}));
  f.comparison = Comparison::a_wrong_b_right;
  EXPECT_EQ(triage_view(fx.rows, f, {}, &b), (std::vector<int>{1}));
  EXPECT_TRUE(triage_view(fx.rows, f, {}).empty()) << "nothing compared: no row matches";
  f.comparison = Comparison::any;
  f.difference_range = {-3.0, 0.0};
  EXPECT_EQ(triage_view(fx.rows, f, {}, &b), (std::vector<int>{1}));
  // Sorting by B's error and by the difference; rows without the value go last.
  EXPECT_EQ(triage_view(fx.rows, {}, {TriageColumn::error_b, true}, &b), (std::vector<int>{1, 0, 2, 3, 4}));
  EXPECT_EQ(triage_view(fx.rows, {}, {TriageColumn::error_diff, true}, &b), (std::vector<int>{1, 0, 2, 3, 4}));
  EXPECT_EQ(triage_view(fx.rows, {}, {TriageColumn::error_diff, false}, &b), (std::vector<int>{0, 1, 2, 3, 4}));
  std::vector<TriageRow> short_b(b.begin(), b.begin() + 2);
  EXPECT_THROW(triage_view(fx.rows, {}, {}, &short_b), std::logic_error);
}

TEST(TriageTable, DuplicateTraceIsAnError) {
  std::vector<Trace> t = {prl_trace("a", 0, 0), prl_trace("a", 1, 1)};
  EXPECT_THROW(index_traces(t), std::runtime_error);
}

}  // namespace
}  // namespace model
