#include "model/analysis/error_histogram.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace model {
namespace {

TEST(ErrorHistogram, BinsAreHalfOpenWithOverflowLast) {
  std::vector<std::optional<double>> e = {0.0, 0.49, 0.5, 1.2, std::nullopt, 1.5, 99.0, 0.25};
  ErrorHistogram h = build_error_histogram(e, {0, 1, 2, 3, 4, 5, 6, 7}, 0.5, 4);
  ASSERT_EQ(h.num_bins(), 4);
  EXPECT_EQ(h.counts, (std::vector<int>{3, 1, 1, 2}));
  EXPECT_EQ(h.rows[0], (std::vector<int>{0, 1, 7}));
  EXPECT_EQ(h.rows[1], (std::vector<int>{2}));    // 0.5 starts the second bar
  EXPECT_EQ(h.rows[2], (std::vector<int>{3}));
  EXPECT_EQ(h.rows[3], (std::vector<int>{5, 6}));  // 1.5 and the far outlier
  EXPECT_EQ(h.missing, 1);
  EXPECT_DOUBLE_EQ(h.lo(2), 1.0);
  EXPECT_DOUBLE_EQ(h.hi(2), 1.5);
  EXPECT_TRUE(std::isinf(h.hi(3)));
}

TEST(ErrorHistogram, CountsOnlySelectedRows) {
  std::vector<std::optional<double>> e = {0.1, 0.2, 3.0};
  ErrorHistogram h = build_error_histogram(e, {2}, 1.0, 5);
  EXPECT_EQ(h.counts, (std::vector<int>{0, 0, 0, 1, 0}));
  EXPECT_EQ(h.rows[3], (std::vector<int>{2}));
}

// 65 records of which 22 miss by 5-30 m (the case a user met with fixed 0.5 m bins: a third
// of the records in the last bar): the width grows until the open last bar holds at most 10 %.
TEST(ErrorHistogram, AdaptiveWidthLeavesAtMostATenthInTheLastBar) {
  std::vector<std::optional<double>> e;
  for (int i = 0; i < 43; ++i) e.push_back(0.05 * i);          // 0 .. 2.1 m
  for (int i = 0; i < 22; ++i) e.push_back(5.0 + 25.0 * i / 21);  // 5 .. 30 m
  e.push_back(std::nullopt);
  std::vector<int> rows(e.size());
  for (size_t i = 0; i < rows.size(); ++i) rows[i] = static_cast<int>(i);
  const double w = adaptive_bin_width(e, rows, 10);
  EXPECT_DOUBLE_EQ(w, 5.0);  // 9 bins of 2 m stop at 18 m, below the 90th percentile (22.9 m)
  const ErrorHistogram h = build_error_histogram(e, rows, w, 10);
  EXPECT_LE(h.counts.back(), 65 / 10);
  EXPECT_EQ(h.missing, 1);
  // Small errors keep fine bins; no errors keep the default.
  EXPECT_DOUBLE_EQ(adaptive_bin_width(e, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, 10), 0.25);
  EXPECT_DOUBLE_EQ(adaptive_bin_width(e, {65}, 10), 0.5);
  EXPECT_DOUBLE_EQ(adaptive_bin_width(e, {}, 10), 0.5);
}

// B - A: bars centred on 0, both outer bars open, the width from |difference|.
TEST(ErrorHistogram, DifferenceBarsAreCentredOnZeroAndOpenAtBothEnds) {
  std::vector<std::optional<double>> d = {-0.9, -0.7, -0.5, -0.3, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5,
                                          0.6,  0.7,  0.8,  0.9,  -0.2, -0.4, -0.6, 40.0, -25.0, std::nullopt};
  std::vector<int> rows(d.size());
  for (size_t i = 0; i < rows.size(); ++i) rows[i] = static_cast<int>(i);
  // 90 % of the 20 |d| are <= 0.9: with 2 closed bars per side, 0.5 m bars reach 1 m.
  const ErrorHistogram h = build_difference_histogram(d, rows, 6);
  EXPECT_DOUBLE_EQ(h.bin_width, 0.5);
  EXPECT_DOUBLE_EQ(h.origin, -1.5);
  EXPECT_TRUE(std::isinf(h.lo(0)) && h.lo(0) < 0);
  EXPECT_DOUBLE_EQ(h.lo(1), -1.0);
  EXPECT_DOUBLE_EQ(h.lo(3), 0.0);
  EXPECT_TRUE(std::isinf(h.hi(5)));
  EXPECT_EQ(h.missing, 1);
  EXPECT_EQ(h.rows[0], (std::vector<int>{19}));  // -25: the open bottom bar
  EXPECT_EQ(h.rows[1], (std::vector<int>{0, 1, 17}));
  EXPECT_EQ(h.rows[2], (std::vector<int>{2, 3, 4, 15, 16}));  // [-0.5, 0)
  EXPECT_EQ(h.rows[3], (std::vector<int>{5, 6, 7, 8, 9}));    // [0, 0.5)
  EXPECT_EQ(h.rows[4], (std::vector<int>{10, 11, 12, 13, 14}));
  EXPECT_EQ(h.rows[5], (std::vector<int>{18}));  // 40: the open top bar
  // More bars, finer width; only the selected rows count.
  const ErrorHistogram fine = build_difference_histogram(d, rows, 10);
  EXPECT_DOUBLE_EQ(fine.bin_width, 0.25);
  EXPECT_EQ(fine.rows[3], (std::vector<int>{2, 3, 16}));  // [-0.5, -0.25)
  const ErrorHistogram one = build_difference_histogram(d, {18}, 6);  // only the 40 m: 50 m bars
  EXPECT_DOUBLE_EQ(one.bin_width, 50.0);
  EXPECT_EQ(one.counts, (std::vector<int>{0, 0, 0, 1, 0, 0}));
  EXPECT_THROW(build_difference_histogram(d, rows, 5), std::invalid_argument);
  EXPECT_THROW(build_difference_histogram(d, rows, 0), std::invalid_argument);
}

TEST(ErrorHistogram, RejectsBadBins) {
  EXPECT_THROW(build_error_histogram({}, {}, 0.0, 4), std::invalid_argument);
  EXPECT_THROW(build_error_histogram({}, {}, 0.5, 0), std::invalid_argument);
}

}  // namespace
}  // namespace model
