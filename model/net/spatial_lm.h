// SpatialLiDAR-LM assembled: encoder -> point tokens -> projector (+ Fourier features of c_i)
// -> LM prefix; questions attend to the shared prefix; the coordinate of a `<loc>` answer
// comes from PRL (prl, prl_keype), a regression MLP on h_loc (smooth_l1) or bin tokens
// written by the LM (language_ce).
#pragma once

#include <torch/torch.h>

#include "model/net/config.h"
#include "model/net/encoder.h"
#include "model/net/lm.h"
#include "model/net/prl.h"
#include "model/net/tokenizer.h"

namespace model::net {

// Everything computed once per scan and shared by all its questions.
struct ScanState {
  PointTokens tokens;    // c (P,2), F (P,C)
  torch::Tensor prefix;  // (P,d) projector output
  PrefixCache cache;     // LM K/V of the prefix
  Proposals props;       // PRL variants only (undefined tensors otherwise)
};

struct SpatialLmImpl : torch::nn::Module {
  SpatialLmImpl(const NetConfig& cfg, const Tokenizer& tok);

  // tokens -> prefix (P,d) = MLP(F) + W_pos phi(c) (+ W_cls pi with class evidence, where the
  // tokens carry pi)
  torch::Tensor project(const PointTokens& tokens);
  // Point tokens -> the shared per-scan state (prefix, its LM cache, PRL proposals).
  ScanState prepare(const PointTokens& tokens);
  // ids (Q,T) -> hidden (Q,T,d) with the scan's prefix; `extra` (Q,T,d) as LanguageModel::run_text.
  torch::Tensor run_questions(ScanState& st, const torch::Tensor& ids, const torch::Tensor& extra = {});
  // Hop variants: proposals j (N) int64 of the scan -> (N,d) = W_fb [f_j, phi(p_j)], the input
  // the token after a hop's <loc> receives ("this one"). W_fb starts at zero.
  torch::Tensor hop_feedback(const ScanState& st, const torch::Tensor& j);
  // h_loc (Q,d) -> (Q,2) metres, smooth_l1 variant.
  torch::Tensor regress(const torch::Tensor& h_loc);

  // Parameter groups for the optimiser: the encoder vs everything else.
  std::vector<torch::Tensor> encoder_parameters();
  std::vector<torch::Tensor> head_parameters();

  NetConfig cfg;
  PointEncoder encoder{nullptr};
  torch::nn::Linear proj1{nullptr}, proj2{nullptr}, proj_pos{nullptr};
  LanguageModel lm{nullptr};
  PrlHead prl{nullptr};
  torch::nn::Linear reg1{nullptr}, reg2{nullptr};
  torch::nn::Linear hop_fb{nullptr};  // hop variants only
  torch::nn::Linear proj_cls{nullptr};  // class_evidence only, starts at zero
};
TORCH_MODULE(SpatialLm);

// Scene points -> encoder input (grid sampling and the voxel hierarchy of cfg).
EncoderInput scan_to_input(const std::vector<LidarPoint>& points, const NetConfig& cfg, VoxelHierarchy* keep = nullptr);

}  // namespace model::net
