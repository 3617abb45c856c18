// NetConfig defaults, the --tiny config, and JSON round trip (stored in every checkpoint).
#include "model/net/config.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace model {

namespace {
constexpr const char* kVariantNames[] = {"language_ce", "smooth_l1", "prl", "prl_keype"};
}

const char* variant_name(Variant v) { return kVariantNames[static_cast<int>(v)]; }

std::optional<Variant> variant_from_name(const std::string& name) {
  for (int i = 0; i < 4; ++i)
    if (name == kVariantNames[i]) return static_cast<Variant>(i);
  return std::nullopt;
}

// The shipped size: what these 2 shared cores can pretrain, train and evaluate in the time
// the project had (docs/model.md). NetConfig{} keeps the larger original sizes; the PRL,
// loss and schedule values of SPEC-MODEL are the same in both.
NetConfig default_config() {
  NetConfig c;
  c.grid_size = 0.6f;
  c.enc_channels = {24, 64};
  c.enc_depths = {1, 1};
  c.enc_heads = 4;
  c.patch_size = 48;
  c.max_tokens = 384;
  c.d_model = 96;
  c.lm_layers = 3;
  c.lm_heads = 4;
  c.d_ff = 256;
  c.d_attn = 48;
  return c;
}

NetConfig tiny_config() {
  NetConfig c;
  c.grid_size = 0.6f;
  c.enc_channels = {16, 32, 48};
  c.enc_depths = {1, 1, 1};
  c.enc_heads = 2;
  c.patch_size = 48;
  c.max_tokens = 256;
  c.d_model = 64;
  c.lm_layers = 2;
  c.lm_heads = 2;
  c.d_ff = 128;
  c.d_attn = 32;
  c.M = 32;
  c.lr_lm = 2e-3f;
  c.epochs = 30;
  c.scans_per_step = 2;
  return c;
}

#define SL_CONFIG_FIELDS(X)                                                                  \
  X(seed) X(grid_size) X(enc_channels) X(enc_depths) X(enc_heads) X(patch_size) X(range_xy) \
  X(range_z_min) X(range_z_max) X(num_seg_classes) X(max_tokens) X(d_model) X(lm_layers)    \
  X(lm_heads) X(d_ff) X(max_text_len) X(fourier_bands_c) X(M) X(r_nms) X(r_agg) X(eta) X(B) \
  X(R) X(d_attn) X(min_ref_points) X(lambda_prl) X(lambda_con) X(tau) X(pos_box_margin)      \
  X(pos_radius_no_box) X(lr_lm) X(lr_encoder) X(weight_decay) X(warmup_ratio) X(adam_beta1)  \
  X(adam_beta2) X(epochs) X(scans_per_step) X(freeze_encoder) X(grad_clip) X(near_range)

std::string config_to_json(const NetConfig& c) {
  nlohmann::json j;
  j["variant"] = variant_name(c.variant);
#define SL_PUT(f) j[#f] = c.f;
  SL_CONFIG_FIELDS(SL_PUT)
#undef SL_PUT
  return j.dump(1);
}

NetConfig config_from_json(const std::string& text, const std::string& where) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw std::runtime_error(where + ": config is not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw std::runtime_error(where + ": config: expected a JSON object");
  NetConfig c = default_config();  // fields absent from the file keep the default config's values
  if (j.contains("variant")) {
    auto v = variant_from_name(j["variant"].get<std::string>());
    if (!v)
      throw std::runtime_error(where + ": config field 'variant': expected language_ce | smooth_l1 | prl | prl_keype");
    c.variant = *v;
  }
#define SL_GET(f)                                                                         \
  if (j.contains(#f)) {                                                                   \
    try {                                                                                 \
      j.at(#f).get_to(c.f);                                                               \
    } catch (const std::exception& e) {                                                   \
      throw std::runtime_error(where + ": config field '" #f "' has the wrong type: " + e.what()); \
    }                                                                                     \
  }
  SL_CONFIG_FIELDS(SL_GET)
#undef SL_GET
  if (c.enc_channels.empty() || c.enc_channels.size() != c.enc_depths.size())
    throw std::runtime_error(where + ": config: enc_channels and enc_depths must be non-empty and of equal length");
  if (c.d_model % c.lm_heads != 0)
    throw std::runtime_error(where + ": config: d_model must be a multiple of lm_heads");
  for (int ch : c.enc_channels)
    if (ch % c.enc_heads != 0)
      throw std::runtime_error(where + ": config: every enc_channels entry must be a multiple of enc_heads");
  return c;
}

NetConfig load_config(const std::string& name) {
  if (name == "default" || name.empty()) return default_config();
  if (name == "tiny") return tiny_config();
  std::ifstream in(name);
  if (!in) throw std::runtime_error(name + ": cannot open config file (expected 'default', 'tiny' or a JSON path)");
  std::stringstream ss;
  ss << in.rdbuf();
  return config_from_json(ss.str(), name);
}

}  // namespace model
