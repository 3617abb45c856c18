// LR schedule and progress logging.
#include "model/net/train_util.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>

#include <unistd.h>

#include "model/dataset.h"

namespace model::net {

double cosine_lr_factor(int64_t step, int64_t total, int64_t warmup) {
  if (step < warmup) return static_cast<double>(step + 1) / static_cast<double>(warmup);
  const double t = static_cast<double>(step - warmup) / static_cast<double>(std::max<int64_t>(1, total - warmup));
  return 0.5 * (1.0 + std::cos(M_PI * std::min(1.0, t)));
}

Logger::Logger(const std::string& path, bool quiet)
    : file_(path, std::ios::app), quiet_(quiet), progress_on_screen_(!quiet && ::isatty(STDOUT_FILENO) == 1) {}

void Logger::line(const std::string& text) { write(text, !quiet_); }

void Logger::write(const std::string& text, bool on_screen) {
  std::time_t now = std::time(nullptr);
  char ts[32];
  std::strftime(ts, sizeof ts, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  if (file_) file_ << ts << " " << text << "\n" << std::flush;
  if (on_screen) std::printf("%s\n", text.c_str()), std::fflush(stdout);
}

void Logger::progress(const std::string& what, int64_t done, int64_t total, double seconds, const std::string& detail,
                      int64_t global_done, int64_t global_total) {
  const double rate = seconds > 0 ? static_cast<double>(done) / seconds : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
  char buf[512];
  if (global_done >= 0)
    std::snprintf(buf, sizeof buf, "%s %lld/%lld %s %.2f/s ETA %d:%02d", what.c_str(), static_cast<long long>(global_done),
                  static_cast<long long>(global_total), detail.c_str(), rate, static_cast<int>(eta) / 60, static_cast<int>(eta) % 60);
  else
    std::snprintf(buf, sizeof buf, "%s %lld/%lld %s %.2f/s ETA %d:%02d", what.c_str(), static_cast<long long>(done),
                  static_cast<long long>(total), detail.c_str(), rate, static_cast<int>(eta) / 60, static_cast<int>(eta) % 60);
  // The log file keeps every progress line; the screen shows them only on a terminal, as the
  // other commands do (model/progress.h).
  write(buf, progress_on_screen_);
}

bool load_points_or_skip(Scene& scene, Logger& log, const std::string& what) {
  if (!scene.points.empty()) return true;
  try {
    load_points(scene);
    return true;
  } catch (const std::exception& e) {  // DataError for damaged content, runtime_error for an unreadable file
    scene.points.clear();
    log.line(std::string(e.what()) + " -> keyframe skipped (" + what + ")");
    return false;
  }
}

}  // namespace model::net
