// PTv3-style encoder stages, grid pooling and point-token selection.
#include "model/net/encoder.h"

#include "model/classes.h"
#include "model/net/serialization.h"
#include "model/sim/sim_world.h"

namespace model::net {

namespace {

torch::Tensor long_tensor(const std::vector<int64_t>& v) {
  return torch::from_blob(const_cast<int64_t*>(v.data()), {static_cast<int64_t>(v.size())}, torch::kLong).clone();
}

// x (N,C), idx (N) in [0,V) -> (V,C) mean over each group.
torch::Tensor scatter_mean(const torch::Tensor& x, const torch::Tensor& idx, int64_t V) {
  auto sum = torch::zeros({V, x.size(1)}, x.options()).index_add(0, idx, x);
  auto cnt = torch::zeros({V}, x.options()).index_add(0, idx, torch::ones({x.size(0)}, x.options()));
  return sum / cnt.clamp_min(1).unsqueeze(1);
}

// The final voxel of each kept point.
std::vector<int64_t> final_voxel_of_points(const VoxelHierarchy& h) {
  std::vector<int64_t> out(h.kept_points.size());
  const auto& p2v = h.levels[0].from_prev;
  for (size_t k = 0; k < h.kept_points.size(); ++k) {
    int64_t v = p2v[k];
    for (size_t s = 1; s < h.levels.size(); ++s) v = h.levels[s].from_prev[v];
    out[k] = v;
  }
  return out;
}

}  // namespace

const std::vector<int64_t>& foreground_lidarseg_classes() {
  // The lidarseg categories the QA maps to one of its 8 classes (adult, child,
  // construction_worker, police_officer, bicycle, bus.bendy, bus.rigid, car, construction,
  // motorcycle, trailer, truck): one mapping for the annotations and the labels.
  static const std::vector<int64_t> k = [] {
    std::vector<int64_t> out;
    const auto& names = lidarseg_category_names();
    for (size_t i = 0; i < names.size(); ++i)
      if (class_from_nuscenes_category(names[i]) != ObjectClass::none) out.push_back(static_cast<int64_t>(i));
    return out;
  }();
  return k;
}

EncoderInput to_encoder_input(const VoxelHierarchy& h) {
  EncoderInput in;
  const int64_t N = static_cast<int64_t>(h.kept_points.size());
  in.point_feats = torch::from_blob(const_cast<float*>(h.point_feats.data()), {N, 5}).clone();
  in.point_xyz = torch::from_blob(const_cast<float*>(h.point_xyz.data()), {N, 3}).clone();
  for (const auto& lv : h.levels) {
    in.from_prev.push_back(long_tensor(lv.from_prev));
    in.neighbours.push_back(long_tensor(lv.neighbours).view({lv.size(), 27}));
    std::vector<torch::Tensor> o;
    for (const auto& ord : lv.orders) o.push_back(long_tensor(ord));
    in.orders.push_back(std::move(o));
  }
  const auto& z = in.orders.back()[static_cast<int>(CurveOrder::z)];
  in.final_serial_rank = torch::empty_like(z).index_copy_(0, z, torch::arange(z.size(0), torch::kLong));
  return in;
}

PointEncoderImpl::PointEncoderImpl(const NetConfig& c) : cfg(c) {
  const int S = static_cast<int>(cfg.enc_channels.size());
  embed = register_module("embed", torch::nn::Linear(5, cfg.enc_channels[0]));
  embed_norm = register_module("embed_norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({cfg.enc_channels[0]})));
  int block_id = 0;
  for (int s = 0; s < S; ++s) {
    const int ch = cfg.enc_channels[s];
    if (s > 0) {
      pool_proj.push_back(register_module("pool_proj" + std::to_string(s), torch::nn::Linear(cfg.enc_channels[s - 1], ch)));
      pool_norm.push_back(register_module("pool_norm" + std::to_string(s), torch::nn::LayerNorm(torch::nn::LayerNormOptions({ch}))));
    }
    std::vector<PatchBlock> stage;
    for (int b = 0; b < cfg.enc_depths[s]; ++b, ++block_id)
      stage.push_back(register_module("block" + std::to_string(s) + "_" + std::to_string(b),
                                      PatchBlock(ch, cfg.enc_heads, cfg.patch_size)));
    blocks.push_back(std::move(stage));
  }
  const int C = cfg.enc_channels.back();
  seg_fc1 = register_module("seg_fc1", torch::nn::Linear(C, C));
  seg_fc2 = register_module("seg_fc2", torch::nn::Linear(C, cfg.num_seg_classes));
}

EncoderOutput PointEncoderImpl::forward(const EncoderInput& in) {
  const int S = static_cast<int>(cfg.enc_channels.size());
  // Grid sampling: mean of the point features and positions in each level-0 voxel.
  const int64_t V0 = in.neighbours[0].size(0);
  auto x = torch::gelu(embed_norm->forward(embed->forward(scatter_mean(in.point_feats, in.from_prev[0], V0))));  // (V0,C0)
  auto xyz = scatter_mean(in.point_xyz, in.from_prev[0], V0);                                                   // (V0,3)
  auto weight = torch::zeros({V0}).index_add(0, in.from_prev[0], torch::ones({in.point_xyz.size(0)}));          // (V0)
  int block_id = 0;
  for (int s = 0; s < S; ++s) {
    if (s > 0) {  // grid pooling x2: (V_{s-1},C_{s-1}) -> (V_s,C_s)
      const int64_t Vs = in.neighbours[s].size(0);
      const auto& up = in.from_prev[s];
      x = torch::gelu(pool_norm[s - 1]->forward(scatter_mean(pool_proj[s - 1]->forward(x), up, Vs)));
      auto wsum = torch::zeros({Vs}).index_add(0, up, weight);
      xyz = torch::zeros({Vs, 3}).index_add(0, up, xyz * weight.unsqueeze(1)) / wsum.clamp_min(1e-6).unsqueeze(1);
      weight = wsum;
    }
    for (auto& blk : blocks[s]) {
      const auto& order = in.orders[s][static_cast<int>(curve_for_block(block_id++))];
      x = blk->forward(x, in.neighbours[s], order);
    }
  }
  EncoderOutput out;
  out.F = x;
  out.xyz = xyz;
  out.seg_logits = seg_fc2->forward(torch::gelu(seg_fc1->forward(x)));
  return out;
}

PointTokens PointEncoderImpl::select_tokens(const EncoderOutput& out, const EncoderInput& in) const {
  const int64_t V = out.F.size(0);
  // log p_fg: the log-probability mass on the lidarseg categories of the 8 classes.
  auto fg_idx = torch::tensor(foreground_lidarseg_classes(), torch::kLong).clamp_max(cfg.num_seg_classes - 1);
  auto lse_all = torch::logsumexp(out.seg_logits.detach(), 1);
  auto log_fg = torch::logsumexp(out.seg_logits.detach().index_select(1, fg_idx), 1) - lse_all;  // (V_L)
  torch::Tensor keep;
  if (V <= cfg.max_tokens) {
    keep = torch::arange(V, torch::kLong);
  } else {
    keep = std::get<1>(torch::topk(log_fg, cfg.max_tokens));  // (P)
  }
  // Serialized (z-order) order of the kept tokens, so the LM prefix follows the curve.
  auto rank = in.final_serial_rank.index_select(0, keep);
  keep = keep.index_select(0, std::get<1>(torch::sort(rank)));
  PointTokens t;
  t.index = keep;
  t.c = out.xyz.index_select(0, keep).slice(1, 0, 2);  // (P,2)
  t.F = out.F.index_select(0, keep);                   // (P,C)
  t.p_fg = log_fg.index_select(0, keep).exp();         // (P)
  if (in.object_like.defined()) t.object_like = in.object_like.index_select(0, keep);
  if (cfg.class_evidence) t.cls = torch::softmax(out.seg_logits.detach().index_select(0, keep), 1);
  return t;
}

torch::Tensor final_voxel_flags(const VoxelHierarchy& h, const std::vector<char>& flags) {
  auto out = torch::zeros({h.levels.back().size()}, torch::kBool);
  auto o = out.accessor<bool, 1>();
  const auto v = final_voxel_of_points(h);
  for (size_t k = 0; k < h.kept_points.size(); ++k)
    if (flags.at(static_cast<size_t>(h.kept_points[k]))) o[v[k]] = true;
  return out;
}

torch::Tensor final_voxel_labels(const VoxelHierarchy& h, const std::vector<unsigned char>& labels, int num_classes) {
  const int64_t VL = h.levels.back().size();
  std::vector<int32_t> hist(static_cast<size_t>(VL) * num_classes, 0);
  const auto voxel = final_voxel_of_points(h);
  for (size_t k = 0; k < h.kept_points.size(); ++k) {
    int lab = labels.at(static_cast<size_t>(h.kept_points[k]));
    if (lab >= num_classes) continue;
    ++hist[voxel[k] * num_classes + lab];
  }
  std::vector<int64_t> out(VL, -100);
  for (int64_t v = 0; v < VL; ++v) {
    int best = -1, cnt = 0;
    for (int c = 0; c < num_classes; ++c)
      if (hist[v * num_classes + c] > cnt) cnt = hist[v * num_classes + c], best = c;
    if (best >= 0) out[v] = best;
  }
  return long_tensor(out);
}

}  // namespace model::net
