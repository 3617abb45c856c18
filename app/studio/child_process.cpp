// posix_spawn rather than fork + exec: the studio has threads (the live workers, libtorch's),
// and after a fork only async-signal-safe calls are allowed; posix_spawn does the same
// fork/exec of /bin/sh with the file actions and signal set-up done safely.
#include "app/studio/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace app {

namespace {

constexpr size_t kTailBytes = 2048;

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error(what + ": " + std::strerror(errno)); }

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

void set_nonblocking(int fd) {
  const int flags = fcntl(fd, F_GETFL);
  if (flags < 0 || fcntl(fd, F_SETFL, flags | O_NONBLOCK) < 0) fail("fcntl O_NONBLOCK");
}

// Milliseconds until `deadline` for poll(), rounded up so a poll never returns before it.
int ms_until(ChildProcess::Clock::time_point deadline) {
  const auto left = deadline - ChildProcess::Clock::now();
  if (left <= ChildProcess::Clock::duration::zero()) return 0;
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(left).count() + 1;
  return ms > 1000000 ? 1000000 : static_cast<int>(ms);
}

}  // namespace

ChildProcess::ChildProcess(const std::string& command) {
  // A write to a backend that has exited must give EPIPE, not kill the studio.
  static std::once_flag sigpipe_once;
  std::call_once(sigpipe_once, [] { std::signal(SIGPIPE, SIG_IGN); });
  int in[2] = {-1, -1}, out[2] = {-1, -1}, err[2] = {-1, -1};
  if (pipe2(in, O_CLOEXEC) || pipe2(out, O_CLOEXEC) || pipe2(err, O_CLOEXEC) || pipe2(wake_, O_CLOEXEC | O_NONBLOCK)) {
    const int e = errno;
    for (int* p : {in, out, err}) close_fd(p[0]), close_fd(p[1]);
    close_fd(wake_[0]);
    close_fd(wake_[1]);
    errno = e;
    fail("cannot create the pipes for '" + command + "'");
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, in[0], 0);
  posix_spawn_file_actions_adddup2(&fa, out[1], 1);
  posix_spawn_file_actions_adddup2(&fa, err[1], 2);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // Its own process group, so kill() reaches what the shell started too; SIGPIPE back to the
  // default (an ignored signal stays ignored across exec) and no signal blocked.
  sigset_t def, none;
  sigemptyset(&def);
  sigaddset(&def, SIGPIPE);
  sigemptyset(&none);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setsigdefault(&attr, &def);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  std::string sh = "/bin/sh", dash_c = "-c", cmd = command;
  char* argv[] = {sh.data(), dash_c.data(), cmd.data(), nullptr};
  const int rc = posix_spawn(&pid_, "/bin/sh", &fa, &attr, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  close_fd(in[0]);
  close_fd(out[1]);
  close_fd(err[1]);
  in_ = in[1];
  out_ = out[0];
  err_ = err[0];
  if (rc != 0) {
    pid_ = -1;
    close_fds();
    errno = rc;
    fail("cannot start /bin/sh -c '" + command + "'");
  }
  set_nonblocking(in_);
  set_nonblocking(out_);
  set_nonblocking(err_);
}

ChildProcess::~ChildProcess() {
  close_fd(in_);  // a backend ends at EOF on its stdin: a moment for that, then SIGKILL
  if (pid_ > 0 && !killed_) exit_status(std::chrono::milliseconds(200));
  kill();
  close_fds();
}

void ChildProcess::close_fds() {
  close_fd(in_);
  close_fd(out_);
  close_fd(err_);
  close_fd(wake_[0]);
  close_fd(wake_[1]);
}

void ChildProcess::interrupt() {
  const char byte = 1;
  if (wake_[1] >= 0) (void)!::write(wake_[1], &byte, 1);  // a full pipe is already a pending wake-up
}

void ChildProcess::clear_interrupt() {
  char buf[64];
  while (wake_[0] >= 0 && ::read(wake_[0], buf, sizeof buf) > 0) {
  }
}

ChildProcess::Io ChildProcess::write_line(const std::string& line, Clock::time_point deadline) {
  const std::string data = line + "\n";
  size_t done = 0;
  while (done < data.size()) {
    if (in_ < 0) return Io::closed;
    pollfd fds[2] = {{in_, POLLOUT, 0}, {wake_[0], POLLIN, 0}};
    const int n = ::poll(fds, 2, ms_until(deadline));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("poll on the backend's stdin");
    if (fds[1].revents & POLLIN) return Io::interrupted;
    if (n == 0) return Io::timeout;
    if (fds[0].revents & (POLLERR | POLLHUP)) return Io::closed;
    const ssize_t w = ::write(in_, data.data() + done, data.size() - done);
    if (w > 0) done += static_cast<size_t>(w);
    else if (w < 0 && errno == EPIPE) return Io::closed;
    else if (w < 0 && errno != EAGAIN && errno != EINTR) fail("write to the backend's stdin");
  }
  return Io::ok;
}

ChildProcess::Io ChildProcess::read_line(std::string& line, Clock::time_point deadline) {
  for (;;) {
    const size_t nl = buffer_.find('\n');
    if (nl != std::string::npos) {
      line.assign(buffer_, 0, nl);
      buffer_.erase(0, nl + 1);
      return Io::ok;
    }
    if (buffer_.size() > kMaxLine) return Io::too_long;
    if (out_ < 0) return Io::closed;
    pollfd fds[3] = {{out_, POLLIN, 0}, {wake_[0], POLLIN, 0}, {err_, POLLIN, 0}};
    const int n = ::poll(fds, err_ >= 0 ? 3 : 2, ms_until(deadline));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("poll on the backend's stdout");
    if (fds[1].revents & POLLIN) return Io::interrupted;
    if (n == 0) return Io::timeout;
    if (err_ >= 0 && fds[2].revents) drain_stderr();
    if (!(fds[0].revents & (POLLIN | POLLHUP | POLLERR))) continue;
    char buf[65536];
    const ssize_t r = ::read(out_, buf, sizeof buf);
    if (r > 0) buffer_.append(buf, static_cast<size_t>(r));
    else if (r == 0) close_fd(out_);
    else if (errno != EAGAIN && errno != EINTR) close_fd(out_);
  }
}

void ChildProcess::end_stderr_line() {
  std::fprintf(stderr, "%s%s\n", stderr_prefix.c_str(), err_line_.c_str());
  err_tail_ += err_line_ + "\n";
  err_line_.clear();
}

void ChildProcess::drain_stderr() {
  char buf[4096];
  for (;;) {
    const ssize_t r = err_ >= 0 ? ::read(err_, buf, sizeof buf) : 0;
    if (r < 0 && (errno == EAGAIN || errno == EINTR)) break;
    if (r <= 0) {  // EOF: what is left without a newline is a line too
      close_fd(err_);
      if (!err_line_.empty()) end_stderr_line();
      break;
    }
    for (ssize_t i = 0; i < r; ++i) {
      if (buf[i] == '\n') end_stderr_line();
      else if (err_line_.size() < kTailBytes) err_line_ += buf[i];
    }
  }
  if (err_tail_.size() > kTailBytes) {
    const size_t cut = err_tail_.find('\n', err_tail_.size() - kTailBytes);
    err_tail_.erase(0, cut == std::string::npos ? err_tail_.size() - kTailBytes : cut + 1);
  }
}

std::string ChildProcess::stderr_tail() const {
  std::string t = err_tail_ + err_line_;
  if (t.size() > kTailBytes) {
    size_t cut = t.find('\n', t.size() - kTailBytes);
    t.erase(0, cut == std::string::npos ? t.size() - kTailBytes : cut + 1);
  }
  while (!t.empty() && (t.back() == '\n' || t.back() == ' ' || t.back() == '\r')) t.pop_back();
  return t;
}

void ChildProcess::kill() {
  if (pid_ <= 0 || killed_) return;
  killed_ = true;
  ::kill(-pid_, SIGKILL);  // the group: what the shell started too
  if (!reaped_) {
    ::kill(pid_, SIGKILL);  // in case it left its group
    while (waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
    }
    reaped_ = true;
  }
  close_fd(in_);
}

std::string ChildProcess::exit_status(std::chrono::milliseconds wait) {
  const auto until = Clock::now() + wait;
  while (!reaped_ && pid_ > 0) {
    const pid_t r = waitpid(pid_, &status_, WNOHANG);
    if (r == pid_) {
      reaped_ = true;
      break;
    }
    if (r < 0 && errno != EINTR) return "could not be waited for (" + std::string(std::strerror(errno)) + ")";
    if (Clock::now() >= until) return "";
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  // What it said last is in the stderr pipe until we read it.
  for (int i = 0; i < 20 && err_ >= 0; ++i) {
    pollfd fd{err_, POLLIN, 0};
    if (::poll(&fd, 1, 10) > 0) drain_stderr();
    else break;
  }
  if (WIFEXITED(status_)) return "exited with status " + std::to_string(WEXITSTATUS(status_));
  if (WIFSIGNALED(status_))
    return "was killed by signal " + std::to_string(WTERMSIG(status_)) + " (" + strsignal(WTERMSIG(status_)) + ")";
  return "stopped";
}

}  // namespace app
