#include "model/net/checkpoint_format.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace model::net {

namespace {

constexpr char kMagic[8] = {'S', 'L', 'L', 'M', 'C', 'K', 'P', 'T'};
constexpr uint32_t kFormat = kCheckpointFormat;

uint64_t fnv1a(const char* data, size_t n) {
  uint64_t h = 1469598103934665603ULL;
  for (size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ULL;
  }
  return h;
}

template <class T>
void put(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw std::runtime_error(path + ": not a usable SpatialLiDAR-LM checkpoint: " + why);
}

const nlohmann::json& field(const nlohmann::json& j, const char* name, const std::string& path,
                            const std::string& where) {
  if (!j.is_object()) refuse(path, where + ": expected a JSON object");
  auto it = j.find(name);
  if (it == j.end()) refuse(path, where + ": field '" + name + "' missing");
  return *it;
}

int64_t whole_number(const nlohmann::json& v, const std::string& path, const std::string& what) {
  if (!v.is_number_integer()) refuse(path, what + ": expected a whole number, got " + v.dump());
  if (v.is_number_unsigned() && v.get<uint64_t>() > uint64_t(INT64_MAX)) refuse(path, what + ": out of range");
  return v.get<int64_t>();
}

std::vector<TensorEntry> tensor_table(const nlohmann::json& table, size_t floats, const std::string& path) {
  if (!table.is_array()) refuse(path, "header field 'tensors': expected an array");
  std::vector<TensorEntry> out;
  size_t off = 0;
  for (size_t k = 0; k < table.size(); ++k) {
    const auto& e = table[k];
    const std::string at = "tensor #" + std::to_string(k);
    const auto& name = field(e, "name", path, at);
    if (!name.is_string()) refuse(path, at + ": field 'name': expected a string");
    TensorEntry t;
    t.name = name.get<std::string>();
    const std::string where = at + " '" + t.name.substr(0, 80) + "'";
    const auto& dims = field(e, "shape", path, where);
    if (!dims.is_array() || dims.size() > 8) refuse(path, where + ": shape: expected an array of at most 8 sizes");
    // Each size is checked before it is multiplied or handed to libtorch: negative, overflowing
    // or larger than the data it would describe.
    const size_t room = floats - off;
    size_t n = 1;
    for (const auto& d : dims) {
      if (!d.is_number_unsigned()) refuse(path, where + ": shape: sizes must be whole numbers >= 0, got " + d.dump());
      const uint64_t v = d.get<uint64_t>();
      if (v != 0 && n > room / v)
        refuse(path, where + ": shape " + dims.dump() + " runs past the tensor data (" + std::to_string(floats) +
                         " floats, " + std::to_string(room) + " left)");
      n *= static_cast<size_t>(v);
      t.shape.push_back(static_cast<int64_t>(v));
    }
    if (n > room) refuse(path, where + ": runs past the tensor data");
    t.offset = off;
    t.count = n;
    off += n;
    out.push_back(std::move(t));
  }
  if (off != floats) refuse(path, "tensor table covers " + std::to_string(off) + " of " + std::to_string(floats) + " floats");
  return out;
}

}  // namespace

std::string pack_checkpoint(const std::string& header_json, std::string_view tensor_data, std::string_view optimizer) {
  std::string out(kMagic, 8);
  put<uint32_t>(out, kFormat);
  put<uint64_t>(out, header_json.size());
  out += header_json;
  put<uint64_t>(out, tensor_data.size());
  out += tensor_data;
  put<uint64_t>(out, optimizer.size());
  out += optimizer;
  put<uint64_t>(out, fnv1a(out.data(), out.size()));
  return out;
}

CheckpointLayout parse_checkpoint(std::string_view data, const std::string& path) {
  if (data.size() < 8 + 4 + 8 || std::memcmp(data.data(), kMagic, 8) != 0)
    refuse(path, "wrong magic bytes (expected 'SLLMCKPT'); is this a checkpoint of this program?");
  size_t pos = 8;
  auto take = [&](uint64_t n, const char* what) {
    if (n > data.size() - pos)
      refuse(path, std::string("truncated inside ") + what + " (file has " + std::to_string(data.size()) + " bytes)");
    const size_t at = pos;
    pos += static_cast<size_t>(n);
    return at;
  };
  auto u64 = [&](const char* what) {
    uint64_t v;
    std::memcpy(&v, data.data() + take(8, what), 8);
    return v;
  };
  uint32_t fmt;
  std::memcpy(&fmt, data.data() + take(4, "format"), 4);
  if (fmt != kFormat) refuse(path, "format version " + std::to_string(fmt) + ", this build reads " + std::to_string(kFormat));
  const uint64_t hlen = u64("header length");
  const size_t hat = take(hlen, "header");
  const uint64_t blen = u64("tensor length");
  const size_t bat = take(blen, "tensor data");
  const uint64_t olen = u64("optimizer length");
  const size_t oat = take(olen, "optimizer state");
  const size_t sum_at = pos;
  const uint64_t sum = u64("checksum");
  if (pos != data.size()) refuse(path, std::to_string(data.size() - pos) + " unexpected bytes after the checksum");
  if (fnv1a(data.data(), sum_at) != sum) refuse(path, "checksum mismatch: the file is corrupt");
  if (blen % sizeof(float) != 0) refuse(path, "tensor data of " + std::to_string(blen) + " bytes is not whole floats");

  nlohmann::json h;
  try {
    h = nlohmann::json::parse(data.substr(hat, hlen));
  } catch (const std::exception& e) {
    refuse(path, std::string("header is not JSON: ") + e.what());
  }
  CheckpointLayout ck;
  const auto& kind = field(h, "kind", path, "header");
  if (!kind.is_string()) refuse(path, "header field 'kind': expected a string");
  ck.kind = kind.get<std::string>();
  ck.config = config_from_json(field(h, "config", path, "header").dump(), path);
  const auto& vocab = field(h, "vocabulary", path, "header");
  if (!vocab.is_array()) refuse(path, "header field 'vocabulary': expected an array of strings");
  for (const auto& w : vocab) {
    if (!w.is_string()) refuse(path, "header field 'vocabulary': expected an array of strings");
    ck.vocabulary.push_back(w.get<std::string>());
  }
  const auto& state = field(h, "state", path, "header");
  ck.state.step = whole_number(field(state, "step", path, "state"), path, "state.step");
  ck.state.total_steps = whole_number(field(state, "total_steps", path, "state"), path, "state.total_steps");
  const auto& loss = field(state, "last_loss", path, "state");
  if (!loss.is_number()) refuse(path, "state.last_loss: expected a number");
  ck.state.last_loss = loss.get<double>();
  // The resume fields are absent in checkpoints of older builds.
  if (auto it = state.find("data_digest"); it != state.end()) {
    if (!it->is_string()) refuse(path, "state.data_digest: expected a string");
    ck.state.data_digest = it->get<std::string>();
  }
  if (auto it = state.find("build_commit"); it != state.end()) {
    if (!it->is_string()) refuse(path, "state.build_commit: expected a string");
    ck.state.build_commit = it->get<std::string>();
  }
  if (auto it = state.find("log_window"); it != state.end()) {
    if (!it->is_array() || it->size() > 64) refuse(path, "state.log_window: expected at most 64 numbers");
    for (const auto& v : *it) {
      if (!v.is_number() || !std::isfinite(v.get<double>())) refuse(path, "state.log_window: expected finite numbers");
      ck.state.log_window.push_back(v.get<double>());
    }
  }
  ck.tensors = tensor_table(field(h, "tensors", path, "header"), blen / sizeof(float), path);
  ck.tensor_data = data.substr(bat, blen);
  ck.optimizer = data.substr(oat, olen);
  // Weights are checked here, not after a run produced NaN traces from them.
  for (const TensorEntry& t : ck.tensors)
    for (size_t i = 0; i < t.count; ++i) {
      float v;
      std::memcpy(&v, ck.tensor_data.data() + (t.offset + i) * sizeof(float), sizeof v);
      if (!std::isfinite(v))
        refuse(path, "tensor '" + t.name + "': value " + std::to_string(i) + " is " + std::to_string(v) +
                         ": weights must be finite (a diverged training run?)");
    }
  return ck;
}

}  // namespace model::net
