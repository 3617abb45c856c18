#include "app/studio/annotation/journal_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "app/studio/annotation/checksums.h"
#include "model/output_file.h"

namespace app {

namespace {

constexpr std::string_view kCrcKey = ",\"crc\":\"";  // then 8 hex digits and "\"}"
constexpr size_t kCrcSuffix = 8 + 8 + 2;

std::string sys_error(const std::string& what, const std::string& path) {
  return path + ": " + what + ": " + std::strerror(errno);
}

void write_all(int fd, const std::string& data, const std::string& path) {
  size_t done = 0;
  while (done < data.size()) {
    ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(sys_error("write failed", path));
    }
    done += static_cast<size_t>(n);
  }
}

// Takes the advisory lock that keeps a second studio off the same journal (released by the
// kernel when the process dies, even by SIGKILL).
void lock_or_throw(int fd, const std::string& path) {
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    int err = errno;
    ::close(fd);
    if (err == EWOULDBLOCK)
      throw JournalError(path + ": the journal is open in another process (another studio on the same QA file?)");
    errno = err;
    throw JournalError(sys_error("cannot lock the journal", path));
  }
}

}  // namespace

std::string seal_line(const std::string& payload) {
  if (payload.size() < 3 || payload.front() != '{' || payload.back() != '}' ||
      payload.find('\n') != std::string::npos)
    throw std::invalid_argument("journal payload must be one non-empty JSON object on one line");
  std::string line = payload.substr(0, payload.size() - 1);
  line += kCrcKey;
  line += crc32_hex(payload);
  line += "\"}\n";
  return line;
}

std::optional<std::string> unseal_line(const std::string& line) {
  if (line.size() < kCrcSuffix + 2 || line.compare(line.size() - 2, 2, "\"}") != 0) return std::nullopt;
  size_t key = line.size() - kCrcSuffix;
  if (line.compare(key, kCrcKey.size(), kCrcKey) != 0) return std::nullopt;
  std::string payload = line.substr(0, key) + "}";
  if (line.compare(line.size() - 10, 8, crc32_hex(payload)) != 0) return std::nullopt;
  return payload;
}

void write_file_durably(const std::string& path, const std::string& content) { model::write_output(path, content); }

JournalFile::JournalFile(JournalFile&& o) noexcept
    : fd_(o.fd_), path_(std::move(o.path_)), size_(o.size_), file_size_(o.file_size_) {
  o.fd_ = -1;
}

JournalFile& JournalFile::operator=(JournalFile&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    path_ = std::move(o.path_);
    size_ = o.size_;
    file_size_ = o.file_size_;
    o.fd_ = -1;
  }
  return *this;
}

JournalFile::~JournalFile() {
  if (fd_ >= 0) ::close(fd_);
}

JournalFile JournalFile::adopt(const std::string& path, int fd, long long size, long long file_size) {
  JournalFile j;
  j.fd_ = fd;
  j.path_ = path;
  j.size_ = size;
  j.file_size_ = file_size;
  return j;
}

JournalFile JournalFile::create(const std::string& path, const std::string& first_payload) {
  std::string line = seal_line(first_payload);
  // Written beside it, fsynced, then linked into place: unlike a rename, that fails when the
  // name exists, so two studios starting on the same QA file cannot replace each other's journal.
  try {
    model::OutputFile f(path);
    f.write(line);
    if (!f.commit_new()) throw JournalError(path + ": journal exists already");
  } catch (const model::OutputError& e) {
    throw JournalError(std::string("cannot create the journal: ") + e.what());
  }
  int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw JournalError(sys_error("cannot open the new journal", path));
  lock_or_throw(fd, path);
  return adopt(path, fd, static_cast<long long>(line.size()), static_cast<long long>(line.size()));
}

JournalFile JournalFile::open(const std::string& path, std::vector<std::string>& payloads,
                              std::vector<std::string>& warnings) {
  int fd = ::open(path.c_str(), O_RDWR | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw JournalError(sys_error("cannot open the journal", path));
  lock_or_throw(fd, path);  // before reading, so nobody appends while we read
  std::string bytes;
  char buf[65536];
  for (;;) {
    ssize_t n = ::pread(fd, buf, sizeof buf, static_cast<off_t>(bytes.size()));
    if (n < 0) {
      if (errno == EINTR) continue;
      std::string msg = sys_error("cannot read the journal", path);
      ::close(fd);
      throw JournalError(msg);
    }
    if (n == 0) break;
    bytes.append(buf, static_cast<size_t>(n));
  }

  payloads.clear();
  size_t pos = 0, good_end = 0;
  int line_no = 0;
  while (pos < bytes.size()) {
    ++line_no;
    size_t nl = bytes.find('\n', pos);
    bool complete = nl != std::string::npos;
    std::string line = bytes.substr(pos, complete ? nl - pos : std::string::npos);
    size_t next = complete ? nl + 1 : bytes.size();
    std::optional<std::string> payload = complete ? unseal_line(line) : std::nullopt;
    if (!payload) {
      if (next < bytes.size()) {
        ::close(fd);
        throw JournalError(path + ": line " + std::to_string(line_no) +
                           ": checksum does not match its content, and lines follow it: the journal is "
                           "damaged (not a torn last write); refusing to replay it. Move it aside to start over.");
      }
      warnings.push_back(path + ": line " + std::to_string(line_no) + " is " +
                         (complete ? "damaged" : "incomplete") + " (" + std::to_string(bytes.size() - pos) +
                         " bytes; a crash while it was being written?): ignored and cut off; the " +
                         std::to_string(line_no - 1) + " lines before it are intact");
      break;
    }
    payloads.push_back(std::move(*payload));
    good_end = next;
    pos = next;
  }
  return adopt(path, fd, static_cast<long long>(good_end), static_cast<long long>(bytes.size()));
}

void JournalFile::cut_torn_tail() {
  if (fd_ < 0 || file_size_ == size_) return;
  if (::ftruncate(fd_, static_cast<off_t>(size_)) != 0 || ::fsync(fd_) != 0)
    throw JournalError(sys_error("cannot cut off the torn last line", path_));
  file_size_ = size_;
}

void JournalFile::append(const std::string& payload) {
  if (fd_ < 0) throw std::logic_error("JournalFile::append on a closed journal");
  std::string line = seal_line(payload);
  cut_torn_tail();  // never append after a torn line: it would become a damaged middle line
  try {
    write_all(fd_, line, path_);
    if (::fsync(fd_) != 0) throw std::runtime_error(sys_error("fsync failed", path_));
  } catch (...) {
    // Leave no half line behind for the next append to run into.
    if (::ftruncate(fd_, static_cast<off_t>(size_)) == 0) ::fsync(fd_);
    throw;
  }
  size_ += static_cast<long long>(line.size());
  file_size_ = size_;
}

}  // namespace app
