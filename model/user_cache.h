// Derived data kept in the user's cache folder ($XDG_CACHE_HOME/spatiallidar, else
// ~/.cache/spatiallidar), never beside the input: a cache entry is a binary file stamped with
// the path, size and modification time of every input it was computed from, and it is used
// only while each stamp still matches. A missing, stale, truncated or foreign entry is simply
// rebuilt, so a broken cache can cost time but never change what the program shows.
#pragma once

#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace model {

// "" when neither XDG_CACHE_HOME nor HOME is set (then nothing is cached).
std::string user_cache_dir();

// What identifies one input's content for a cache: its absolute path, size and mtime (ns).
struct FileStamp {
  std::string path;
  uint64_t size = 0;
  int64_t mtime_ns = 0;
  bool operator==(const FileStamp& o) const { return path == o.path && size == o.size && mtime_ns == o.mtime_ns; }
};
// The stamp of `path` now; nullopt when it cannot be stat'ed.
std::optional<FileStamp> stamp_file(const std::string& path);

// Bytes of a cache entry, written and read field by field (little-endian host order, as the
// entry never leaves the machine that wrote it). Reading past the end or an absurd length
// throws CacheFormatError, which the loaders turn into "rebuild".
struct CacheFormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CacheWriter {
 public:
  void u64(uint64_t v) { raw(&v, sizeof v); }
  void i64(int64_t v) { raw(&v, sizeof v); }
  void i32(int32_t v) { raw(&v, sizeof v); }
  void f32(float v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  void boolean(bool v) { u8(v ? 1 : 0); }
  void u8(uint8_t v) { raw(&v, 1); }
  void str(const std::string& s) {
    u64(s.size());
    raw(s.data(), s.size());
  }
  void stamps(const std::vector<FileStamp>& s);
  const std::string& bytes() const { return bytes_; }

 private:
  void raw(const void* p, size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  std::string bytes_;
};

class CacheReader {
 public:
  explicit CacheReader(std::string bytes) : bytes_(std::move(bytes)) {}
  uint64_t u64() { return get<uint64_t>(); }
  int64_t i64() { return get<int64_t>(); }
  int32_t i32() { return get<int32_t>(); }
  float f32() { return get<float>(); }
  double f64() { return get<double>(); }
  uint8_t u8() { return get<uint8_t>(); }
  bool boolean();
  std::string str();
  // A count of items that each take at least `min_item_bytes`; throws when the rest of the
  // entry could not hold them (a corrupt count must not allocate gigabytes).
  size_t count(size_t min_item_bytes);
  std::vector<FileStamp> stamps();
  bool at_end() const { return pos_ == bytes_.size(); }
  uint64_t rest_checksum() const;  // FNV-1a over the bytes not read yet

 private:
  template <class T>
  T get() {
    T v;
    need(sizeof v);
    std::memcpy(&v, bytes_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  void need(size_t n) const;
  std::string bytes_;
  size_t pos_ = 0;
};

// The entry file for `kind` ("traces", "dataset") and a key (an absolute input path):
// <dir>/<kind>-<16 hex digits of a hash of key>.bin. "" when dir is "".
std::string cache_entry_path(const std::string& dir, const std::string& kind, const std::string& key);

// An entry's content when the file exists, starts with `magic`, every stamp it records still
// matches the file system and its body's checksum is right; nullopt otherwise (the caller rebuilds). The reader is positioned
// after the stamps.
std::optional<CacheReader> open_cache_entry(const std::string& entry_path, const std::string& magic);
// Writes magic + stamps + checksum + body atomically (model::OutputFile), creating the folder. Returns ""
// or why it could not be written (a read-only cache is not an error: the caller may log it).
std::string write_cache_entry(const std::string& entry_path, const std::string& magic,
                              const std::vector<FileStamp>& stamps, const std::string& body);

}  // namespace model
