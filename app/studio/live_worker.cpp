#include "app/studio/live_worker.h"

#include <cstdio>
#include <exception>
#include <utility>

namespace app {

LiveWorker::LiveWorker(std::unique_ptr<LiveSource> source)
    : source_(std::move(source)),
      restartable_(source_->restartable()),
      description_(source_->description()),
      thread_([this] { run(); }) {}

LiveWorker::~LiveWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    queue_.clear();
  }
  cv_.notify_all();
  source_->interrupt();
  thread_.join();
}

std::string LiveWorker::description() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return description_;
}

bool LiveWorker::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return running_job_ || !queue_.empty();
}

std::string LiveWorker::busy_text() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!running_job_) return queue_.empty() ? "" : "queued";
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - running_since_).count();
  const char* what = running_kind_ == LiveJobKind::answer ? "answering" : running_kind_ == LiveJobKind::start
                                                                              ? "starting"
                                                                              : "restarting";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s (%.1f s)", what, s);
  return buf;
}

void LiveWorker::submit(LiveJob job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (job.kind == LiveJobKind::answer)
      for (auto it = queue_.begin(); it != queue_.end();)
        it = it->kind == LiveJobKind::answer ? queue_.erase(it) : it + 1;
    queue_.push_back(std::move(job));
  }
  cv_.notify_all();
}

void LiveWorker::restart() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.clear();
    LiveJob job;
    job.kind = LiveJobKind::restart;
    queue_.push_back(std::move(job));
    if (running_job_) source_->interrupt();
  }
  cv_.notify_all();
}

std::optional<LiveResult> LiveWorker::poll() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (results_.empty()) return std::nullopt;
  LiveResult r = std::move(results_.front());
  results_.pop_front();
  return r;
}

std::optional<LiveResult> LiveWorker::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [this] { return !results_.empty() || (!running_job_ && queue_.empty()); });
  if (results_.empty()) return std::nullopt;
  LiveResult r = std::move(results_.front());
  results_.pop_front();
  return r;
}

void LiveWorker::run() {
  for (;;) {
    LiveJob job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [this] { return stop_ || !queue_.empty(); });
      if (stop_) return;
      job = std::move(queue_.front());
      queue_.pop_front();
      // An interrupt is meant for the jobs before a (re)start; under the lock, so the
      // destructor's, which comes after stop_, is never cleared.
      if (job.kind != LiveJobKind::answer) source_->clear_interrupt();
      running_job_ = true;
      running_kind_ = job.kind;
      running_since_ = std::chrono::steady_clock::now();
    }
    LiveResult r = execute(job);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      running_job_ = false;
      description_ = r.description;
      results_.push_back(std::move(r));
    }
    cv_.notify_all();
  }
}

LiveResult LiveWorker::execute(const LiveJob& job) {
  LiveResult r;
  r.kind = job.kind;
  r.for_id = job.for_id;
  try {
    switch (job.kind) {
      case LiveJobKind::start: source_->start(); break;
      case LiveJobKind::restart: source_->restart(); break;
      case LiveJobKind::answer: r.answer = source_->answer(job.scene, job.question, job.qa_id); break;
    }
  } catch (const LiveError& e) {
    r.error = e.what();
    r.unknown_words = e.unknown_words;
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  r.description = source_->description();
  return r;
}

}  // namespace app
