// Point-Retrieved Localization (docs/model.md): query-independent proposals from the
// point tokens (a_i, NMS seeds o_j, aggregation to f_j, p_j), then per query a proposal-level
// attention alpha over keys k_j (with or without Key PE) and a point-level refinement beta
// over N_ref around p_{j*}.
#pragma once

#include <torch/torch.h>

#include "model/net/config.h"

namespace model::net {

// Per scan; shared by every question on it.
struct Proposals {
  torch::Tensor a;       // (P) a_i = g_prop(F_i) + eta * sg(||F_i||)
  torch::Tensor seeds;   // (M') int64 token index of each seed, M' <= M
  torch::Tensor o;       // (M',2) seed positions o_j
  torch::Tensor member;  // (M',P) bool, i in N(j) <=> ||c_i - o_j|| <= r_agg
  torch::Tensor w;       // (M',P) w_ij = softmax_{i in N(j)} a_i (0 outside N(j))
  torch::Tensor f;       // (M',C) f_j = sum_i w_ij F_i
  torch::Tensor p;       // (M',2) p_j = sum_i w_ij c_i
  torch::Tensor cls;     // (M',K) pi_j = sum_i w_ij pi_i, class evidence (NetConfig::class_evidence);
                         //        undefined without it
};

// Per question batch.
struct PrlOutput {
  torch::Tensor s;         // (Q,M') s_j = q k_j / sqrt(d_attn)
  torch::Tensor alpha;     // (Q,M') softmax(s)
  torch::Tensor p_coarse;  // (Q,2) p~ = sum_j alpha_j p_j
  torch::Tensor j_star;    // (Q) int64 argmax_j s_j
  torch::Tensor ref;       // (Q,P) bool, N_ref = {i : ||c_i - p_{j*}|| <= r_agg}
  torch::Tensor beta;      // (Q,P) softmax over N_ref (0 outside)
  torch::Tensor p_hat;     // (Q,2) p^ = sum_{i in N_ref} beta_i c_i, or p~ where fallback
                           //       (prl_keype_offset: plus `offset`)
  torch::Tensor fallback;  // (Q) bool, |N_ref| < min_ref_points
  torch::Tensor offset;    // (Q,2) prl_keype_offset only: the bounded offset added to p^
};

// a (P), c (P,2) -> seed indices (M') by descending a_i, suppressing seeds within r_nms
// of an already chosen one (xy); discrete, no gradient. `candidate` (P) bool, when given,
// says which tokens may become seeds (all of them when it is undefined).
torch::Tensor nms_seeds(const torch::Tensor& a, const torch::Tensor& c, int M, double r_nms,
                        const torch::Tensor& candidate = {});

// a (P), F (P,C), c (P,2) -> proposals (differentiable in a and F through w_ij). Seeds come
// from `candidate` as in nms_seeds; the neighbourhoods N(j) hold every token.
Proposals aggregate_proposals(const torch::Tensor& a, const torch::Tensor& F, const torch::Tensor& c, int M,
                              double r_nms, double r_agg, const torch::Tensor& candidate = {});

// The seed gates [ours]: the tokens whose foreground probability p_fg (P) is at least
// `min_fg` (min_fg > 0 and p_fg defined), and that lie over an object-like cluster
// (object_like (P) bool, when defined). Where both gates are on and no token passes both, the
// objectness gate alone, then the foreground gate alone; undefined (no gate, the paper's seeds)
// when no gate is on or no token passes any (a scan of nothing but background).
torch::Tensor seed_candidates(const torch::Tensor& p_fg, double min_fg, const torch::Tensor& object_like = {});

// q (Q,d), k (M',d), k_pt (P,d) = F_i W_k', c (P,2) -> PRL output.
PrlOutput retrieve_and_refine(const torch::Tensor& q, const torch::Tensor& k, const torch::Tensor& k_pt,
                              const torch::Tensor& c, const Proposals& props, double r_agg, int min_ref_points);

// x (Q,D) -> bound * tanh(l2(gelu(l1(x)))): each component within [-bound, bound].
torch::Tensor bounded_offset(const torch::Tensor& x, torch::nn::Linear& l1, torch::nn::Linear& l2, double bound);

// s (Q,M'), positives (Q,M') bool -> (Q) L_con = -1/|P+| sum_{j in P+} log softmax(s/tau)_j,
// 0 where P+ is empty; valid (Q) bool says which rows have a positive.
torch::Tensor contrastive_loss(const torch::Tensor& s, const torch::Tensor& positives, double tau,
                               torch::Tensor* valid = nullptr);

struct PrlHeadImpl : torch::nn::Module {
  PrlHeadImpl(const NetConfig& cfg, int C);

  // F (P,C), c (P,2), p_fg (P) the tokens' foreground probability, object_like (P) bool (each
  // may be undefined) -> proposals; seeds where seed_candidates lets them (cfg.seed_min_fg,
  // and object_like when cfg.seed_objectness).
  // With cfg.class_evidence, `cls` (P,K) the tokens' class probabilities gives each proposal
  // pi_j, aggregated with the same w_ij as f_j.
  Proposals proposals(const torch::Tensor& F, const torch::Tensor& c, const torch::Tensor& p_fg = {},
                      const torch::Tensor& object_like = {}, const torch::Tensor& cls = {});
  // h_loc (Q,d_model) -> PRL output over `props` (with the offset for prl_keype_offset)
  PrlOutput forward(const torch::Tensor& h_loc, const Proposals& props, const torch::Tensor& F, const torch::Tensor& c);
  // proposals -> k (M',d_attn) = f_j W_k (+ W_p phi(p_j) with Key PE) (+ W_c pi_j with class
  // evidence, where the proposals carry pi_j)
  torch::Tensor keys(const Proposals& props);

  NetConfig cfg;
  bool key_pe;
  torch::nn::Linear g1{nullptr}, g2{nullptr};     // g_prop
  torch::nn::Linear W_q{nullptr}, W_k{nullptr}, W_k2{nullptr}, W_p{nullptr};
  // prl_keype_offset: the offset MLP on [h_loc, f_j*, phi(p^)]; absent (null) otherwise, so
  // the other variants' checkpoints hold exactly the paper's tensors.
  torch::nn::Linear off1{nullptr}, off2{nullptr};
  // class_evidence only: pi_j -> key, starting at zero; absent otherwise.
  torch::nn::Linear W_c{nullptr};
};
TORCH_MODULE(PrlHead);

}  // namespace model::net
