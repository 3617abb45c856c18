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

std::array<Vec2, 4> box_corners(const BoxGlyph& b) {
  const float ca = std::cos(b.yaw), sa = std::sin(b.yaw), hl = b.l * 0.5f, hw = b.w * 0.5f;
  auto corner = [&](float u, float v) { return Vec2{b.c[0] + ca * u - sa * v, b.c[1] + sa * u + ca * v}; };
  return {corner(hl, hw), corner(-hl, hw), corner(-hl, -hw), corner(hl, -hw)};
}

Vec2 box_front(const BoxGlyph& b) {
  const float hl = b.l * 0.5f;
  return {b.c[0] + std::cos(b.yaw) * hl, b.c[1] + std::sin(b.yaw) * hl};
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
