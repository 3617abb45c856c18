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

}  // namespace model
