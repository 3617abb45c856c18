// libFuzzer: both sides of the backend protocol (model/backend_protocol.h). Any line gives a
// request or a std::runtime_error naming the field, never a crash; an error reply is one valid
// JSON line; a request read back formats to a line that reads back the same; the client's reply
// reader and the trace reader behind it accept a reply or throw, and a reply's trace is one
// valid JSON line; base64 decodes what it encodes.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "model/backend_protocol.h"
#include "model/trace.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string line(reinterpret_cast<const char*>(data), size);
  std::string id = "null";
  try {
    const model::BackendRequest r = model::parse_backend_request(line, &id);
    if (r.op != "hello" && r.op != "encode" && r.op != "answer") __builtin_trap();
    if (r.op != "hello" && r.sample.token.empty() && r.sample.lidar_path.empty() && !r.sample.inline_points)
      __builtin_trap();
    if (model::parse_backend_request(model::format_backend_request(r)).op != r.op) __builtin_trap();
  } catch (const std::runtime_error& e) {
    const std::string reply = model::backend_error(id, e.what());
    if (!nlohmann::json::accept(reply) || reply.find('\n') != std::string::npos) __builtin_trap();
  }
  try {
    const model::BackendReply reply = model::parse_backend_reply(line);
    if (!reply.ok && reply.error.empty() && line.find("\"error\"") == std::string::npos) __builtin_trap();
    if (!reply.trace_json.empty()) {
      if (!nlohmann::json::accept(reply.trace_json) || reply.trace_json.find('\n') != std::string::npos) __builtin_trap();
      try {
        (void)model::trace_from_json_line(reply.trace_json, "reply.trace");
      } catch (const std::runtime_error&) {
      }
    }
  } catch (const std::runtime_error&) {
  }
  if (model::base64_decode(model::base64_encode(line)) != line) __builtin_trap();
  return 0;
}
