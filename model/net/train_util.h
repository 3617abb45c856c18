// Small pieces the training programs share: the LR schedule, running means, and a logger
// that prints progress (loss, rate, ETA) and appends every line to a log file.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>

namespace model {
struct Scene;
}

namespace model::net {

// Linear warm-up over `warmup` steps, then cosine from 1 to 0 at `total`.
double cosine_lr_factor(int64_t step, int64_t total, int64_t warmup);

struct RunningMean {
  double sum = 0;
  int64_t n = 0;
  void add(double v) { sum += v; ++n; }
  double mean() const { return n ? sum / static_cast<double>(n) : 0.0; }
  void reset() { sum = 0; n = 0; }
};

class Logger {
 public:
  Logger(const std::string& path, bool quiet);
  void line(const std::string& text);
  // "<what> done/total (global step/total) <detail> <rate>/s ETA m:ss", to the log file, and
  // to stdout only when that is a terminal.
  void progress(const std::string& what, int64_t done, int64_t total, double seconds, const std::string& detail,
                int64_t global_done = -1, int64_t global_total = -1);

 private:
  std::ofstream file_;
  void write(const std::string& text, bool on_screen);
  bool quiet_;
  bool progress_on_screen_;  // progress lines reach stdout only when it is a terminal
};

// Loads `scene`'s points for a training pass unless they are loaded. A scan that cannot be
// read (gone, truncated, a NaN point) is logged as "<file>: <why> -> keyframe skipped (<what>)"
// and gives false, so one damaged file skips its keyframe instead of ending the run (as in eval).
bool load_points_or_skip(Scene& scene, Logger& log, const std::string& what);

}  // namespace model::net
