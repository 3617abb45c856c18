// Request parsing and reply formatting of the backend protocol (docs/backend.md).
#include "model/backend_protocol.h"

#include <cstring>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "model/io/parsers.h"

namespace model {

namespace {

using json = nlohmann::json;

constexpr const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

[[noreturn]] void bad(const std::string& field, const std::string& expected) {
  throw std::runtime_error(field + ": expected " + expected);
}

std::string get_string(const json& j, const char* key, bool required) {
  auto it = j.find(key);
  if (it == j.end()) {
    if (required) bad(key, "present");
    return "";
  }
  if (!it->is_string()) bad(key, "a string");
  return it->get<std::string>();
}

BackendSample read_sample(const json& j) {
  auto it = j.find("sample");
  if (it == j.end() || !it->is_object()) bad("sample", "an object {token, lidar_path | points, num_fields}");
  BackendSample s;
  s.token = get_string(*it, "token", true);
  s.lidar_path = get_string(*it, "lidar_path", false);
  auto pts = it->find("points");
  if (pts != it->end()) {
    if (!pts->is_string()) bad("sample.points", "a base64 string of float32 rows");
    int fields = 5;
    if (auto nf = it->find("num_fields"); nf != it->end()) {
      if (!nf->is_number_integer() || (nf->get<long long>() != 4 && nf->get<long long>() != 5))
        bad("sample.num_fields", "4 (x, y, z, intensity) or 5 (and ring)");
      fields = nf->get<int>();
    }
    s.points = io::parse_scan_bin(base64_decode(pts->get<std::string>()), "sample.points", fields);
    s.inline_points = true;
  }
  if (s.lidar_path.empty() && !s.inline_points) bad("sample", "lidar_path or points");
  return s;
}

}  // namespace

std::string base64_decode(const std::string& text) {
  std::string out;
  unsigned buf = 0;
  int bits = 0;
  for (char ch : text) {
    if (ch == '=') break;
    const char* p = ch ? std::strchr(kAlphabet, ch) : nullptr;
    if (!p) bad("base64", "only A-Z a-z 0-9 + / and = padding");
    buf = (buf << 6) | static_cast<unsigned>(p - kAlphabet);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((buf >> bits) & 0xff);
    }
  }
  return out;
}

std::string base64_encode(const std::string& bytes) {
  std::string out;
  unsigned buf = 0;
  int bits = 0;
  for (unsigned char c : bytes) {
    buf = (buf << 8) | c;
    bits += 8;
    while (bits >= 6) {
      bits -= 6;
      out += kAlphabet[(buf >> bits) & 63];
    }
  }
  if (bits) out += kAlphabet[(buf << (6 - bits)) & 63];
  while (out.size() % 4) out += '=';
  return out;
}

BackendRequest parse_backend_request(const std::string& line, std::string* id_out) {
  json j;
  try {
    j = json::parse(line);
  } catch (const json::exception& e) {
    bad("request", std::string("one JSON object per line (") + e.what() + ")");
  }
  if (!j.is_object()) bad("request", "a JSON object");
  BackendRequest r;
  if (auto it = j.find("id"); it != j.end()) r.id = it->dump();
  if (id_out) *id_out = r.id;
  r.op = get_string(j, "op", true);
  if (r.op == "hello") return r;
  if (r.op != "encode" && r.op != "answer") bad("op", "hello, encode or answer, got '" + r.op + "'");
  r.sample = read_sample(j);
  if (r.op == "answer") {
    r.question = get_string(j, "question", true);
    r.qa_id = get_string(j, "qa_id", false);
  }
  return r;
}

std::string format_backend_request(const BackendRequest& r) {
  std::string line = "{\"id\":" + r.id + ",\"op\":" + json_quote(r.op);
  if (r.op != "hello") {
    line += ",\"sample\":{\"token\":" + json_quote(r.sample.token);
    if (r.sample.inline_points) {
      std::string bytes(r.sample.points.size() * sizeof(LidarPoint), '\0');
      static_assert(sizeof(LidarPoint) == 5 * sizeof(float), "LidarPoint is 5 float32 fields");
      if (!bytes.empty()) std::memcpy(bytes.data(), r.sample.points.data(), bytes.size());
      line += ",\"points\":\"" + base64_encode(bytes) + "\",\"num_fields\":5";
    } else {
      line += ",\"lidar_path\":" + json_quote(r.sample.lidar_path);
    }
    line += "}";
  }
  if (r.op == "answer") {
    line += ",\"question\":" + json_quote(r.question);
    if (!r.qa_id.empty()) line += ",\"qa_id\":" + json_quote(r.qa_id);
  }
  return line + "}";
}

BackendReply parse_backend_reply(const std::string& line) {
  json j;
  try {
    j = json::parse(line);
  } catch (const json::parse_error& e) {
    bad("reply", "one JSON object per line, not JSON from byte " + std::to_string(e.byte));
  } catch (const json::exception& e) {  // e.g. out_of_range: a number no double holds (1e999)
    bad("reply", std::string("JSON numbers a double holds (") + e.what() + ")");
  }
  if (!j.is_object()) bad("reply", std::string("a JSON object, got ") + j.type_name());
  BackendReply r;
  if (auto it = j.find("id"); it != j.end()) r.id = it->dump();
  auto ok = j.find("ok");
  if (ok == j.end() || !ok->is_boolean()) bad("ok", "true or false");
  r.ok = ok->get<bool>();
  if (!r.ok) {
    r.error = get_string(j, "error", true);
    return r;
  }
  r.name = get_string(j, "name", false);
  r.variant = get_string(j, "variant", false);
  if (auto it = j.find("protocol"); it != j.end()) {
    if (!it->is_number_integer()) bad("protocol", "an integer");
    r.protocol = it->get<int>();
  }
  if (auto it = j.find("trace"); it != j.end()) {
    if (!it->is_object()) bad("trace", std::string("a trace record (an object), got ") + it->type_name());
    r.trace_json = it->dump(-1, ' ', false, json::error_handler_t::replace);
  }
  return r;
}

std::string json_quote(const std::string& text) {
  return json(text).dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string backend_ok(const std::string& id, const std::string& fields) {
  return "{\"id\":" + id + ",\"ok\":true" + (fields.empty() ? "" : "," + fields) + "}";
}

std::string backend_error(const std::string& id, const std::string& message) {
  return "{\"id\":" + id + ",\"ok\":false,\"error\":" + json_quote(message) + "}";
}

}  // namespace model
