#include "app/studio/frame_timer.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <ctime>

namespace app {

FrameTimes summarize_frame_times(std::vector<double> ms) {
  FrameTimes t;
  t.frames = static_cast<int>(ms.size());
  if (ms.empty()) return t;
  std::sort(ms.begin(), ms.end());
  const size_t n = ms.size();
  t.median = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
  t.p90 = ms[std::min(n - 1, static_cast<size_t>(0.9 * static_cast<double>(n)))];
  t.mean = std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(n);
  t.max = ms.back();
  return t;
}

double process_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

std::string format_frame_times(const FrameTimes& t) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "frames %d  median %.2f ms  p90 %.2f ms  mean %.2f ms  max %.2f ms", t.frames,
                t.median, t.p90, t.mean, t.max);
  return buf;
}

}  // namespace app
