#include "model/user_cache.h"

#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "model/output_file.h"

namespace model {

namespace fs = std::filesystem;

namespace {
uint64_t fnv1a(const char* p, size_t n) {  // 64-bit FNV-1a: entry names and body checksums
  uint64_t h = 1469598103934665603ull;
  for (size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(p[i])) * 1099511628211ull;
  return h;
}
}  // namespace

std::string user_cache_dir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return (fs::path(xdg) / "spatiallidar").string();
  if (const char* home = std::getenv("HOME"); home && *home)
    return (fs::path(home) / ".cache" / "spatiallidar").string();
  return "";
}

std::optional<FileStamp> stamp_file(const std::string& path) {
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  FileStamp s;
  std::error_code ec;
  s.path = fs::absolute(path, ec).lexically_normal().string();
  if (ec) s.path = path;
  s.size = static_cast<uint64_t>(st.st_size);
  s.mtime_ns = static_cast<int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
  return s;
}

void CacheWriter::stamps(const std::vector<FileStamp>& s) {
  u64(s.size());
  for (const FileStamp& f : s) {
    str(f.path);
    u64(f.size);
    i64(f.mtime_ns);
  }
}

void CacheReader::need(size_t n) const {
  if (n > bytes_.size() - pos_)
    throw CacheFormatError("cache entry ends early: " + std::to_string(n) + " more bytes wanted at offset " +
                           std::to_string(pos_) + " of " + std::to_string(bytes_.size()));
}

uint64_t CacheReader::rest_checksum() const { return fnv1a(bytes_.data() + pos_, bytes_.size() - pos_); }

bool CacheReader::boolean() {
  const uint8_t v = u8();
  if (v > 1) throw CacheFormatError("cache entry: a boolean byte is " + std::to_string(v));
  return v == 1;
}

size_t CacheReader::count(size_t min_item_bytes) {
  const uint64_t n = u64();
  if (min_item_bytes && n > (bytes_.size() - pos_) / min_item_bytes)
    throw CacheFormatError("cache entry: a count of " + std::to_string(n) + " items does not fit in the " +
                           std::to_string(bytes_.size() - pos_) + " bytes left");
  return static_cast<size_t>(n);
}

std::string CacheReader::str() {
  const size_t n = count(1);
  std::string s(bytes_.data() + pos_, n);
  pos_ += n;
  return s;
}

std::vector<FileStamp> CacheReader::stamps() {
  std::vector<FileStamp> out(count(24));
  for (FileStamp& f : out) {
    f.path = str();
    f.size = u64();
    f.mtime_ns = i64();
  }
  return out;
}

std::string cache_entry_path(const std::string& dir, const std::string& kind, const std::string& key) {
  if (dir.empty()) return "";
  const uint64_t h = fnv1a(key.data(), key.size());
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return (fs::path(dir) / (kind + "-" + hex + ".bin")).string();
}

std::optional<CacheReader> open_cache_entry(const std::string& entry_path, const std::string& magic) {
  if (entry_path.empty()) return std::nullopt;
  std::ifstream in(entry_path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream ss;
  ss << in.rdbuf();
  CacheReader r(ss.str());
  try {
    std::string head(magic.size(), '\0');
    for (char& c : head) c = static_cast<char>(r.u8());
    if (head != magic) return std::nullopt;
    for (const FileStamp& s : r.stamps()) {
      const auto now = stamp_file(s.path);
      if (!now || !(*now == s)) return std::nullopt;
    }
    const uint64_t sum = r.u64();
    if (sum != r.rest_checksum()) return std::nullopt;  // damaged on disk
  } catch (const CacheFormatError&) {
    return std::nullopt;
  }
  return r;
}

std::string write_cache_entry(const std::string& entry_path, const std::string& magic,
                              const std::vector<FileStamp>& stamps, const std::string& body) {
  if (entry_path.empty()) return "no cache folder (neither XDG_CACHE_HOME nor HOME is set)";
  try {
    fs::create_directories(fs::path(entry_path).parent_path());
    CacheWriter head;
    head.stamps(stamps);
    head.u64(fnv1a(body.data(), body.size()));
    std::vector<std::string> inputs;
    for (const FileStamp& s : stamps) inputs.push_back(s.path);
    OutputFile out(entry_path, inputs, Durability::bulk);
    out.write(magic);
    out.write(head.bytes());
    out.write(body);
    out.commit();
  } catch (const std::exception& e) {
    return std::string("cache not written: ") + e.what();
  }
  return "";
}

}  // namespace model
