// Progress lines on a terminal: see progress.h.
#include "model/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace model {

bool Progress::stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

Progress::Progress(std::string what, int64_t total, std::string unit, bool enabled)
    : what_(std::move(what)), unit_(std::move(unit)), total_(std::max<int64_t>(0, total)), enabled_(enabled) {}

Progress::~Progress() { finish(); }

std::string Progress::line(int64_t done, double seconds, const std::string& detail) const {
  constexpr int kWidth = 30;
  const int fill = total_ > 0 ? static_cast<int>(kWidth * std::min(done, total_) / total_) : kWidth;
  std::string bar(static_cast<size_t>(fill), '#');
  bar.resize(kWidth, '.');
  const double rate = seconds > 0 ? static_cast<double>(done) / seconds : 0.0;
  char eta[32] = "--:--";
  if (rate > 0 && done <= total_) {
    const long left = static_cast<long>(static_cast<double>(total_ - done) / rate + 0.5);
    std::snprintf(eta, sizeof eta, "%ld:%02ld", left / 60, left % 60);
  }
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s [%s] %lld/%lld %s  %.1f/s  ETA %s", what_.c_str(), bar.c_str(),
                static_cast<long long>(done), static_cast<long long>(total_), unit_.c_str(), rate, eta);
  return detail.empty() ? std::string(buf) : std::string(buf) + "  " + detail;
}

void Progress::update(int64_t done, const std::string& detail) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mu_);
  const auto now = std::chrono::steady_clock::now();
  if (finished_ || (done < total_ && drawn_ && now - last_ < std::chrono::milliseconds(200))) return;
  last_ = now;
  drawn_ = true;
  const std::string text = line(done, std::chrono::duration<double>(now - start_).count(), detail);
  std::fprintf(stderr, "\r%s\033[K", text.c_str());  // \033[K: clear what a longer line left
  std::fflush(stderr);
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mu_);
  if (finished_) return;
  finished_ = true;
  if (enabled_ && drawn_) std::fprintf(stderr, "\n"), std::fflush(stderr);
}

}  // namespace model
