// The SpatialLiDAR-LM module: projector, prefix sharing, coordinate heads.
#include "model/net/spatial_lm.h"

#include "model/analysis/ground.h"
#include "model/analysis/objectness.h"

namespace model::net {

EncoderInput scan_to_input(const std::vector<LidarPoint>& points, const NetConfig& cfg, VoxelHierarchy* keep) {
  std::vector<float> ground;
  if (cfg.height_above_ground || cfg.seed_objectness) ground = ground_levels(points, /*reach=*/1);
  auto h = build_voxel_hierarchy(points, cfg.grid_size, static_cast<int>(cfg.enc_channels.size()), cfg.range_xy,
                                 cfg.range_z_min, cfg.range_z_max, cfg.near_range,
                                 cfg.height_above_ground ? &ground : nullptr);
  if (h.kept_points.empty()) throw std::runtime_error("scan has no points inside the model's range (|x|,|y| <= " +
                                                      std::to_string(cfg.range_xy) + " m)");
  auto in = to_encoder_input(h);
  if (cfg.seed_objectness) in.object_like = final_voxel_flags(h, object_like_points(points, ground));
  if (keep) *keep = std::move(h);
  return in;
}

SpatialLmImpl::SpatialLmImpl(const NetConfig& c, const Tokenizer& tok) : cfg(c) {
  const int C = cfg.enc_channels.back(), d = cfg.d_model;
  encoder = register_module("encoder", PointEncoder(cfg));
  proj1 = register_module("proj1", torch::nn::Linear(C, d));
  proj2 = register_module("proj2", torch::nn::Linear(d, d));
  proj_pos = register_module("proj_pos", torch::nn::Linear(4 * cfg.fourier_bands_c, d));
  lm = register_module("lm", LanguageModel(cfg, tok));
  prl = register_module("prl", PrlHead(cfg, C));
  reg1 = register_module("reg1", torch::nn::Linear(d, d));
  reg2 = register_module("reg2", torch::nn::Linear(d, 2));
  if (variant_has_hops(cfg.variant)) {
    hop_fb = register_module("hop_fb", torch::nn::Linear(torch::nn::LinearOptions(C + 4 * cfg.B, d).bias(false)));
    torch::NoGradGuard ng;
    hop_fb->weight.zero_();  // the hop variants begin without feedback (and from a prl_keype model)
  }
  if (cfg.class_evidence) {
    proj_cls = register_module("proj_cls", torch::nn::Linear(torch::nn::LinearOptions(cfg.num_seg_classes, d).bias(false)));
    torch::NoGradGuard ng;
    proj_cls->weight.zero_();  // begins as the prefix without class evidence
  }
}

torch::Tensor SpatialLmImpl::project(const PointTokens& tokens) {
  auto x = proj2->forward(torch::gelu(proj1->forward(tokens.F))) +
           proj_pos->forward(fourier_features(tokens.c, cfg.fourier_bands_c, cfg.R));  // (P,d)
  if (proj_cls && tokens.cls.defined()) x = x + proj_cls->forward(tokens.cls);
  return x;
}

ScanState SpatialLmImpl::prepare(const PointTokens& tokens) {
  ScanState st;
  st.tokens = tokens;
  st.prefix = project(tokens);
  st.cache = lm->run_prefix(st.prefix);
  if (variant_uses_prl(cfg.variant)) st.props = prl->proposals(tokens.F, tokens.c, tokens.p_fg, tokens.object_like, tokens.cls);
  return st;
}

torch::Tensor SpatialLmImpl::run_questions(ScanState& st, const torch::Tensor& ids, const torch::Tensor& extra) {
  return lm->run_text(ids, st.cache, extra);
}

torch::Tensor SpatialLmImpl::hop_feedback(const ScanState& st, const torch::Tensor& j) {
  auto f = st.props.f.index_select(0, j);                                          // (N,C)
  auto where = fourier_features(st.props.p.detach().index_select(0, j), cfg.B, cfg.R);  // (N,4B)
  return hop_fb->forward(torch::cat({f, where}, 1));                               // (N,d)
}

torch::Tensor SpatialLmImpl::regress(const torch::Tensor& h_loc) {
  return reg2->forward(torch::gelu(reg1->forward(h_loc))) * cfg.R * 0.5;  // (Q,2)
}

std::vector<torch::Tensor> SpatialLmImpl::encoder_parameters() { return encoder->parameters(); }

std::vector<torch::Tensor> SpatialLmImpl::head_parameters() {
  std::vector<torch::Tensor> out;
  for (auto& kv : named_children())
    if (kv.key() != "encoder")
      for (auto& p : kv.value()->parameters()) out.push_back(p);
  return out;
}

}  // namespace model::net
