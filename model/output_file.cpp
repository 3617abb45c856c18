#include "model/output_file.h"

#include "model/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <utility>

namespace model {

namespace fs = std::filesystem;

namespace {

std::string sys_message(const std::string& path, const std::string& what, int err) {
  return path + ": " + what + " (" + std::strerror(err) + ")";
}


std::string folder_of(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  return dir.empty() ? std::string(".") : dir.string();
}

// The inputs that exist, by device + inode (stat follows links), each with the name it was given.
using InputFiles = std::map<std::pair<dev_t, ino_t>, std::string>;

InputFiles stat_inputs(const std::vector<std::string>& inputs) {
  InputFiles files;
  for (const std::string& in : inputs) {
    struct stat s{};
    if (!in.empty() && ::stat(in.c_str(), &s) == 0) files.emplace(std::make_pair(s.st_dev, s.st_ino), in);
  }
  return files;
}

// Throws unless `path` may be written: an existing regular file (through links) that is none
// of the inputs, or a new name in an existing folder.
void check_one(const std::string& path, const InputFiles& inputs) {
  if (path.empty()) throw OutputError("an output file name is empty");
  struct stat out{};
  if (::stat(path.c_str(), &out) != 0) {
    const int err = errno;
    struct stat link{};
    if (err == ENOENT && ::lstat(path.c_str(), &link) == 0) return;  // a dangling link: rename replaces the link
    if (err != ENOENT) throw OutputError(sys_message(path, "cannot use as output", err));
    const std::string dir = folder_of(path);
    struct stat d{};
    if (::stat(dir.c_str(), &d) != 0) throw OutputError(path + ": cannot write: folder " + dir + " does not exist");
    if (!S_ISDIR(d.st_mode)) throw OutputError(path + ": cannot write: " + dir + " is not a folder");
    return;
  }
  if (!S_ISREG(out.st_mode))
    throw OutputError(path + ": refusing to write the output over " + std::string(file_kind_name(out.st_mode)) +
                      " (expected a regular file or a new name)");
  const auto in = inputs.find({out.st_dev, out.st_ino});
  if (in != inputs.end() && in->second == path)
    throw OutputError(path + ": is an input of this command; refusing to overwrite it: choose another output name");
  if (in != inputs.end())
    throw OutputError("output " + path + " is the input " + in->second +
                      " (the same file through a link); refusing to overwrite it: choose another output name");
}

// What identifies an output: device + inode when it exists, else its absolute normal path.
std::string identity(const std::string& path) {
  struct stat s{};
  if (::stat(path.c_str(), &s) == 0) return "inode " + std::to_string(s.st_dev) + ":" + std::to_string(s.st_ino);
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
  return "path " + (ec ? fs::absolute(path).lexically_normal().string() : p.string());
}

std::string random_suffix() {
  static thread_local std::mt19937_64 rng{(uint64_t(std::random_device{}()) << 32) ^ std::random_device{}() ^
                                          uint64_t(::getpid())};
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(rng()));
  return buf;
}

}  // namespace

void check_outputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs) {
  const InputFiles files = stat_inputs(inputs);
  std::map<std::string, size_t> seen;  // identity -> index of the output
  for (size_t i = 0; i < outputs.size(); ++i) {
    check_one(outputs[i], files);
    const auto [it, fresh] = seen.emplace(identity(outputs[i]), i);
    if (!fresh)
      throw OutputError("outputs " + outputs[it->second] + " and " + outputs[i] +
                        " are the same file; give each its own name");
  }
}

OutputFile::OutputFile(std::string path, const std::vector<std::string>& inputs, Durability durability)
    : path_(std::move(path)), durability_(durability) {
  check_one(path_, stat_inputs(inputs));
  const std::string dir = folder_of(path_);
  const std::string base = fs::path(path_).filename().string();
  for (int attempt = 0; attempt < 16 && fd_ < 0; ++attempt) {
    tmp_ = (fs::path(dir) / ("." + base + "." + random_suffix() + ".tmp")).string();
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    const int err = errno;
    if (fd_ < 0 && err != EEXIST) throw OutputError(sys_message(path_, "cannot create a file in " + dir, err));
  }
  if (fd_ < 0) throw OutputError(path_ + ": cannot create a temp file in " + dir + " (every random name taken)");
}

OutputFile::~OutputFile() { discard(); }

OutputFile::OutputFile(OutputFile&& o) noexcept
    : path_(std::move(o.path_)), tmp_(std::move(o.tmp_)), fd_(o.fd_), written_(o.written_), durability_(o.durability_) {
  o.fd_ = -1;
  o.tmp_.clear();
}

OutputFile& OutputFile::operator=(OutputFile&& o) noexcept {
  if (this != &o) {
    discard();
    path_ = std::move(o.path_);
    tmp_ = std::move(o.tmp_);
    fd_ = o.fd_;
    written_ = o.written_;
    durability_ = o.durability_;
    o.fd_ = -1;
    o.tmp_.clear();
  }
  return *this;
}

void OutputFile::discard() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
  tmp_.clear();
}

void OutputFile::write(const void* data, size_t bytes) {
  if (fd_ < 0) throw OutputError(path_ + ": write after the file was committed or discarded");
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::write(fd_, p, bytes);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      discard();
      throw OutputError(sys_message(path_, "write failed, nothing written", err));
    }
    p += n;
    bytes -= static_cast<size_t>(n);
    written_ += static_cast<size_t>(n);
  }
}

void OutputFile::close_checked() {
  if (fd_ < 0) throw OutputError(path_ + ": commit after the file was committed or discarded");
  if (durability_ == Durability::synced && ::fsync(fd_) != 0) {
    const int err = errno;
    discard();
    throw OutputError(sys_message(path_, "cannot flush to disk, nothing written", err));
  }
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int err = errno;
    discard();
    throw OutputError(sys_message(path_, "close failed, nothing written", err));
  }
}

void OutputFile::sync_folder() const {
  if (durability_ == Durability::bulk) return;
  // The folder's fsync makes the rename itself durable; filesystems without it answer EINVAL.
  const std::string dir = folder_of(path_);
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0) return;
  const int rc = ::fsync(dfd);
  const int err = errno;
  ::close(dfd);
  if (rc != 0 && err != EINVAL && err != EROFS)
    throw OutputError(sys_message(dir, "fsync of the folder failed after writing " + path_, err));
}

void OutputFile::commit() {
  close_checked();
  // The destination may have changed since construction (a FIFO planted meanwhile).
  struct stat s{};
  if (::stat(path_.c_str(), &s) == 0 && !S_ISREG(s.st_mode)) {
    discard();
    throw OutputError(path_ + ": became " + std::string(file_kind_name(s.st_mode)) + " while being written; not replaced");
  }
  if (::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    discard();
    throw OutputError(sys_message(path_, "cannot move the written file into place", err));
  }
  tmp_.clear();
  sync_folder();
}

bool OutputFile::commit_new() {
  close_checked();
  int rc = ::link(tmp_.c_str(), path_.c_str());
  int err = errno;
  struct stat s{};
  if (rc != 0 && (err == EPERM || err == EOPNOTSUPP || err == ENOSYS) && ::lstat(path_.c_str(), &s) != 0) {
    // A filesystem without hard links (FAT, some network mounts): rename, racy only between two
    // processes creating the same name within the same instant.
    rc = ::rename(tmp_.c_str(), path_.c_str());
    err = errno;
  }
  discard();  // the temp name; the content lives on under path_ when link() succeeded
  if (rc != 0 && err == EEXIST) return false;
  if (rc != 0) throw OutputError(sys_message(path_, "cannot create", err));
  sync_folder();
  return true;
}

void write_output(const std::string& path, const std::string& content, const std::vector<std::string>& inputs) {
  OutputFile f(path, inputs);
  f.write(content);
  f.commit();
}

}  // namespace model
