// The studio's side of the backend protocol (docs/backend.md): a model in a child process,
// spoken to in request / reply lines with a time limit on every request. Each failure throws
// std::runtime_error with one line that names the backend and what went wrong. A failure that
// leaves the line stream out of step (no answer in time, a line that is not a reply, the
// child's exit) stops the child; restart() starts it again.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>

#include "app/studio/child_process.h"
#include "model/backend_protocol.h"
#include "model/trace.h"

namespace app {

struct BackendOptions {
  std::string command;  // run through /bin/sh -c
  std::chrono::milliseconds timeout{30000};  // per request
  // `hello`, the first request, also waits for the backend's start-up (a model loading onto a
  // GPU, Python importing torch): it gets the longer of this and `timeout`.
  std::chrono::milliseconds startup_timeout{60000};
};

class BackendClient {
 public:
  explicit BackendClient(BackendOptions options);
  ~BackendClient();

  // Starts the child and says hello (name, variant, protocol 1).
  void start();
  void restart();  // stop() + start()
  void stop();
  bool running() const { return child_ != nullptr; }

  const std::string& name() const { return name_; }
  const std::string& variant() const { return variant_; }
  // "backend 'CMD'" (past 300 bytes shortened), the subject of every message.
  const std::string& label() const { return label_; }
  const BackendOptions& options() const { return options_; }
  pid_t pid() const { return child_ ? child_->pid() : -1; }

  void encode(const model::BackendSample& sample);
  // The reply's trace, read and checked like a trace file record (model::trace_from_json_line).
  model::Trace answer(const model::BackendSample& sample, const std::string& question, const std::string& qa_id);

  // From any thread: the request in progress (or the next) gives up, and the child is stopped,
  // until clear_interrupt().
  void interrupt();
  void clear_interrupt();

 private:
  model::BackendReply request(model::BackendRequest r, std::chrono::milliseconds limit);
  [[noreturn]] void fail_and_stop(const std::string& what);
  std::string exit_text(const std::string& op);

  BackendOptions options_;
  std::string label_, name_, variant_;
  std::unique_ptr<ChildProcess> child_;
  std::mutex child_mutex_;  // guards child_ against interrupt() from another thread
  std::atomic<bool> interrupted_{false};
  std::string stopped_why_;  // the failure that stopped the child
  long next_id_ = 1;
};

}  // namespace app
