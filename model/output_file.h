// The one way this program writes a file: checked against the command's inputs, written to an
// exclusive temp file beside the destination, then renamed over it.
//
// An output is refused (OutputError, naming the paths) when
//  - it resolves, through symbolic and hard links (device + inode), to an input of the command;
//  - it exists and is not a regular file (a folder, FIFO, device, socket);
//  - two outputs of one command name the same file;
//  - its folder is missing.
// The temp file is created with O_CREAT | O_EXCL | O_NOFOLLOW under a random name, so nothing
// planted at a predictable name is followed or reused. Every write, fsync and close is checked;
// on any failure the temp file is removed and the destination keeps its old content.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace model {

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Checks every output against the inputs and against each other; throws OutputError for the
// first one refused. Inputs that do not exist are ignored (they cannot be overwritten).
// Call it before a long run so that a bad --out fails at once.
void check_outputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs);

// How far commit() goes. `synced` (the default) fsyncs the file and its folder, so the new
// content survives a power cut. `bulk` is for thousands of files that can be regenerated (the
// simulator's scans, from their seed): every write and close is still checked and the rename is
// still atomic for the program, but nothing waits for the disk.
enum class Durability { synced, bulk };

// A file being written. The temp file exists from construction to commit(); destroying an
// uncommitted OutputFile removes it, so an exception between the two leaves nothing behind.
class OutputFile {
 public:
  // Checks `path` against `inputs` (as check_outputs) and creates the temp file.
  explicit OutputFile(std::string path, const std::vector<std::string>& inputs = {},
                      Durability durability = Durability::synced);
  ~OutputFile();
  OutputFile(OutputFile&& other) noexcept;
  OutputFile& operator=(OutputFile&& other) noexcept;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(const void* data, size_t bytes);
  void write(const std::string& text) { write(text.data(), text.size()); }
  // fsync, close, check the destination once more, rename into place, fsync the folder.
  void commit();
  // As commit(), but only when the name is still free: link() instead of rename(), so of two
  // processes creating the same file exactly one succeeds. Returns false (and removes the temp
  // file) when the name exists.
  bool commit_new();
  // Removes the temp file now (also done by the destructor when not committed).
  void discard() noexcept;

  const std::string& path() const { return path_; }
  size_t bytes_written() const { return written_; }

 private:
  void close_checked();
  void sync_folder() const;
  std::string path_;
  std::string tmp_;
  int fd_ = -1;
  size_t written_ = 0;
  Durability durability_ = Durability::synced;
};

// One-shot form: the whole content at once.
void write_output(const std::string& path, const std::string& content, const std::vector<std::string>& inputs = {});

}  // namespace model
