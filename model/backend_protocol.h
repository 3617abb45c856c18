// The backend protocol (docs/backend.md): JSON lines between a client (the studio) and a model
// process. This is the parsing and formatting both sides share; no I/O, no model.
#pragma once

#include <string>
#include <vector>

#include "model/scene.h"

namespace model {

constexpr int kBackendProtocol = 1;

struct BackendSample {
  std::string token;
  std::string lidar_path;          // relative to the backend's dataroot; "" when points are inline
  std::vector<LidarPoint> points;  // decoded from base64 float32 rows of num_fields (4 or 5) values
  bool inline_points = false;
};

struct BackendRequest {
  std::string id = "null";  // the request's id as JSON text, repeated in the reply
  std::string op;           // "hello" | "encode" | "answer"
  BackendSample sample;     // encode, answer
  std::string question;     // answer
  std::string qa_id;        // answer, optional
};

// Parses one request line. Throws std::runtime_error "field: expected ..." for anything else;
// `id_out` receives the request's id whenever the line is an object that has one, so even a
// refused request gets its id back.
BackendRequest parse_backend_request(const std::string& line, std::string* id_out = nullptr);

// Decodes standard base64 (padding optional). Throws std::runtime_error on a bad character.
std::string base64_decode(const std::string& text);
std::string base64_encode(const std::string& bytes);

// A JSON string literal of `text` (invalid UTF-8 replaced).
std::string json_quote(const std::string& text);

// Reply lines (no newline). `fields` is a JSON object's members without braces, e.g.
// "\"trace\":{...}" or "".
std::string backend_ok(const std::string& id, const std::string& fields);
std::string backend_error(const std::string& id, const std::string& message);

// --- the client side: request lines out, reply lines in ---

// One request line (no newline) that parse_backend_request reads back as `r`: hello takes only
// the id; a sample goes by lidar_path, or inline as 5-field float32 rows when inline_points.
std::string format_backend_request(const BackendRequest& r);

struct BackendReply {
  std::string id = "null";  // as JSON text
  bool ok = false;
  std::string error;         // ok == false: the backend's one-line message
  std::string name, variant; // hello
  int protocol = 0;          // hello; 0 when absent
  std::string trace_json;    // answer: the `trace` object as one JSON line; "" when absent
};

// Parses one reply line. Throws std::runtime_error "field: expected ..." when the line is not a
// JSON object with a boolean `ok` (and a string `error` when ok is false, an object `trace`
// when present); the trace itself is checked by trace_from_json_line (model/trace.h).
BackendReply parse_backend_reply(const std::string& line);

}  // namespace model
