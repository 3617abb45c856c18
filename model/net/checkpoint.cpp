// Checkpoint container with checksum; tensors stored as float32 (int64 buffers as int64).
#include "model/net/checkpoint.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "model/input_file.h"
#include "model/output_file.h"

namespace model::net {

namespace {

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
  h["format"] = kCheckpointFormat;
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
  const std::string out = pack_checkpoint(h.dump(), body, ck.optimizer_blob);
  write_output(path, out);
}

Checkpoint read_checkpoint(const std::string& path) {
  if (const std::string p = input_problem(path, "a checkpoint file"); !p.empty()) throw std::runtime_error(p);
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open checkpoint (missing file?)");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string data = ss.str();
  const CheckpointLayout layout = parse_checkpoint(data, path);
  Checkpoint ck;
  ck.kind = layout.kind;
  ck.config = layout.config;
  ck.vocabulary = layout.vocabulary;
  ck.state = layout.state;
  for (const TensorEntry& e : layout.tensors) {
    auto t = torch::empty(e.shape, torch::kFloat);
    if (e.count > 0) std::memcpy(t.data_ptr<float>(), layout.tensor_data.data() + e.offset * sizeof(float), e.count * sizeof(float));
    ck.tensors.emplace_back(e.name, t);
  }
  ck.optimizer_blob = std::string(layout.optimizer);
  return ck;
}

void load_tensors(torch::nn::Module& m, const Checkpoint& ck, const std::string& path, const std::string& prefix,
                  std::vector<std::string>* missing) {
  std::map<std::string, const torch::Tensor*> by_name;
  for (const auto& [n, t] : ck.tensors) by_name[prefix + n] = &t;
  torch::NoGradGuard ng;
  for (auto& [name, dst] : module_tensors(m)) {
    if (!prefix.empty() && name.rfind(prefix, 0) != 0) continue;
    auto it = by_name.find(name);
    if (it == by_name.end()) {
      if (missing) {
        missing->push_back(name);
        continue;
      }
      refuse(path, "tensor '" + name + "' is missing (config or variant mismatch)");
    }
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

namespace {

std::string shown(float v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
std::string shown(bool v) { return v ? "true" : "false"; }

}  // namespace

void check_same_encoder_input(const NetConfig& enc, const NetConfig& cfg, const std::string& path) {
  auto differ = [&](const char* field, auto a, auto b) {
    if (a != b)
      throw std::runtime_error(path + ": the encoder was trained with " + field + " = " + shown(a) +
                               ", the training config has " + shown(b));
  };
  differ("grid_size", enc.grid_size, cfg.grid_size);
  differ("range_xy", enc.range_xy, cfg.range_xy);
  differ("range_z_min", enc.range_z_min, cfg.range_z_min);
  differ("range_z_max", enc.range_z_max, cfg.range_z_max);
  differ("near_range", enc.near_range, cfg.near_range);
  differ("height_above_ground", enc.height_above_ground, cfg.height_above_ground);
}

Checkpoint read_encoder_checkpoint(const std::string& path, const NetConfig& cfg) {
  Checkpoint ck = read_checkpoint(path);
  if (ck.kind != "encoder") throw std::runtime_error(path + ": expected an encoder checkpoint, found kind '" + ck.kind + "'");
  check_same_encoder_input(ck.config, cfg, path);
  return ck;
}

}  // namespace model::net
