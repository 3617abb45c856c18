// The decoder-only LM with a shared, once-per-scan point-token prefix.
#include "model/net/lm.h"

#include <cmath>

namespace model::net {

namespace Fn = torch::nn::functional;

torch::Tensor fourier_features(const torch::Tensor& p, int B, double R) {
  auto freq = torch::pow(2.0, torch::arange(B, p.options())) * (M_PI / R);  // (B)
  auto a = p.unsqueeze(-1) * freq;                                          // (...,D,B)
  auto out = torch::cat({torch::sin(a), torch::cos(a)}, -1);                // (...,D,2B)
  return out.flatten(-2);                                                   // (...,2BD)
}

LmLayerImpl::LmLayerImpl(int d_, int h_, int d_ff) : d(d_), heads(h_) {
  ln1 = register_module("ln1", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})));
  ln2 = register_module("ln2", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})));
  qkv = register_module("qkv", torch::nn::Linear(d, 3 * d));
  proj = register_module("proj", torch::nn::Linear(d, d));
  fc1 = register_module("fc1", torch::nn::Linear(d, d_ff));
  fc2 = register_module("fc2", torch::nn::Linear(d_ff, d));
}

torch::Tensor LmLayerImpl::forward_prefix(const torch::Tensor& h, torch::Tensor& k_out, torch::Tensor& v_out) {
  const int64_t P = h.size(0), dh = d / heads;
  auto t = qkv->forward(ln1->forward(h)).view({P, 3, heads, dh}).permute({1, 2, 0, 3});  // (3,H,P,dh)
  auto q = t[0];
  k_out = t[1];
  v_out = t[2];
  auto att = torch::matmul(q, k_out.transpose(-1, -2)) / std::sqrt(static_cast<double>(dh));  // (H,P,P)
  auto causal = torch::ones({P, P}, torch::kBool).triu(1);
  att = att.masked_fill(causal, -1e9);
  auto o = torch::matmul(torch::softmax(att, -1), v_out).permute({1, 0, 2}).reshape({P, d});  // (P,d)
  auto x = h + proj->forward(o);
  return x + fc2->forward(Fn::gelu(fc1->forward(ln2->forward(x))));
}

torch::Tensor LmLayerImpl::forward_text(const torch::Tensor& h, const torch::Tensor& pk, const torch::Tensor& pv) {
  const int64_t Q = h.size(0), T = h.size(1), dh = d / heads;
  auto t = qkv->forward(ln1->forward(h)).view({Q, T, 3, heads, dh}).permute({2, 0, 3, 1, 4});  // (3,Q,H,T,dh)
  auto q = t[0], k = t[1], v = t[2];
  const double scale = 1.0 / std::sqrt(static_cast<double>(dh));
  auto att_p = torch::matmul(q, pk.transpose(-1, -2).unsqueeze(0)) * scale;  // (Q,H,T,P) prefix shared
  auto att_s = torch::matmul(q, k.transpose(-1, -2)) * scale;                // (Q,H,T,T)
  auto causal = torch::ones({T, T}, torch::kBool).triu(1);
  att_s = att_s.masked_fill(causal, -1e9);
  auto w = torch::softmax(torch::cat({att_p, att_s}, -1), -1);               // (Q,H,T,P+T)
  const int64_t P = pk.size(1);
  auto o = torch::matmul(w.slice(-1, 0, P), pv.unsqueeze(0)) + torch::matmul(w.slice(-1, P, P + T), v);  // (Q,H,T,dh)
  o = o.permute({0, 2, 1, 3}).reshape({Q, T, d});
  auto x = h + proj->forward(o);
  return x + fc2->forward(Fn::gelu(fc1->forward(ln2->forward(x))));
}

LanguageModelImpl::LanguageModelImpl(const NetConfig& c, const Tokenizer& tok) : cfg(c), vocab(tok.size()) {
  const int d = cfg.d_model;
  tok_emb = register_module("tok_emb", torch::nn::Embedding(vocab, d));
  pos_emb = register_module("pos_emb", torch::nn::Embedding(cfg.max_text_len, d));
  const int nf = 2 * cfg.fourier_bands_c;
  bin_fourier = register_module("bin_fourier", torch::nn::Linear(nf, d));
  // Bin tokens carry the value they stand for, so "3.25" and "3.50" start out close.
  bin_phi = torch::zeros({vocab, nf});
  for (int id = 0; id < vocab; ++id)
    if (tok.is_bin(id))
      bin_phi[id] = fourier_features(torch::tensor({static_cast<float>(tok.bin_value(id))}), cfg.fourier_bands_c, cfg.R);
  bin_phi = register_buffer("bin_phi", bin_phi);
  for (int l = 0; l < cfg.lm_layers; ++l)
    layers.push_back(register_module("layer" + std::to_string(l), LmLayer(d, cfg.lm_heads, cfg.d_ff)));
  ln_f = register_module("ln_f", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})));
  head = register_module("head", torch::nn::Linear(d, vocab));
  torch::nn::init::normal_(tok_emb->weight, 0.0, 0.02);
  torch::nn::init::normal_(pos_emb->weight, 0.0, 0.02);
}

torch::Tensor LanguageModelImpl::embed(const torch::Tensor& ids) {
  const int64_t T = ids.size(1);
  auto pos = torch::arange(T, torch::kLong);
  return tok_emb->forward(ids) + pos_emb->forward(pos).unsqueeze(0) +
         bin_fourier->forward(bin_phi.index_select(0, ids.reshape({-1})).view({ids.size(0), T, -1}));
}

PrefixCache LanguageModelImpl::run_prefix(const torch::Tensor& prefix) {
  PrefixCache cache;
  cache.P = prefix.size(0);
  auto h = prefix;
  for (auto& layer : layers) {
    torch::Tensor k, v;
    h = layer->forward_prefix(h, k, v);
    cache.k.push_back(k);
    cache.v.push_back(v);
  }
  return cache;
}

torch::Tensor LanguageModelImpl::run_text(const torch::Tensor& ids, const PrefixCache& cache, const torch::Tensor& extra) {
  if (ids.size(1) > cfg.max_text_len)
    throw std::runtime_error("question too long: " + std::to_string(ids.size(1)) + " tokens, the model takes at most " +
                             std::to_string(cfg.max_text_len));
  auto h = embed(ids);
  if (extra.defined()) h = h + extra;
  for (size_t l = 0; l < layers.size(); ++l) h = layers[l]->forward_text(h, cache.k[l], cache.v[l]);
  return ln_f->forward(h);
}

torch::Tensor LanguageModelImpl::logits(const torch::Tensor& hidden) { return head->forward(hidden); }

}  // namespace model::net
