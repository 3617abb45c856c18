#include "model/analysis/error_histogram.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace model {

double ErrorHistogram::lo(int b) const { return b * bin_width; }

double ErrorHistogram::hi(int b) const {
  return b + 1 >= num_bins() ? std::numeric_limits<double>::infinity() : (b + 1) * bin_width;
}

int ErrorHistogram::bin_of(double error_m) const {
  if (!(error_m > 0)) return 0;  // 0, and NaN kept visible in the first bar rather than dropped
  double b = std::floor(error_m / bin_width);
  return b >= num_bins() - 1 ? num_bins() - 1 : static_cast<int>(b);
}

double adaptive_bin_width(const std::vector<std::optional<double>>& errors, const std::vector<int>& rows, int num_bins) {
  std::vector<double> v;
  for (int r : rows)
    if (const auto& e = errors.at(static_cast<size_t>(r)); e && std::isfinite(*e)) v.push_back(*e);
  if (v.empty() || num_bins < 2) return 0.5;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(std::ceil(0.9 * static_cast<double>(v.size()))) - 1);
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  const double p90 = v[k];
  for (double w : {0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0})
    if (w * (num_bins - 1) > p90) return w;
  return 50.0;
}

ErrorHistogram build_error_histogram(const std::vector<std::optional<double>>& errors, const std::vector<int>& rows,
                                     double bin_width, int num_bins) {
  if (!(bin_width > 0) || num_bins < 1)
    throw std::invalid_argument("error histogram: expected bin_width > 0 and num_bins >= 1 (got " +
                                std::to_string(bin_width) + ", " + std::to_string(num_bins) + ")");
  ErrorHistogram h;
  h.bin_width = bin_width;
  h.counts.assign(static_cast<size_t>(num_bins), 0);
  h.rows.assign(static_cast<size_t>(num_bins), {});
  for (int r : rows) {
    const auto& e = errors.at(static_cast<size_t>(r));
    if (!e) {
      ++h.missing;
      continue;
    }
    int b = h.bin_of(*e);
    ++h.counts[b];
    h.rows[b].push_back(r);
  }
  return h;
}

}  // namespace model
