#include "model/analysis/error_histogram.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace model {

double ErrorHistogram::lo(int b) const {
  return b == 0 && open_below ? -std::numeric_limits<double>::infinity() : origin + b * bin_width;
}

double ErrorHistogram::hi(int b) const {
  return b + 1 >= num_bins() ? std::numeric_limits<double>::infinity() : origin + (b + 1) * bin_width;
}

int ErrorHistogram::bin_of(double value) const {
  if (!(value > origin)) return 0;  // the origin, and NaN kept visible in the first bar rather than dropped
  double b = std::floor((value - origin) / bin_width);
  return b >= num_bins() - 1 ? num_bins() - 1 : static_cast<int>(b);
}

namespace {

// The 90th percentile rule of adaptive_bin_width over |value|.
double width_for(const std::vector<std::optional<double>>& values, const std::vector<int>& rows, int closed_bins) {
  std::vector<double> v;
  for (int r : rows)
    if (const auto& e = values.at(static_cast<size_t>(r)); e && std::isfinite(*e)) v.push_back(std::fabs(*e));
  if (v.empty() || closed_bins < 1) return 0.5;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(std::ceil(0.9 * static_cast<double>(v.size()))) - 1);
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  const double p90 = v[k];
  for (double w : {0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0})
    if (w * closed_bins > p90) return w;
  return 50.0;
}

}  // namespace

double adaptive_bin_width(const std::vector<std::optional<double>>& errors, const std::vector<int>& rows, int num_bins) {
  return width_for(errors, rows, num_bins - 1);
}

namespace {

void fill(ErrorHistogram& h, const std::vector<std::optional<double>>& values, const std::vector<int>& rows) {
  for (int r : rows) {
    const auto& e = values.at(static_cast<size_t>(r));
    if (!e) {
      ++h.missing;
      continue;
    }
    const int b = h.bin_of(*e);
    ++h.counts[b];
    h.rows[b].push_back(r);
  }
}

}  // namespace

ErrorHistogram build_error_histogram(const std::vector<std::optional<double>>& errors, const std::vector<int>& rows,
                                     double bin_width, int num_bins) {
  if (!(bin_width > 0) || num_bins < 1)
    throw std::invalid_argument("error histogram: expected bin_width > 0 and num_bins >= 1 (got " +
                                std::to_string(bin_width) + ", " + std::to_string(num_bins) + ")");
  ErrorHistogram h;
  h.bin_width = bin_width;
  h.counts.assign(static_cast<size_t>(num_bins), 0);
  h.rows.assign(static_cast<size_t>(num_bins), {});
  fill(h, errors, rows);
  return h;
}

ErrorHistogram build_difference_histogram(const std::vector<std::optional<double>>& values, const std::vector<int>& rows,
                                          int num_bins) {
  if (num_bins < 2 || num_bins % 2 != 0)
    throw std::invalid_argument("difference histogram: expected an even num_bins >= 2 (got " +
                                std::to_string(num_bins) + ")");
  ErrorHistogram h;
  // num_bins / 2 bars on each side of 0, the outer one of each side open.
  h.bin_width = width_for(values, rows, num_bins / 2 - 1 > 0 ? num_bins / 2 - 1 : 1);
  h.origin = -(num_bins / 2) * h.bin_width;
  h.open_below = true;
  h.counts.assign(static_cast<size_t>(num_bins), 0);
  h.rows.assign(static_cast<size_t>(num_bins), {});
  fill(h, values, rows);
  return h;
}

}  // namespace model
