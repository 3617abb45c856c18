// PTv3-style point encoder: grid sampling -> stages of serialized patch-attention blocks
// with grid pooling between them -> point tokens (c_i, F_i) on the coarsest grid.
// A segmentation head (nuScenes lidarseg categories) serves pretraining and token selection.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "model/net/config.h"
#include "model/net/patch_attention.h"
#include "model/net/voxel_grid.h"

namespace model::net {

// The voxel hierarchy of one scan as tensors (int64 indices, float features).
struct EncoderInput {
  torch::Tensor point_feats;               // (N,5)
  torch::Tensor point_xyz;                 // (N,3)
  std::vector<torch::Tensor> from_prev;    // level s: (V_{s-1}) or (N) for s = 0
  std::vector<torch::Tensor> neighbours;   // level s: (V_s,27)
  std::vector<std::vector<torch::Tensor>> orders;  // level s: 4 x (V_s)
  torch::Tensor final_serial_rank;         // (V_L) rank of each final voxel in z-order
  torch::Tensor object_like;               // (V_L) bool: a point of the voxel lies over an
                                           // object-like cluster (NetConfig::seed_objectness);
                                           // undefined without that gate
};
EncoderInput to_encoder_input(const VoxelHierarchy& h);

// Point tokens: everything downstream (projector, LM prefix, PRL) reads these.
struct PointTokens {
  torch::Tensor c;        // (P,2) BEV centroid of each token's points, metres
  torch::Tensor F;        // (P,C) features
  torch::Tensor index;    // (P) index into the final voxel level
  torch::Tensor p_fg;     // (P) foreground probability of the segmentation head (the 8 classes'
                          //     lidarseg categories); undefined for tokens made by hand
  torch::Tensor object_like;  // (P) bool, EncoderInput::object_like of each token; undefined
                              //     without the objectness gate
  torch::Tensor cls;      // (P,num_seg_classes) the segmentation head's class probabilities
                          //     (softmax, no gradient); only with NetConfig::class_evidence
};

struct EncoderOutput {
  torch::Tensor F;           // (V_L,C) final-level features
  torch::Tensor xyz;         // (V_L,3) point centroid per final voxel
  torch::Tensor seg_logits;  // (V_L,num_seg_classes)
};

struct PointEncoderImpl : torch::nn::Module {
  explicit PointEncoderImpl(const NetConfig& cfg);

  EncoderOutput forward(const EncoderInput& in);
  // Keeps up to max_tokens final voxels ranked by the segmentation head's foreground score
  // (object categories vs background), in serialized order. (V_L,...) -> (P,...)
  PointTokens select_tokens(const EncoderOutput& out, const EncoderInput& in) const;

  NetConfig cfg;
  torch::nn::Linear embed{nullptr};
  torch::nn::LayerNorm embed_norm{nullptr};
  std::vector<torch::nn::Linear> pool_proj;       // stage s>0: C_{s-1} -> C_s before pooling
  std::vector<torch::nn::LayerNorm> pool_norm;
  std::vector<std::vector<PatchBlock>> blocks;    // per stage
  torch::nn::Linear seg_fc1{nullptr}, seg_fc2{nullptr};
};
TORCH_MODULE(PointEncoder);

// nuScenes lidarseg indices of the categories that map to the 8 QA classes.
const std::vector<int64_t>& foreground_lidarseg_classes();

// Per final voxel: whether any of its kept points has flags[i] set (flags: one per point of
// the scene) -> (V_L) bool.
torch::Tensor final_voxel_flags(const VoxelHierarchy& h, const std::vector<char>& flags);

// Majority per-point label of each final voxel: labels (N_all points of the scene) ->
// (V_L) int64, -100 (ignored) where no kept point carries a label < num_classes.
torch::Tensor final_voxel_labels(const VoxelHierarchy& h, const std::vector<unsigned char>& labels, int num_classes);

}  // namespace model::net
