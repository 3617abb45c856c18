// A live source on its own thread: the UI queues jobs (start, answer, restart) and polls for
// results once a frame, so neither a long forward pass nor a backend that hangs ever stalls
// a frame. One worker per comparison side.
#pragma once

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/studio/live_source.h"

namespace app {

enum class LiveJobKind { start, answer, restart };

struct LiveJob {
  LiveJobKind kind = LiveJobKind::answer;
  model::Scene scene;    // answer: a copy with its points (the UI may show another meanwhile)
  std::string question, qa_id;
  std::string for_id;    // the record it answers, "" for a typed question
};

struct LiveResult {
  LiveJobKind kind = LiveJobKind::answer;
  std::string for_id;
  std::optional<LiveAnswer> answer;  // set when an answer job succeeded
  std::string error;                 // "" on success
  std::vector<std::string> unknown_words;
  std::string description;           // the source's, after the job
};

class LiveWorker {
 public:
  explicit LiveWorker(std::unique_ptr<LiveSource> source);
  ~LiveWorker();  // interrupts the job in progress and joins
  LiveWorker(const LiveWorker&) = delete;
  LiveWorker& operator=(const LiveWorker&) = delete;

  std::string description() const;
  bool restartable() const { return restartable_; }
  // A job is queued or running; what it is and for how long the running one has run.
  bool busy() const;
  std::string busy_text() const;  // "answering (2.4 s)", "starting (0.3 s)", "" when idle

  // Queues `job`; an answer not started yet is dropped for it (the newest question wins).
  void submit(LiveJob job);
  // Interrupts the job in progress, drops the queue and queues a restart.
  void restart();
  // The next finished job's result, without waiting.
  std::optional<LiveResult> poll();
  // Waits for the next result; nullopt when nothing is queued, running or unread. Start-up only.
  std::optional<LiveResult> wait();

 private:
  void run();
  LiveResult execute(const LiveJob& job);

  std::unique_ptr<LiveSource> source_;
  const bool restartable_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<LiveJob> queue_;
  std::deque<LiveResult> results_;
  bool running_job_ = false;
  LiveJobKind running_kind_ = LiveJobKind::answer;
  std::chrono::steady_clock::time_point running_since_;
  bool stop_ = false;
  std::string description_;
  std::thread thread_;  // last: started once everything above exists
};

}  // namespace app
