// Histogram of per-query errors (m) for the triage view: fixed-width bins from 0, the last bin
// open-ended, and for each bar the rows that fall in it (so a click on a bar filters the table).
// The same bars hold signed values (the error difference of two models): bins from `origin`,
// with the first bin open below too.
#pragma once

#include <optional>
#include <vector>

namespace model {

struct ErrorHistogram {
  double bin_width = 0.5;
  double origin = 0;        // lower edge of bin 0 (unless open_below)
  bool open_below = false;  // bin 0 holds everything below lo(1) (lo(0) = -inf)
  std::vector<int> counts;             // per bin
  std::vector<std::vector<int>> rows;  // per bin, the row indices that fall in it (input order)
  int missing = 0;                     // rows without an error (no prediction, not a coordinate task)

  int num_bins() const { return static_cast<int>(counts.size()); }
  // Bin b holds values in [lo(b), hi(b)); the last bin holds everything from lo(last) up (hi = inf).
  double lo(int b) const;
  double hi(int b) const;
  // The bin a value falls in.
  int bin_of(double value) const;
};

// A bin width from {0.25, 0.5, 1, 2, 5, 10, 20, 50} m: the smallest for which the first
// num_bins - 1 bins hold 90 % of the selected rows' errors, so that the open last bar holds
// at most a tenth of them; 0.5 where no row has an error.
double adaptive_bin_width(const std::vector<std::optional<double>>& errors, const std::vector<int>& rows, int num_bins);

// `errors` is indexed by row; `rows` selects which rows to count (the filtered set).
// Throws std::invalid_argument for bin_width <= 0 or num_bins < 1.
ErrorHistogram build_error_histogram(const std::vector<std::optional<double>>& errors, const std::vector<int>& rows,
                                     double bin_width, int num_bins);

// Signed values (error B - error A per row): an even number of bins centred on 0, both outer
// bins open ("< -X m", "> X m"), the width from the same set as adaptive_bin_width so that
// the closed bins hold 90 % of |value|. Throws std::invalid_argument for num_bins < 2 or odd.
ErrorHistogram build_difference_histogram(const std::vector<std::optional<double>>& values, const std::vector<int>& rows,
                                          int num_bins);

}  // namespace model
