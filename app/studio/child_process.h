// A child process started through `/bin/sh -c COMMAND` with pipes on its stdin, stdout and
// stderr, spoken to in lines with a deadline on every read and write: nothing here blocks
// past the deadline, whatever the child does (poll() on non-blocking pipes, SIGPIPE ignored).
// POSIX only. Not thread-safe, except interrupt(), which any thread may call.
#pragma once

#include <chrono>
#include <string>
#include <sys/types.h>

namespace app {

class ChildProcess {
 public:
  using Clock = std::chrono::steady_clock;

  // What read_line / write_line ended with.
  enum class Io {
    ok,
    timeout,      // the deadline passed
    closed,       // the child closed its end (EOF on stdout, EPIPE on stdin)
    interrupted,  // interrupt() was called
    too_long,     // a line longer than kMaxLine
  };
  static constexpr size_t kMaxLine = size_t(64) << 20;

  // Starts the child in its own process group. Throws std::runtime_error when it cannot.
  explicit ChildProcess(const std::string& command);
  ~ChildProcess();  // kill()
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  Io write_line(const std::string& line, Clock::time_point deadline);
  // One line without its newline. After Io::closed, partial() holds what came without one.
  Io read_line(std::string& line, Clock::time_point deadline);
  const std::string& partial() const { return buffer_; }

  // Wakes a read or write in progress (it returns Io::interrupted), or the next one.
  void interrupt();
  void clear_interrupt();

  // SIGKILL to the child's process group, then reaps it. Idempotent.
  void kill();
  // Reaps the child if it has exited (waiting up to `wait`); "" while it runs, else
  // "exited with status 3" / "was killed by signal 9 (Killed)".
  std::string exit_status(std::chrono::milliseconds wait = std::chrono::milliseconds(0));
  // The last lines the child wrote to stderr (at most ~2 KB), trimmed; each line is also
  // copied to the studio's stderr with `stderr_prefix` in front.
  std::string stderr_tail() const;
  std::string stderr_prefix = "backend: ";

 private:
  void drain_stderr();
  void end_stderr_line();
  void close_fds();
  pid_t pid_ = -1;
  bool reaped_ = false, killed_ = false;
  int status_ = 0;
  int in_ = -1, out_ = -1, err_ = -1;  // the child's stdin (we write), stdout, stderr (we read)
  int wake_[2] = {-1, -1};             // self-pipe of interrupt()
  std::string buffer_;                 // stdout bytes after the last full line
  std::string err_line_, err_tail_;
};

}  // namespace app
