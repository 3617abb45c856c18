// A file of checksummed lines, each made durable (write + fsync) before append() returns.
// Line format: a JSON object whose last member is "crc", the CRC-32 of the line without it:
//   {"seq":3,...,"crc":"1a2b3c4d"}   crc32 of {"seq":3,...}
// See docs/annotation.md. JSON itself is the caller's business; this file only sees bytes.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace app {

// A journal that cannot be used: damaged, of another source, locked by another process.
class JournalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// payload ("{...}", one line) -> payload with the crc member appended, plus '\n'.
std::string seal_line(const std::string& payload);
// line (without '\n') -> its payload when the crc matches, nullopt otherwise.
std::optional<std::string> unseal_line(const std::string& line);

// model::write_output: temp file beside `path`, fsynced, renamed over it, folder fsynced, so
// `path` holds the old content or the new, never a mix.
void write_file_durably(const std::string& path, const std::string& content);

class JournalFile {
 public:
  JournalFile() = default;
  JournalFile(JournalFile&& o) noexcept;
  JournalFile& operator=(JournalFile&& o) noexcept;
  JournalFile(const JournalFile&) = delete;
  JournalFile& operator=(const JournalFile&) = delete;
  ~JournalFile();

  // Creates `path` holding `first_payload` as its only line (temp file, fsync, link into place,
  // directory fsync: it exists complete or not at all) and opens it for appending. Throws
  // JournalError if it exists, also when another process created it a moment before.
  static JournalFile create(const std::string& path, const std::string& first_payload);
  // Opens an existing journal: `payloads` receives every line whose checksum holds. A torn or
  // damaged LAST line (a crash mid-write) is skipped and named in `warnings`, and cut off the
  // file by cut_torn_tail() or the next append(); a damaged line before the last throws
  // JournalError. open() itself never changes the file.
  static JournalFile open(const std::string& path, std::vector<std::string>& payloads,
                          std::vector<std::string>& warnings);

  // Appends one sealed line; returns only once write() and fsync() succeeded. On failure the
  // file is cut back to its previous length and std::runtime_error is thrown.
  void append(const std::string& payload);
  // Truncates a torn last line found by open() (fsynced), so the file ends on a complete line.
  void cut_torn_tail();

  const std::string& path() const { return path_; }
  bool is_open() const { return fd_ >= 0; }

 private:
  static JournalFile adopt(const std::string& path, int fd, long long size, long long file_size);
  int fd_ = -1;
  std::string path_;
  long long size_ = 0;       // bytes of complete, durable lines
  long long file_size_ = 0;  // bytes in the file (> size_ while a torn tail is still there)
};

}  // namespace app
