#include "viz/figure_style.h"

#include <cmath>
#include <cstdio>

namespace viz {

std::string fmt_tick(float v, float step) {
  char buf[32];
  if (std::fabs(v) < 1e-9f) v = 0;
  if (step >= 1 && std::fabs(v - std::round(v)) < 1e-4f)
    std::snprintf(buf, sizeof buf, "%.0f", double(v));
  else if (step >= 0.1f)
    std::snprintf(buf, sizeof buf, "%.1f", double(v));
  else if (step >= 0.01f)
    std::snprintf(buf, sizeof buf, "%.2f", double(v));
  else
    std::snprintf(buf, sizeof buf, "%.3g", double(v));
  return buf;
}

float nice_step(float span, float n) {
  if (!(span > 0)) return 1;
  const float raw = span / n;
  const float p = std::pow(10.0f, std::floor(std::log10(raw)));
  for (float m : {1.0f, 2.0f, 2.5f, 5.0f, 10.0f})
    if (raw <= m * p) return m * p;
  return 10 * p;
}

}  // namespace viz
