// libFuzzer: the checkpoint header and config reader. The input is split into a header (JSON
// text) and tensor data, and the harness frames them with a correct checksum, so that
// mutations reach the JSON, config and tensor-table checks instead of stopping at the
// checksum. With the first byte odd the input is also read as a raw file (framing checks).
// libtorch's own deserializer (the optimiser blob) is out of scope.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "model/net/checkpoint_format.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 3) return 0;
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const size_t split = std::min<size_t>(size - 2, (size_t(data[1]) << 8 | data[2]) % (size - 2));
  const std::string header(all.substr(3, split > 0 ? split - 1 : 0));
  const std::string body(all.substr(std::min(size, 3 + header.size())));
  try {
    const std::string file = model::net::pack_checkpoint(header, body, "");  // the layout's views point into it
    const auto ck = model::net::parse_checkpoint(file, "fuzz.ckpt");
    if (ck.config.lm_heads < 1 || ck.config.d_model % ck.config.lm_heads != 0) __builtin_trap();
    size_t floats = 0;
    for (const auto& t : ck.tensors) {
      floats += t.count;
      for (size_t i = 0; i < t.count; ++i) {
        float v;
        std::memcpy(&v, ck.tensor_data.data() + (t.offset + i) * 4, 4);
        if (!std::isfinite(v)) __builtin_trap();
      }
    }
    if (floats * 4 != ck.tensor_data.size()) __builtin_trap();
  } catch (const std::runtime_error&) {
  }
  if (data[0] % 2) {
    try {
      model::net::parse_checkpoint(all, "fuzz-raw.ckpt");
    } catch (const std::runtime_error&) {
    }
  }
  return 0;
}
