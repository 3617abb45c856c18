// Histogram of per-query errors (m) for the triage view: fixed-width bins from 0, the last bin
// open-ended, and for each bar the rows that fall in it (so a click on a bar filters the table).
#pragma once

#include <optional>
#include <vector>

namespace model {

struct ErrorHistogram {
  double bin_width = 0.5;
  std::vector<int> counts;             // per bin
  std::vector<std::vector<int>> rows;  // per bin, the row indices that fall in it (input order)
  int missing = 0;                     // rows without an error (no prediction, not a coordinate task)

  int num_bins() const { return static_cast<int>(counts.size()); }
  // Bin b holds errors in [lo(b), hi(b)); the last bin holds everything from lo(last) up (hi = inf).
  double lo(int b) const;
  double hi(int b) const;
  // The bin an error falls in.
  int bin_of(double error_m) const;
};

// A bin width from {0.25, 0.5, 1, 2, 5, 10, 20, 50} m: the smallest for which the first
// num_bins - 1 bins hold 90 % of the selected rows' errors, so that the open last bar holds
// at most a tenth of them; 0.5 where no row has an error.
double adaptive_bin_width(const std::vector<std::optional<double>>& errors, const std::vector<int>& rows, int num_bins);

// `errors` is indexed by row; `rows` selects which rows to count (the filtered set).
// Throws std::invalid_argument for bin_width <= 0 or num_bins < 1.
ErrorHistogram build_error_histogram(const std::vector<std::optional<double>>& errors, const std::vector<int>& rows,
                                     double bin_width, int num_bins);

}  // namespace model
