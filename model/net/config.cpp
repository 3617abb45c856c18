// NetConfig defaults, the --tiny config, and JSON round trip (stored in every checkpoint).
#include "model/net/config.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "model/input_file.h"

namespace model {

namespace {
constexpr const char* kVariantNames[] = {"language_ce",      "smooth_l1",      "prl",
                                         "prl_keype",        "prl_keype_offset", "prl_keype_hops",
                                         "prl_keype_hops_offset"};
constexpr int kVariants = static_cast<int>(std::size(kVariantNames));
}

const char* variant_name(Variant v) { return kVariantNames[static_cast<int>(v)]; }

std::optional<Variant> variant_from_name(const std::string& name) {
  for (int i = 0; i < kVariants; ++i)
    if (name == kVariantNames[i]) return static_cast<Variant>(i);
  return std::nullopt;
}

// The shipped size: what these 2 shared cores can pretrain, train and evaluate in the time
// the project had (docs/model.md). NetConfig{} keeps the larger original sizes; the PRL,
// loss and schedule values of docs/model.md are the same in both.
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
  X(adam_beta2) X(epochs) X(scans_per_step) X(freeze_encoder) X(grad_clip) X(near_range) \
  X(offset_bound) X(seed_min_fg) X(height_above_ground) X(seed_objectness) \
  X(class_evidence) X(seg_foreground_weight)

namespace {

// JSON -> field with the type checked first: nlohmann's own conversion of 1e30 to int, or of
// -1 to uint64_t, is undefined or wraps silently.
void get_field(const nlohmann::json& v, int& out) {
  if (!v.is_number_integer()) throw std::runtime_error("expected a whole number, got " + v.dump());
  const auto x = v.get<int64_t>();
  if (v.is_number_unsigned() && v.get<uint64_t>() > uint64_t(std::numeric_limits<int>::max()))
    throw std::runtime_error("out of range: " + v.dump());
  if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max())
    throw std::runtime_error("out of range: " + v.dump());
  out = static_cast<int>(x);
}
void get_field(const nlohmann::json& v, uint64_t& out) {
  if (!v.is_number_unsigned()) throw std::runtime_error("expected a whole number >= 0, got " + v.dump());
  out = v.get<uint64_t>();
}
void get_field(const nlohmann::json& v, float& out) {
  if (!v.is_number()) throw std::runtime_error("expected a number, got " + v.dump());
  const double d = v.get<double>();
  if (!std::isfinite(d) || std::fabs(d) > std::numeric_limits<float>::max())
    throw std::runtime_error("expected a finite number, got " + v.dump());
  out = static_cast<float>(d);
}
void get_field(const nlohmann::json& v, bool& out) {
  if (!v.is_boolean()) throw std::runtime_error("expected true or false, got " + v.dump());
  out = v.get<bool>();
}
void get_field(const nlohmann::json& v, std::vector<int>& out) {
  if (!v.is_array() || v.size() > 64) throw std::runtime_error("expected an array of at most 64 whole numbers");
  out.assign(v.size(), 0);
  for (size_t i = 0; i < v.size(); ++i) get_field(v[i], out[i]);
}

// Every size and rate within what the network can be built and trained with, checked before
// any tensor is allocated (a zero head count would divide by zero, a huge width exhaust memory).
void validate_config(const NetConfig& c, const std::string& where) {
  auto bad = [&](const char* field, const std::string& expect) {
    throw std::runtime_error(where + ": config field '" + field + "': expected " + expect);
  };
  auto whole = [&](const char* field, int v, int lo, int hi) {
    if (v < lo || v > hi) bad(field, std::to_string(lo) + ".." + std::to_string(hi) + ", got " + std::to_string(v));
  };
  auto real = [&](const char* field, float v, float lo, float hi, bool open_lo) {
    if (!std::isfinite(v) || v < lo || v > hi || (open_lo && v == lo))
      bad(field, std::string(open_lo ? "(" : "[") + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                     std::to_string(v));
  };
  if (c.enc_channels.empty() || c.enc_channels.size() > 8 || c.enc_channels.size() != c.enc_depths.size())
    bad("enc_channels", "1..8 stages, as many as enc_depths");
  whole("enc_heads", c.enc_heads, 1, 64);
  for (int ch : c.enc_channels) {
    whole("enc_channels", ch, 1, 2048);
    if (ch % c.enc_heads != 0) bad("enc_channels", "every entry a multiple of enc_heads");
  }
  for (int d : c.enc_depths) whole("enc_depths", d, 0, 32);
  real("grid_size", c.grid_size, 0.01f, 100.0f, false);
  whole("patch_size", c.patch_size, 1, 4096);
  real("range_xy", c.range_xy, 0, 1000, true);
  real("range_z_min", c.range_z_min, -1000, 1000, false);
  real("range_z_max", c.range_z_max, -1000, 1000, false);
  if (c.range_z_min >= c.range_z_max) bad("range_z_max", "more than range_z_min");
  whole("num_seg_classes", c.num_seg_classes, 1, 1024);
  whole("max_tokens", c.max_tokens, 1, 65536);
  whole("lm_heads", c.lm_heads, 1, 64);
  whole("d_model", c.d_model, 1, 2048);
  if (c.d_model % c.lm_heads != 0) bad("d_model", "a multiple of lm_heads (" + std::to_string(c.lm_heads) + ")");
  whole("lm_layers", c.lm_layers, 1, 64);
  whole("d_ff", c.d_ff, 1, 16384);
  whole("max_text_len", c.max_text_len, 2, 4096);
  whole("fourier_bands_c", c.fourier_bands_c, 0, 32);
  whole("M", c.M, 1, 65536);
  real("r_nms", c.r_nms, 0, 1000, false);
  real("r_agg", c.r_agg, 0, 1000, true);
  real("eta", c.eta, 0, 1000, false);
  whole("B", c.B, 1, 64);
  real("R", c.R, 0, 1000, true);
  whole("d_attn", c.d_attn, 1, 2048);
  whole("min_ref_points", c.min_ref_points, 0, 65536);
  real("offset_bound", c.offset_bound, 0, 100, true);
  real("seed_min_fg", c.seed_min_fg, 0, 0.9999f, false);
  real("seg_foreground_weight", c.seg_foreground_weight, 0, 1000, true);
  real("lambda_prl", c.lambda_prl, 0, 1000, false);
  real("lambda_con", c.lambda_con, 0, 1000, false);
  real("tau", c.tau, 0, 100, true);
  real("pos_box_margin", c.pos_box_margin, 0, 100, false);
  real("pos_radius_no_box", c.pos_radius_no_box, 0, 1000, true);
  real("lr_lm", c.lr_lm, 0, 10, false);
  real("lr_encoder", c.lr_encoder, 0, 10, false);
  real("weight_decay", c.weight_decay, 0, 10, false);
  real("warmup_ratio", c.warmup_ratio, 0, 1, false);
  real("adam_beta1", c.adam_beta1, 0, 0.9999f, false);
  real("adam_beta2", c.adam_beta2, 0, 0.9999f, false);
  whole("epochs", c.epochs, 0, 1000000);
  whole("scans_per_step", c.scans_per_step, 1, 4096);
  real("grad_clip", c.grad_clip, 0, 1e6f, false);
  // The largest weights: the LM's blocks and the encoder's; past ~1e8 floats a checkpoint of
  // this project cannot be (its files are a few MB) and a build would exhaust memory.
  double weights = double(c.lm_layers) * (4.0 * c.d_model * c.d_model + 2.0 * c.d_model * c.d_ff);
  for (size_t s = 0; s < c.enc_channels.size(); ++s)
    weights += double(c.enc_depths[s] + 1) * 12.0 * c.enc_channels[s] * c.enc_channels[s];
  if (weights > 1e8) bad("d_model", "a network of at most 1e8 weights (this config makes ~" + std::to_string(weights) + ")");
}

}  // namespace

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
    if (!j["variant"].is_string()) throw std::runtime_error(where + ": config field 'variant': expected a string");
    auto v = variant_from_name(j["variant"].get<std::string>());
    if (!v)
      throw std::runtime_error(where + ": config field 'variant': expected language_ce | smooth_l1 | prl | prl_keype | prl_keype_offset | prl_keype_hops | prl_keype_hops_offset");
    c.variant = *v;
  }
#define SL_GET(f)                                                                         \
  if (j.contains(#f)) {                                                                   \
    try {                                                                                 \
      get_field(j.at(#f), c.f);                                                           \
    } catch (const std::exception& e) {                                                   \
      throw std::runtime_error(where + ": config field '" #f "': " + e.what());           \
    }                                                                                     \
  }
  SL_CONFIG_FIELDS(SL_GET)
#undef SL_GET
  validate_config(c, where);
  return c;
}

NetConfig load_config(const std::string& name) {
  if (name == "default" || name.empty()) return default_config();
  if (name == "tiny") return tiny_config();
  if (const std::string p = input_problem(name, "a JSON config file"); !p.empty()) throw std::runtime_error(p);
  std::ifstream in(name);
  if (!in) throw std::runtime_error(name + ": cannot open config file (expected 'default', 'tiny' or a JSON path)");
  std::stringstream ss;
  ss << in.rdbuf();
  return config_from_json(ss.str(), name);
}

}  // namespace model
