// Decoder-only, pre-norm, causal transformer LM over the closed vocabulary. The point-token
// prefix is run once per scan (its per-layer K/V kept); any number of questions on that scan
// then attend to the shared prefix cache plus their own causal context.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "model/net/config.h"
#include "model/net/tokenizer.h"

namespace model::net {

struct PrefixCache {
  std::vector<torch::Tensor> k, v;  // per layer: (H,P,dh)
  int64_t P = 0;
};

struct LmLayerImpl : torch::nn::Module {
  LmLayerImpl(int d, int heads, int d_ff);
  // Prefix: h (P,d) -> (P,d), causal among the prefix; fills k_out, v_out (H,P,dh).
  torch::Tensor forward_prefix(const torch::Tensor& h, torch::Tensor& k_out, torch::Tensor& v_out);
  // Text: h (Q,T,d), prefix k,v (H,P,dh) -> (Q,T,d); each text position sees the whole
  // prefix and the text positions up to itself.
  torch::Tensor forward_text(const torch::Tensor& h, const torch::Tensor& pk, const torch::Tensor& pv);

  int d, heads;
  torch::nn::LayerNorm ln1{nullptr}, ln2{nullptr};
  torch::nn::Linear qkv{nullptr}, proj{nullptr}, fc1{nullptr}, fc2{nullptr};
};
TORCH_MODULE(LmLayer);

struct LanguageModelImpl : torch::nn::Module {
  LanguageModelImpl(const NetConfig& cfg, const Tokenizer& tok);

  // prefix embeddings (P,d) -> cache of every layer's K/V.
  PrefixCache run_prefix(const torch::Tensor& prefix);
  // ids (Q,T) int64 -> final hidden states (Q,T,d) (after the final LayerNorm). `extra`
  // (Q,T,d), where defined, is added to the input embeddings (the hop variants' feedback).
  torch::Tensor run_text(const torch::Tensor& ids, const PrefixCache& cache, const torch::Tensor& extra = {});
  // hidden (...,d) -> logits (...,vocab)
  torch::Tensor logits(const torch::Tensor& hidden);
  // ids (Q,T) -> embeddings (Q,T,d): token + position + Fourier features of bin values.
  torch::Tensor embed(const torch::Tensor& ids);

  NetConfig cfg;
  int vocab = 0;
  torch::nn::Embedding tok_emb{nullptr}, pos_emb{nullptr};
  torch::nn::Linear bin_fourier{nullptr};
  torch::Tensor bin_phi;     // (vocab, 4*B_c) Fourier features of each bin token's value, 0 elsewhere
  std::vector<LmLayer> layers;
  torch::nn::LayerNorm ln_f{nullptr};
  torch::nn::Linear head{nullptr};
};
TORCH_MODULE(LanguageModel);

// phi(p) = [sin(pi 2^b p / R), cos(pi 2^b p / R)]_{b<B}: p (...,D) -> (...,2*B*D)
torch::Tensor fourier_features(const torch::Tensor& p, int B, double R);

}  // namespace model::net
