// PRL: proposals by NMS + neighbourhood aggregation, proposal retrieval, point refinement.
#include "model/net/prl.h"

#include <cmath>

#include "model/net/lm.h"

namespace model::net {

torch::Tensor nms_seeds(const torch::Tensor& a, const torch::Tensor& c, int M, double r_nms,
                        const torch::Tensor& candidate) {
  auto order = std::get<1>(torch::sort(a.detach(), 0, /*descending=*/true));
  if (candidate.defined()) order = order.masked_select(candidate.index_select(0, order));
  auto ord = order.accessor<int64_t, 1>();
  auto cc = c.detach().to(torch::kDouble).contiguous();
  auto ca = cc.accessor<double, 2>();
  std::vector<int64_t> picked;
  const double r2 = r_nms * r_nms;
  for (int64_t n = 0; n < ord.size(0) && static_cast<int>(picked.size()) < M; ++n) {
    int64_t i = ord[n];
    bool ok = true;
    for (int64_t j : picked) {
      double dx = ca[i][0] - ca[j][0], dy = ca[i][1] - ca[j][1];
      if (dx * dx + dy * dy < r2) { ok = false; break; }
    }
    if (ok) picked.push_back(i);
  }
  return torch::tensor(picked, torch::kLong);
}

Proposals aggregate_proposals(const torch::Tensor& a, const torch::Tensor& F, const torch::Tensor& c, int M,
                              double r_nms, double r_agg, const torch::Tensor& candidate) {
  Proposals pr;
  pr.a = a;
  pr.seeds = nms_seeds(a, c, M, r_nms, candidate);
  pr.o = c.index_select(0, pr.seeds).detach();                        // (M',2)
  auto d = torch::cdist(pr.o, c.detach());                            // (M',P)
  pr.member = d <= r_agg;
  auto logits = a.unsqueeze(0).expand({pr.o.size(0), a.size(0)});    // (M',P)
  pr.w = torch::softmax(logits.masked_fill(pr.member.logical_not(), -1e30), 1) * pr.member.to(a.dtype());
  pr.f = torch::matmul(pr.w, F);                                      // (M',C)
  pr.p = torch::matmul(pr.w, c);                                      // (M',2)
  return pr;
}

torch::Tensor seed_candidates(const torch::Tensor& p_fg, double min_fg, const torch::Tensor& object_like) {
  torch::Tensor fg, obj;
  if (min_fg > 0 && p_fg.defined() && p_fg.numel() > 0) fg = p_fg.detach() >= min_fg;
  if (object_like.defined() && object_like.numel() > 0) obj = object_like.to(torch::kBool);
  auto any = [](const torch::Tensor& g) { return g.defined() && g.any().item<bool>(); };
  if (fg.defined() && obj.defined()) {
    auto both = fg.logical_and(obj);
    if (any(both)) return both;
  }
  if (any(obj)) return obj;
  if (any(fg)) return fg;
  return {};
}

PrlOutput retrieve_and_refine(const torch::Tensor& q, const torch::Tensor& k, const torch::Tensor& k_pt,
                              const torch::Tensor& c, const Proposals& props, double r_agg, int min_ref_points) {
  PrlOutput out;
  const double scale = 1.0 / std::sqrt(static_cast<double>(q.size(1)));
  out.s = torch::matmul(q, k.transpose(0, 1)) * scale;                 // (Q,M')
  out.alpha = torch::softmax(out.s, 1);
  out.p_coarse = torch::matmul(out.alpha, props.p);                    // (Q,2)
  out.j_star = std::get<1>(out.s.detach().max(1));                    // (Q)
  auto pj = props.p.detach().index_select(0, out.j_star);             // (Q,2)
  out.ref = torch::cdist(pj, c.detach()) <= r_agg;                    // (Q,P)
  auto t = torch::matmul(q, k_pt.transpose(0, 1)) * scale;             // (Q,P)
  out.beta = torch::softmax(t.masked_fill(out.ref.logical_not(), -1e30), 1) * out.ref.to(q.dtype());
  auto refined = torch::matmul(out.beta, c);                           // (Q,2)
  out.fallback = out.ref.sum(1) < min_ref_points;                     // (Q)
  out.p_hat = torch::where(out.fallback.unsqueeze(1), out.p_coarse, refined);
  return out;
}

torch::Tensor bounded_offset(const torch::Tensor& x, torch::nn::Linear& l1, torch::nn::Linear& l2, double bound) {
  return bound * torch::tanh(l2->forward(torch::gelu(l1->forward(x))));
}

torch::Tensor contrastive_loss(const torch::Tensor& s, const torch::Tensor& positives, double tau, torch::Tensor* valid) {
  auto logp = torch::log_softmax(s / tau, 1);                          // (Q,M')
  auto pos = positives.to(s.dtype());
  auto n = pos.sum(1);                                                 // (Q)
  auto loss = -(logp * pos).sum(1) / n.clamp_min(1);
  if (valid) *valid = n > 0;
  return loss;
}

PrlHeadImpl::PrlHeadImpl(const NetConfig& c, int C) : cfg(c), key_pe(variant_uses_key_pe(c.variant)) {
  g1 = register_module("g1", torch::nn::Linear(C, C));
  g2 = register_module("g2", torch::nn::Linear(C, 1));
  W_q = register_module("W_q", torch::nn::Linear(torch::nn::LinearOptions(cfg.d_model, cfg.d_attn).bias(false)));
  W_k = register_module("W_k", torch::nn::Linear(torch::nn::LinearOptions(C, cfg.d_attn).bias(false)));
  W_k2 = register_module("W_k2", torch::nn::Linear(torch::nn::LinearOptions(C, cfg.d_attn).bias(false)));
  // Key PE: W_p starts at zero so prl_keype begins as prl (docs/model.md).
  W_p = register_module("W_p", torch::nn::Linear(torch::nn::LinearOptions(4 * cfg.B, cfg.d_attn).bias(false)));
  if (variant_has_offset(cfg.variant)) {
    off1 = register_module("off1", torch::nn::Linear(cfg.d_model + C + 4 * cfg.B, cfg.d_model));
    off2 = register_module("off2", torch::nn::Linear(cfg.d_model, 2));
  }
  torch::NoGradGuard ng;
  W_p->weight.zero_();
  // The offset starts at exactly zero, so prl_keype_offset begins as prl_keype (and can be
  // initialised from a prl_keype checkpoint).
  if (off2) {
    off2->weight.zero_();
    off2->bias.zero_();
  }
  if (cfg.class_evidence) {
    W_c = register_module("W_c", torch::nn::Linear(torch::nn::LinearOptions(cfg.num_seg_classes, cfg.d_attn).bias(false)));
    W_c->weight.zero_();  // begins as the keys without class evidence
  }
}

Proposals PrlHeadImpl::proposals(const torch::Tensor& F, const torch::Tensor& c, const torch::Tensor& p_fg,
                                 const torch::Tensor& object_like, const torch::Tensor& cls) {
  // a_i = g_prop(F_i) + eta * sg(||F_i||)
  auto a = g2->forward(torch::gelu(g1->forward(F))).squeeze(1) + cfg.eta * F.detach().norm(2, 1);  // (P)
  const auto candidate = seed_candidates(p_fg, cfg.seed_min_fg, cfg.seed_objectness ? object_like : torch::Tensor());
  auto pr = aggregate_proposals(a, F, c, cfg.M, cfg.r_nms, cfg.r_agg, candidate);
  if (W_c && cls.defined()) pr.cls = torch::matmul(pr.w, cls);        // (M',K) pi_j
  return pr;
}

torch::Tensor PrlHeadImpl::keys(const Proposals& props) {
  auto k = W_k->forward(props.f);                                            // (M',d_attn)
  if (key_pe) k = k + W_p->forward(fourier_features(props.p, cfg.B, cfg.R));  // + W_p phi(p_j)
  if (W_c && props.cls.defined()) k = k + W_c->forward(props.cls);           // + W_c pi_j
  return k;
}

PrlOutput PrlHeadImpl::forward(const torch::Tensor& h_loc, const Proposals& props, const torch::Tensor& F,
                               const torch::Tensor& c) {
  auto q = W_q->forward(h_loc);                                        // (Q,d_attn)
  auto out = retrieve_and_refine(q, keys(props), W_k2->forward(F), c, props, cfg.r_agg, cfg.min_ref_points);
  if (off1) {
    // Delta(h_loc, f_j*): what the question asks, what the retrieved proposal is, and where it
    // lies (the side the sensor saw); the box centre may lie behind the only face with points.
    auto f_star = props.f.index_select(0, out.j_star);                // (Q,C)
    auto where = fourier_features(out.p_hat.detach(), cfg.B, cfg.R);   // (Q,4B)
    out.offset = bounded_offset(torch::cat({h_loc, f_star, where}, 1), off1, off2, cfg.offset_bound);
    out.p_hat = out.p_hat + out.offset;
  }
  return out;
}

}  // namespace model::net
