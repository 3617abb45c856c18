// The PCD header, checked before PCL reads the file: PCL trusts POINTS and the binary sizes
// (reading past the end of a short file) and silently zero-fills x/y/z fields whose type it
// does not convert, so both are refused here with the file and header line named.
#include <charconv>
#include <cstring>
#include <fstream>

#include "model/input_file.h"
#include "model/io/parsers.h"

namespace model::io {
namespace {

constexpr size_t kMaxHeaderBytes = 64 * 1024;
constexpr uint64_t kMaxPoints = 100'000'000;    // a LiDAR scan holds well under a million
constexpr uint64_t kMaxPointBytes = 1'000'000;  // bytes of one point over all its fields
constexpr uint64_t kMaxBodyBytes = 512ull << 20;  // what PCL allocates for the points at once
constexpr uint64_t kMaxLzfRatio = 120;          // LZF packs at most ~90:1 (3 bytes per 264)

struct Line {
  int number = 0;
  std::vector<std::string_view> words;  // words[0] is the keyword
};

[[noreturn]] void fail(const std::string& path, int line, const std::string& why) {
  throw DataError(path + (line > 0 ? ": header line " + std::to_string(line) : std::string(": header")) + ": " + why);
}

uint64_t number(std::string_view word, const Line& l, const std::string& path, uint64_t max) {
  uint64_t v = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (ec != std::errc() || end != word.data() + word.size() || v > max)
    fail(path, l.number, std::string(l.words[0]) + ": '" + std::string(word) + "' is not a whole number in 0.." +
                             std::to_string(max));
  return v;
}

// Per-field values (SIZE, TYPE, COUNT) must come one per FIELDS entry.
void expect_per_field(const Line& l, size_t fields, const std::string& path) {
  if (fields == 0) fail(path, l.number, std::string(l.words[0]) + " before FIELDS");
  if (l.words.size() - 1 != fields)
    fail(path, l.number, std::string(l.words[0]) + " has " + std::to_string(l.words.size() - 1) + " values for " +
                             std::to_string(fields) + " FIELDS");
}

uint32_t read_u32(std::string_view bytes, size_t at) {
  uint32_t v;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

}  // namespace

PcdHeader parse_pcd_header(std::string_view bytes, uint64_t file_size, const std::string& path) {
  if (bytes.empty()) throw DataError(path + ": empty file, not a PCD scan");
  PcdHeader h;
  std::vector<Line> lines;
  size_t pos = 0;
  int number_of_line = 0;
  bool have_data = false, have_points = false, have_width = false, have_height = false;
  while (!have_data) {
    if (pos >= bytes.size() || pos >= kMaxHeaderBytes)
      fail(path, 0, "no DATA line in the first " + std::to_string(std::min(bytes.size(), kMaxHeaderBytes)) +
                        " bytes: not a PCD file");
    size_t nl = bytes.find('\n', pos);
    if (nl == std::string_view::npos) nl = bytes.size();
    std::string_view text = bytes.substr(pos, nl - pos);
    pos = nl + 1;
    ++number_of_line;
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    Line l{number_of_line, {}};
    for (size_t i = 0; i < text.size();) {
      while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
      size_t j = i;
      while (j < text.size() && text[j] != ' ' && text[j] != '\t') ++j;
      if (j > i) l.words.push_back(text.substr(i, j - i));
      i = j;
    }
    if (l.words.empty() || l.words[0][0] == '#') continue;
    for (char c : text)
      if (static_cast<unsigned char>(c) < 0x20 && c != '\t')
        fail(path, l.number, "control character in the header: not a PCD file");
    const std::string_view key = l.words[0];
    const size_t n = h.fields.size();
    if (key == "VERSION" || key == "VIEWPOINT") {
      continue;
    } else if (key == "FIELDS" || key == "COLUMNS") {
      if (n != 0) fail(path, l.number, "FIELDS given twice");
      if (l.words.size() < 2) fail(path, l.number, "FIELDS lists no field");
      for (size_t i = 1; i < l.words.size(); ++i) h.fields.push_back({std::string(l.words[i]), 4, 'F', 1});
    } else if (key == "SIZE") {
      expect_per_field(l, n, path);
      for (size_t i = 0; i < n; ++i) {
        h.fields[i].size = static_cast<int>(number(l.words[i + 1], l, path, 8));
        if (h.fields[i].size != 1 && h.fields[i].size != 2 && h.fields[i].size != 4 && h.fields[i].size != 8)
          fail(path, l.number, "SIZE of field '" + h.fields[i].name + "' must be 1, 2, 4 or 8");
      }
    } else if (key == "TYPE") {
      expect_per_field(l, n, path);
      for (size_t i = 0; i < n; ++i) {
        const std::string_view t = l.words[i + 1];
        if (t != "F" && t != "I" && t != "U")
          fail(path, l.number, "TYPE of field '" + h.fields[i].name + "' must be F, I or U, got '" + std::string(t) + "'");
        h.fields[i].type = t[0];
      }
    } else if (key == "COUNT") {
      expect_per_field(l, n, path);
      for (size_t i = 0; i < n; ++i) {
        h.fields[i].count = static_cast<int>(number(l.words[i + 1], l, path, 1'000'000));
        if (h.fields[i].count < 1) fail(path, l.number, "COUNT of field '" + h.fields[i].name + "' must be >= 1");
      }
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      if (l.words.size() != 2) fail(path, l.number, std::string(key) + " takes one number");
      const uint64_t v = number(l.words[1], l, path, kMaxPoints);
      if (key == "WIDTH") h.width = v, have_width = true;
      else if (key == "HEIGHT") h.height = v, have_height = true;
      else h.points = v, have_points = true;
    } else if (key == "DATA") {
      if (l.words.size() != 2) fail(path, l.number, "DATA takes one word: ascii, binary or binary_compressed");
      const std::string_view d = l.words[1];
      if (d == "ascii") h.data = PcdHeader::Data::ascii;
      else if (d == "binary") h.data = PcdHeader::Data::binary;
      else if (d == "binary_compressed") h.data = PcdHeader::Data::binary_compressed;
      else fail(path, l.number, "DATA must be ascii, binary or binary_compressed, got '" + std::string(d) + "'");
      have_data = true;
    } else {
      fail(path, l.number, "unknown keyword '" + std::string(key.substr(0, 40)) + "': not a PCD header");
    }
  }
  h.data_offset = std::min(pos, bytes.size());

  if (h.fields.empty()) fail(path, 0, "no FIELDS line");
  if (!have_width || !have_height) fail(path, 0, "WIDTH and HEIGHT are required");
  if (h.width * h.height > kMaxPoints) fail(path, 0, "WIDTH x HEIGHT is more than " + std::to_string(kMaxPoints) + " points");
  if (!have_points) h.points = h.width * h.height;
  if (h.points != h.width * h.height)
    fail(path, 0, "POINTS " + std::to_string(h.points) + " is not WIDTH x HEIGHT = " + std::to_string(h.width * h.height));
  for (const char* name : {"x", "y", "z", "intensity"}) {
    const PcdField* f = nullptr;
    for (const auto& g : h.fields)
      if (g.name == name) f = &g;
    if (!f && std::strcmp(name, "intensity") == 0) continue;  // PCL fills it with 0
    if (!f) fail(path, 0, std::string("FIELDS lacks '") + name + "'");
    if (f->type != 'F' || f->size != 4 || f->count != 1)
      fail(path, 0, std::string("field '") + name + "' is TYPE " + f->type + " SIZE " + std::to_string(f->size) +
                        " COUNT " + std::to_string(f->count) + "; this reader takes F 4 1 (float32) only");
  }
  for (const auto& f : h.fields) {
    h.point_bytes += static_cast<uint64_t>(f.size) * static_cast<uint64_t>(f.count);
    if (h.point_bytes > kMaxPointBytes) fail(path, 0, "a point is more than " + std::to_string(kMaxPointBytes) + " bytes");
  }
  const uint64_t body = h.points * h.point_bytes;
  const uint64_t left = file_size > h.data_offset ? file_size - h.data_offset : 0;
  if (body > kMaxBodyBytes)
    fail(path, 0, std::to_string(h.points) + " points x " + std::to_string(h.point_bytes) + " bytes is more than " +
                      std::to_string(kMaxBodyBytes >> 20) + " MiB of points");
  uint64_t values = 0;
  for (const auto& f : h.fields) values += static_cast<uint64_t>(f.count);
  // ASCII: each value takes at least a digit and a separator (the last newline may be missing).
  if (h.data == PcdHeader::Data::ascii && h.points * values * 2 > left + 1)
    fail(path, 0, "ascii data of " + std::to_string(left) + " bytes cannot hold " + std::to_string(h.points) +
                      " points of " + std::to_string(values) + " values: truncated");
  if (h.data == PcdHeader::Data::binary && body > left)
    fail(path, 0, "binary data of " + std::to_string(h.points) + " points x " + std::to_string(h.point_bytes) +
                      " bytes needs " + std::to_string(body) + " bytes, the file has " + std::to_string(left) +
                      " after the header: truncated");
  if (h.data == PcdHeader::Data::binary_compressed) {
    if (left < 8 || bytes.size() < h.data_offset + 8) fail(path, 0, "binary_compressed data lacks its two sizes: truncated");
    const uint32_t compressed = read_u32(bytes, h.data_offset), uncompressed = read_u32(bytes, h.data_offset + 4);
    if (uncompressed != body)
      fail(path, 0, "binary_compressed data unpacks to " + std::to_string(uncompressed) + " bytes, " +
                        std::to_string(h.points) + " points need " + std::to_string(body));
    if (compressed > left - 8)
      fail(path, 0, "binary_compressed data of " + std::to_string(compressed) + " bytes, the file has " +
                        std::to_string(left - 8) + ": truncated");
    if (body > 0 && (compressed == 0 || body / kMaxLzfRatio > compressed))
      fail(path, 0, "binary_compressed data of " + std::to_string(compressed) + " bytes cannot unpack to " +
                        std::to_string(body));
  }
  return h;
}

PcdHeader read_pcd_header(const std::string& path) {
  if (const std::string p = input_problem(path, "a PCD file"); !p.empty()) throw DataError(p);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path + ": cannot open the scan");
  std::string head(kMaxHeaderBytes + 8, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  if (in.bad()) throw DataError(path + ": read error");
  in.clear();
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size < 0) throw DataError(path + ": cannot tell the file size");
  return parse_pcd_header(head, static_cast<uint64_t>(size), path);
}

}  // namespace model::io
