// Progress of a long command, the same for every command (sim, qa, eval, train, batch render):
//   "eval [#########.....................] 120/400 scans  3.2/s  ETA 1:27"
// redrawn in place on stderr when stderr is a terminal, and silent otherwise (a pipe, a log
// file, CI), so that logs hold results, not progress. Thread-safe: workers may call update().
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace model {

class Progress {
 public:
  // `what` names the command, `unit` what is counted ("keyframes", "scans", "steps").
  // `enabled` defaults to "stderr is a terminal"; pass false for --quiet.
  Progress(std::string what, int64_t total, std::string unit, bool enabled = stderr_is_terminal());
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // `done` of the total so far; `detail` is shown after the rate (e.g. a loss). Redraws at most
  // every 0.2 s, and always at the end.
  void update(int64_t done, const std::string& detail = "");
  // Ends the line (once); the destructor does it too.
  void finish();

  bool enabled() const { return enabled_; }
  static bool stderr_is_terminal();
  // The line update() would draw, without the bar's carriage return: for tests and logs.
  std::string line(int64_t done, double seconds, const std::string& detail) const;

 private:
  std::string what_, unit_;
  int64_t total_;
  bool enabled_, drawn_ = false, finished_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
  std::mutex mu_;
};

}  // namespace model
