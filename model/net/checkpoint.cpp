// Checkpoint container with checksum; tensors stored as float32 (int64 buffers as int64).
#include "model/net/checkpoint.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "model/output_file.h"

namespace model::net {

namespace {

constexpr char kMagic[8] = {'S', 'L', 'L', 'M', 'C', 'K', 'P', 'T'};
constexpr uint32_t kFormat = 1;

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

}  // namespace

std::vector<std::pair<std::string, torch::Tensor>> module_tensors(torch::nn::Module& m) {
  std::vector<std::pair<std::string, torch::Tensor>> out;
  for (auto& kv : m.named_parameters()) out.emplace_back(kv.key(), kv.value());
  for (auto& kv : m.named_buffers()) out.emplace_back(kv.key(), kv.value());
  return out;
}

void save_checkpoint(const std::string& path, const Checkpoint& ck) {
  nlohmann::json h;
  h["kind"] = ck.kind;
  h["format"] = kFormat;
  h["variant"] = variant_name(ck.config.variant);
  h["config"] = nlohmann::json::parse(config_to_json(ck.config));
  h["vocabulary"] = ck.vocabulary;
  h["state"] = {{"step", ck.state.step},
                {"total_steps", ck.state.total_steps},
                {"last_loss", ck.state.last_loss},
                {"data_digest", ck.state.data_digest},
                {"build_commit", ck.state.build_commit},
                {"log_window", ck.state.log_window}};
  auto& table = h["tensors"] = nlohmann::json::array();
  std::string body;
  for (const auto& [name, t0] : ck.tensors) {
    auto t = t0.detach().to(torch::kFloat).contiguous();
    table.push_back({{"name", name}, {"shape", t.sizes().vec()}});
    body.append(reinterpret_cast<const char*>(t.data_ptr<float>()), static_cast<size_t>(t.numel()) * sizeof(float));
  }
  std::string header = h.dump();
  std::string out(kMagic, 8);
  put<uint32_t>(out, kFormat);
  put<uint64_t>(out, header.size());
  out += header;
  put<uint64_t>(out, body.size());
  out += body;
  put<uint64_t>(out, ck.optimizer_blob.size());
  out += ck.optimizer_blob;
  put<uint64_t>(out, fnv1a(out.data(), out.size()));
  write_output(path, out);
}

Checkpoint read_checkpoint(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open checkpoint (missing file?)");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string data = ss.str();
  if (data.size() < 8 + 4 + 8 || std::memcmp(data.data(), kMagic, 8) != 0)
    refuse(path, "wrong magic bytes (expected 'SLLMCKPT'); is this a checkpoint of this program?");
  size_t pos = 8;
  auto take = [&](size_t n, const char* what) {
    if (data.size() < pos + n) refuse(path, std::string("truncated inside ") + what + " (file has " + std::to_string(data.size()) + " bytes)");
    size_t at = pos;
    pos += n;
    return at;
  };
  uint32_t fmt;
  std::memcpy(&fmt, data.data() + take(4, "format"), 4);
  if (fmt != kFormat) refuse(path, "format version " + std::to_string(fmt) + ", this build reads " + std::to_string(kFormat));
  uint64_t hlen, blen, olen, sum;
  std::memcpy(&hlen, data.data() + take(8, "header length"), 8);
  size_t hat = take(hlen, "header");
  std::memcpy(&blen, data.data() + take(8, "tensor length"), 8);
  size_t bat = take(blen, "tensor data");
  std::memcpy(&olen, data.data() + take(8, "optimizer length"), 8);
  size_t oat = take(olen, "optimizer state");
  size_t sum_at = take(8, "checksum");
  std::memcpy(&sum, data.data() + sum_at, 8);
  if (pos != data.size()) refuse(path, std::to_string(data.size() - pos) + " unexpected bytes after the checksum");
  if (fnv1a(data.data(), sum_at) != sum) refuse(path, "checksum mismatch: the file is corrupt");
  nlohmann::json h;
  try {
    h = nlohmann::json::parse(data.substr(hat, hlen));
  } catch (const std::exception& e) {
    refuse(path, std::string("header is not JSON: ") + e.what());
  }
  Checkpoint ck;
  try {
    ck.kind = h.at("kind").get<std::string>();
    ck.config = config_from_json(h.at("config").dump(), path);
    ck.vocabulary = h.at("vocabulary").get<std::vector<std::string>>();
    ck.state.step = h.at("state").at("step").get<int64_t>();
    ck.state.total_steps = h.at("state").at("total_steps").get<int64_t>();
    ck.state.last_loss = h.at("state").at("last_loss").get<double>();
    const auto& st = h.at("state");  // the resume fields are absent in checkpoints of older builds
    if (st.contains("data_digest")) ck.state.data_digest = st.at("data_digest").get<std::string>();
    if (st.contains("build_commit")) ck.state.build_commit = st.at("build_commit").get<std::string>();
    if (st.contains("log_window")) ck.state.log_window = st.at("log_window").get<std::vector<double>>();
    size_t off = 0;
    for (const auto& e : h.at("tensors")) {
      auto shape = e.at("shape").get<std::vector<int64_t>>();
      int64_t n = 1;
      for (auto s : shape) n *= s;
      const size_t bytes = static_cast<size_t>(n) * sizeof(float);
      if (off + bytes > blen) refuse(path, "tensor '" + e.at("name").get<std::string>() + "' runs past the tensor data");
      auto t = torch::empty(shape, torch::kFloat);
      std::memcpy(t.data_ptr<float>(), data.data() + bat + off, bytes);
      off += bytes;
      ck.tensors.emplace_back(e.at("name").get<std::string>(), t);
    }
    if (off != blen) refuse(path, "tensor table does not cover the tensor data");
  } catch (const nlohmann::json::exception& e) {
    refuse(path, std::string("header field missing or of the wrong type: ") + e.what());
  }
  ck.optimizer_blob = data.substr(oat, olen);
  return ck;
}

void load_tensors(torch::nn::Module& m, const Checkpoint& ck, const std::string& path, const std::string& prefix) {
  std::map<std::string, const torch::Tensor*> by_name;
  for (const auto& [n, t] : ck.tensors) by_name[prefix + n] = &t;
  torch::NoGradGuard ng;
  for (auto& [name, dst] : module_tensors(m)) {
    if (!prefix.empty() && name.rfind(prefix, 0) != 0) continue;
    auto it = by_name.find(name);
    if (it == by_name.end()) refuse(path, "tensor '" + name + "' is missing (config or variant mismatch)");
    if (it->second->sizes() != dst.sizes()) {
      std::ostringstream os;
      os << "tensor '" << name << "' has shape " << it->second->sizes() << ", the model expects " << dst.sizes();
      refuse(path, os.str());
    }
    dst.copy_(it->second->to(dst.dtype()));
  }
}

void check_vocabulary(const Checkpoint& ck, const Tokenizer& tok, const std::string& path) {
  if (ck.vocabulary != tok.words())
    refuse(path, "vocabulary mismatch: the checkpoint has " + std::to_string(ck.vocabulary.size()) +
                     " tokens, this build's tokenizer " + std::to_string(tok.size()) + " (or they differ in order)");
}

}  // namespace model::net
