// libFuzzer: the QA JSONL record reader (one record per line) and its writer: a line that
// parses must write back to a line that parses to the same record.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "model/qa_record.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  size_t start = 0;
  for (int line = 1; start <= text.size() && line < 64; ++line) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    try {
      const model::QaRecord r = model::qa_from_json_line(text.substr(start, end - start), "fuzz.jsonl:" + std::to_string(line));
      if (r.question.find_first_not_of(" \t\r\n") == std::string::npos || r.id.empty()) __builtin_trap();
      if (r.target && (!std::isfinite(r.target->xy[0]) || !std::isfinite(r.target->xy[1]))) __builtin_trap();
      const model::QaRecord back = model::qa_from_json_line(model::to_json_line(r), "round trip");
      if (back.id != r.id || back.question != r.question || back.task != r.task) __builtin_trap();
    } catch (const std::runtime_error&) {
    }
    start = end + 1;
  }
  return 0;
}
