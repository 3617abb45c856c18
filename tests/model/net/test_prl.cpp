// PRL against hand-computed values on a 10-token example (scores, NMS, aggregation, both
// softmaxes, fallback), Key PE with W_p = 0, and a finite-difference gradient check.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "model/net/prl.h"

namespace {

using namespace model::net;

// c_i, a_i of the example; F_i = [i, 1].
const double kC[10][2] = {{0, 0}, {1, 0}, {0, 1}, {10, 0}, {11, 0}, {0, 10}, {0.5, 10}, {20, 20}, {30, 30}, {-20, 5}};
const double kA[10] = {3, 1, 2, 5, 0, 4, 1, 0.5, 0.2, 0.1};

struct Example {
  torch::Tensor a, F, c;
};

Example example(torch::Dtype dt) {
  Example e;
  e.c = torch::zeros({10, 2}, dt);
  e.a = torch::zeros({10}, dt);
  e.F = torch::zeros({10, 2}, dt);
  for (int i = 0; i < 10; ++i) {
    e.c[i][0] = kC[i][0];
    e.c[i][1] = kC[i][1];
    e.a[i] = kA[i];
    e.F[i][0] = i;
    e.F[i][1] = 1;
  }
  return e;
}

// softmax-weighted mean of F/c over the listed members, computed by hand.
void hand_aggregate(std::vector<int> members, double out_f[2], double out_p[2]) {
  double z = 0;
  for (int i : members) z += std::exp(kA[i]);
  out_f[0] = out_f[1] = out_p[0] = out_p[1] = 0;
  for (int i : members) {
    double w = std::exp(kA[i]) / z;
    out_f[0] += w * i;
    out_f[1] += w;
    out_p[0] += w * kC[i][0];
    out_p[1] += w * kC[i][1];
  }
}

TEST(Prl, NmsAndAggregationMatchHandComputation) {
  auto e = example(torch::kDouble);
  auto pr = aggregate_proposals(e.a, e.F, e.c, /*M=*/4, /*r_nms=*/2.0, /*r_agg=*/2.5);
  // a sorted: 3 (5), 5 (4), 0 (3), 2 (2, suppressed by 0), 1 (suppressed by 0), 6 (suppressed by 5), 7 (0.5).
  ASSERT_EQ(pr.seeds.size(0), 4);
  EXPECT_EQ(pr.seeds[0].item<int64_t>(), 3);
  EXPECT_EQ(pr.seeds[1].item<int64_t>(), 5);
  EXPECT_EQ(pr.seeds[2].item<int64_t>(), 0);
  EXPECT_EQ(pr.seeds[3].item<int64_t>(), 7);
  const std::vector<std::vector<int>> members = {{3, 4}, {5, 6}, {0, 1, 2}, {7}};
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(pr.member[j].sum().item<int64_t>(), static_cast<int64_t>(members[j].size())) << "seed " << j;
    double f[2], p[2];
    hand_aggregate(members[j], f, p);
    EXPECT_NEAR(pr.f[j][0].item<double>(), f[0], 1e-12);
    EXPECT_NEAR(pr.f[j][1].item<double>(), f[1], 1e-12);
    EXPECT_NEAR(pr.p[j][0].item<double>(), p[0], 1e-12);
    EXPECT_NEAR(pr.p[j][1].item<double>(), p[1], 1e-12);
    EXPECT_NEAR(pr.w[j].sum().item<double>(), 1.0, 1e-12);
  }
  // Seed 0's aggregation, written out: w = softmax(3, 1, 2) over tokens 0, 1, 2.
  const double z = std::exp(3.0) + std::exp(1.0) + std::exp(2.0);
  EXPECT_NEAR(pr.p[2][0].item<double>(), std::exp(1.0) / z, 1e-12);
  EXPECT_NEAR(pr.p[2][1].item<double>(), std::exp(2.0) / z, 1e-12);
  EXPECT_NEAR(pr.o[1][0].item<double>(), 0.0, 1e-12);
  EXPECT_NEAR(pr.o[1][1].item<double>(), 10.0, 1e-12);
}

// The foreground seed gate: only tokens with p_fg >= seed_min_fg become seeds; the
// neighbourhoods still hold every token, and a scan with no foreground keeps the paper's seeds.
TEST(Prl, ForegroundGateRestrictsSeedsNotNeighbourhoods) {
  auto e = example(torch::kDouble);
  // Token 3 (the highest a_i) and token 5 are background; 0, 2, 4, 7 are foreground.
  auto p_fg = torch::tensor({0.9, 0.1, 0.8, 0.2, 0.75, 0.3, 0.1, 0.95, 0.1, 0.1}, torch::kDouble);
  EXPECT_FALSE(seed_candidates(p_fg, 0.0).defined()) << "0 = the paper's seeds";
  EXPECT_FALSE(seed_candidates(torch::Tensor(), 0.7).defined());
  EXPECT_FALSE(seed_candidates(p_fg, 0.99).defined()) << "no token passes: no gate";
  auto gate = seed_candidates(p_fg, 0.7);
  ASSERT_TRUE(gate.defined());
  EXPECT_EQ(gate.sum().item<int64_t>(), 4);
  auto pr = aggregate_proposals(e.a, e.F, e.c, /*M=*/4, /*r_nms=*/2.0, /*r_agg=*/2.5, gate);
  // Candidates by a_i: 0 (3), 2 (2, within 2 m of 0: suppressed), 4 (0), 7 (0.5) -> 0, 7, 4.
  ASSERT_EQ(pr.seeds.size(0), 3);
  EXPECT_EQ(pr.seeds[0].item<int64_t>(), 0);
  EXPECT_EQ(pr.seeds[1].item<int64_t>(), 7);
  EXPECT_EQ(pr.seeds[2].item<int64_t>(), 4);
  // Seed 4's neighbourhood still holds the background token 3 (1 m away), weighted by a_i.
  EXPECT_EQ(pr.member[2].sum().item<int64_t>(), 2);
  double f[2], p[2];
  hand_aggregate({3, 4}, f, p);
  EXPECT_NEAR(pr.p[2][0].item<double>(), p[0], 1e-12);
  EXPECT_NEAR(pr.f[2][0].item<double>(), f[0], 1e-12);
  // Without the gate the same call gives the paper's seeds.
  auto paper = aggregate_proposals(e.a, e.F, e.c, 4, 2.0, 2.5, seed_candidates(p_fg, 0.0));
  EXPECT_EQ(paper.seeds[0].item<int64_t>(), 3);
}

// A prl_keype head (M = 8, C = 16) and 40 random tokens in a 40 m square, drawn after
// torch::manual_seed(seed); `change` edits the configuration first.
struct RandomScan {
  PrlHead head{nullptr};
  torch::Tensor F, c;
};

RandomScan random_scan(uint64_t seed, const std::function<void(model::NetConfig&)>& change = {}) {
  model::NetConfig cfg;
  cfg.variant = model::Variant::prl_keype;
  cfg.M = 8;
  if (change) change(cfg);
  torch::manual_seed(seed);
  RandomScan r;
  r.head = PrlHead(cfg, 16);
  r.F = torch::randn({40, 16});
  r.c = torch::rand({40, 2}) * 40;
  return r;
}

TEST(Prl, HeadGatesSeedsByItsConfig) {
  auto [head, F, c] = random_scan(4);
  auto p_fg = torch::rand({40});
  auto ungated = head->proposals(F, c, p_fg);  // seed_min_fg = 0: p_fg is ignored
  EXPECT_TRUE(torch::equal(ungated.seeds, head->proposals(F, c).seeds));
  head->cfg.seed_min_fg = 0.6f;
  auto gated = head->proposals(F, c, p_fg);
  ASSERT_GT(gated.seeds.size(0), 0);
  for (int64_t k = 0; k < gated.seeds.size(0); ++k)
    EXPECT_GE(p_fg[gated.seeds[k].item<int64_t>()].item<float>(), 0.6f) << "seed " << k;
  EXPECT_FALSE(torch::equal(ungated.seeds, gated.seeds));
}

TEST(Prl, ObjectnessGateCombinesWithTheForegroundGate) {
  auto p_fg = torch::tensor({0.9, 0.1, 0.8, 0.2, 0.75, 0.3}, torch::kDouble);
  auto obj = torch::tensor({true, true, false, false, true, false}, torch::kBool);
  auto as_vec = [](const torch::Tensor& g) {
    std::vector<int> v;
    for (int64_t k = 0; k < g.size(0); ++k) v.push_back(g[k].item<bool>());
    return v;
  };
  EXPECT_EQ(as_vec(seed_candidates(p_fg, 0.0, obj)), (std::vector<int>{1, 1, 0, 0, 1, 0})) << "objectness alone";
  EXPECT_EQ(as_vec(seed_candidates(p_fg, 0.7, obj)), (std::vector<int>{1, 0, 0, 0, 1, 0})) << "both";
  // No token passes both: the objectness gate alone, then the foreground gate alone.
  EXPECT_EQ(as_vec(seed_candidates(p_fg, 0.85, torch::tensor({false, true, true, false, false, false}))),
            (std::vector<int>{0, 1, 1, 0, 0, 0}));
  EXPECT_EQ(as_vec(seed_candidates(p_fg, 0.7, torch::zeros({6}, torch::kBool))), (std::vector<int>{1, 0, 1, 0, 1, 0}));
  EXPECT_FALSE(seed_candidates(p_fg, 0.0, torch::zeros({6}, torch::kBool)).defined()) << "nothing passes: no gate";
  EXPECT_FALSE(seed_candidates(p_fg, 0.0, torch::Tensor()).defined());
}

TEST(Prl, HeadAppliesTheObjectnessGateOnlyWhenConfigured) {
  auto [head, F, c] = random_scan(5);
  auto obj = torch::rand({40}) < 0.3;
  auto ungated = head->proposals(F, c, {}, obj);  // seed_objectness = false: obj is ignored
  EXPECT_TRUE(torch::equal(ungated.seeds, head->proposals(F, c).seeds));
  head->cfg.seed_objectness = true;
  auto gated = head->proposals(F, c, {}, obj);
  ASSERT_GT(gated.seeds.size(0), 0);
  for (int64_t k = 0; k < gated.seeds.size(0); ++k)
    EXPECT_TRUE(obj[gated.seeds[k].item<int64_t>()].item<bool>()) << "seed " << k;
}

TEST(Prl, RetrievalRefinementAndFallback) {
  auto e = example(torch::kDouble);
  auto pr = aggregate_proposals(e.a, e.F, e.c, 4, 2.0, 2.5);
  auto k = pr.f;        // W_k = I
  auto k_pt = e.F;      // W_k' = I
  const double sq2 = std::sqrt(2.0);
  {  // q = (-1, 0): s_j = -f_j[0] / sqrt(2) -> j* = seed of token 0 (smallest mean index)
    auto q = torch::tensor({{-1.0, 0.0}}, torch::kDouble);
    auto out = retrieve_and_refine(q, k, k_pt, e.c, pr, 2.5, 3);
    double s[4], zs = 0;
    for (int j = 0; j < 4; ++j) {
      s[j] = -pr.f[j][0].item<double>() / sq2;
      EXPECT_NEAR(out.s[0][j].item<double>(), s[j], 1e-12);
      zs += std::exp(s[j]);
    }
    double pc[2] = {0, 0};
    for (int j = 0; j < 4; ++j) {
      const double al = std::exp(s[j]) / zs;
      EXPECT_NEAR(out.alpha[0][j].item<double>(), al, 1e-12);
      pc[0] += al * pr.p[j][0].item<double>();
      pc[1] += al * pr.p[j][1].item<double>();
    }
    EXPECT_NEAR(out.p_coarse[0][0].item<double>(), pc[0], 1e-12);
    EXPECT_NEAR(out.p_coarse[0][1].item<double>(), pc[1], 1e-12);
    EXPECT_EQ(out.j_star[0].item<int64_t>(), 2);
    // N_ref around p_{j*} ~ (0.09, 0.24): tokens 0, 1, 2; beta = softmax(-i / sqrt 2).
    EXPECT_EQ(out.ref[0].sum().item<int64_t>(), 3);
    EXPECT_FALSE(out.fallback[0].item<bool>());
    const double zb = 1 + std::exp(-1 / sq2) + std::exp(-2 / sq2);
    const double b1 = std::exp(-1 / sq2) / zb, b2 = std::exp(-2 / sq2) / zb;
    EXPECT_NEAR(out.beta[0][0].item<double>(), 1 / zb, 1e-12);
    EXPECT_NEAR(out.beta[0][1].item<double>(), b1, 1e-12);
    EXPECT_NEAR(out.beta[0][2].item<double>(), b2, 1e-12);
    EXPECT_NEAR(out.beta[0][3].item<double>(), 0.0, 1e-15);
    EXPECT_NEAR(out.p_hat[0][0].item<double>(), b1, 1e-12);  // p^ = sum beta_i c_i
    EXPECT_NEAR(out.p_hat[0][1].item<double>(), b2, 1e-12);
  }
  {  // q = (1, 0): j* = the isolated seed at (20, 20) -> |N_ref| = 1 < 3 -> p^ = p~
    auto q = torch::tensor({{1.0, 0.0}}, torch::kDouble);
    auto out = retrieve_and_refine(q, k, k_pt, e.c, pr, 2.5, 3);
    EXPECT_EQ(out.j_star[0].item<int64_t>(), 3);
    EXPECT_EQ(out.ref[0].sum().item<int64_t>(), 1);
    EXPECT_TRUE(out.fallback[0].item<bool>());
    EXPECT_NEAR(out.p_hat[0][0].item<double>(), out.p_coarse[0][0].item<double>(), 1e-15);
    EXPECT_NEAR(out.p_hat[0][1].item<double>(), out.p_coarse[0][1].item<double>(), 1e-15);
  }
}

TEST(Prl, ContrastiveLoss) {
  auto s = torch::tensor({{1.0, 2.0, 0.5}, {0.0, 0.0, 0.0}}, torch::kDouble);
  auto pos = torch::tensor({{true, true, false}, {false, false, false}});
  torch::Tensor valid;
  auto l = contrastive_loss(s, pos, 0.07, &valid);
  const double z = std::exp(1 / 0.07) + std::exp(2 / 0.07) + std::exp(0.5 / 0.07);
  const double expect = -0.5 * (std::log(std::exp(1 / 0.07) / z) + std::log(std::exp(2 / 0.07) / z));
  EXPECT_NEAR(l[0].item<double>(), expect, 1e-9);
  EXPECT_TRUE(valid[0].item<bool>());
  EXPECT_FALSE(valid[1].item<bool>());  // P+ empty: term omitted
}

TEST(Prl, KeyPeWithZeroWpEqualsPlainKeys) {
  model::NetConfig cfg;
  cfg.variant = model::Variant::prl;
  torch::manual_seed(3);
  PrlHead plain(cfg, 16);
  cfg.variant = model::Variant::prl_keype;
  PrlHead keype(cfg, 16);
  {
    torch::NoGradGuard ng;
    keype->W_k->weight.copy_(plain->W_k->weight);
  }
  EXPECT_EQ(keype->W_p->weight.abs().sum().item<float>(), 0.0f);  // zero-initialised
  Proposals props;
  props.f = torch::randn({7, 16});
  props.p = torch::randn({7, 2}) * 20;
  EXPECT_TRUE(torch::allclose(plain->keys(props), keype->keys(props)));
  {
    torch::NoGradGuard ng;
    keype->W_p->weight.fill_(0.1f);
  }
  EXPECT_FALSE(torch::allclose(plain->keys(props), keype->keys(props)));
}

// Class evidence: pi_j is the w_ij-weighted mean of the tokens' class probabilities (the same
// weights as f_j), W_c starts at zero (the keys of the model without it), and W_c pi_j is
// exactly what it adds to k_j.
TEST(Prl, ClassEvidenceAggregatesLikeFeaturesAndStartsAtZero) {
  auto [head, F, c] = random_scan(7, [](model::NetConfig& cfg) {
    cfg.num_seg_classes = 5;
    cfg.class_evidence = true;
  });
  auto plain = random_scan(7, [](model::NetConfig& cfg) { cfg.num_seg_classes = 5; }).head;  // the same weights
  EXPECT_FALSE(plain->W_c) << "no class-evidence tensor without the flag";
  ASSERT_TRUE(head->W_c);
  EXPECT_EQ(head->W_c->weight.abs().sum().item<float>(), 0.0f);
  auto cls = torch::softmax(torch::randn({40, 5}), 1);
  auto props = head->proposals(F, c, {}, {}, cls);
  ASSERT_TRUE(props.cls.defined());
  EXPECT_TRUE(torch::allclose(props.cls, torch::matmul(props.w, cls)));
  EXPECT_TRUE(torch::allclose(props.cls.sum(1), torch::ones({props.cls.size(0)}), 1e-5, 1e-6)) << "still a distribution";
  EXPECT_FALSE(plain->proposals(F, c, {}, {}, cls).cls.defined()) << "ignored without the flag";
  EXPECT_TRUE(torch::allclose(head->keys(props), plain->keys(props)));
  {
    torch::NoGradGuard ng;
    head->W_c->weight.normal_();
  }
  EXPECT_TRUE(torch::allclose(head->keys(props) - plain->keys(props), torch::matmul(props.cls, head->W_c->weight.t()),
                              1e-5, 1e-5));
}

// A query that asks for class 2 retrieves the proposal whose tokens the segmentation head calls
// class 2, although every proposal has the same features: the class reaches alpha through W_c.
TEST(Prl, ClassEvidenceLetsTheQueryRetrieveByClass) {
  model::NetConfig cfg;
  cfg.variant = model::Variant::prl;
  cfg.M = 8;
  cfg.num_seg_classes = 3;
  cfg.d_attn = 3;
  cfg.class_evidence = true;
  PrlHead head(cfg, 4);
  auto F = torch::ones({6, 4});
  auto c = torch::tensor({{0.0f, 0.0f}, {0.5f, 0.0f}, {10.0f, 0.0f}, {10.5f, 0.0f}, {20.0f, 0.0f}, {20.5f, 0.0f}});
  auto cls = torch::tensor({{1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f},
                            {0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f}});
  {
    torch::NoGradGuard ng;
    head->W_c->weight.copy_(torch::eye(3) * 4.0f);  // k_j = f_j W_k + 4 pi_j
    head->W_q->weight.zero_();
    head->W_q->weight.index_put_({2, 0}, 1.0f);  // q = (0, 0, h_0)
  }
  auto props = head->proposals(F, c, {}, {}, cls);
  ASSERT_EQ(props.seeds.size(0), 3);
  auto h = torch::zeros({1, cfg.d_model});
  h.index_put_({0, 0}, 1.0f);
  auto out = head->forward(h, props, F, c);
  const auto j = out.j_star[0].item<int64_t>();
  EXPECT_NEAR(props.p[j][0].item<float>(), 10.25f, 1e-4) << "the class-2 proposal";
  EXPECT_GT(out.alpha[0][j].item<float>(), 0.5f);
}

// Objective through the differentiable path: a -> w_ij -> f_j, p_j -> s, alpha -> p~, beta -> p^.
torch::Tensor objective(const torch::Tensor& a, const torch::Tensor& F, const torch::Tensor& q, const torch::Tensor& c,
                        const torch::Tensor& Wk) {
  auto pr = aggregate_proposals(a, F, c, 4, 2.0, 2.5);
  auto out = retrieve_and_refine(q, torch::matmul(pr.f, Wk), torch::matmul(F, Wk), c, pr, 2.5, 3);
  auto pos = torch::zeros_like(out.s, torch::kBool);
  pos[0][2] = true;
  auto con = contrastive_loss(out.s, pos, 0.5);
  return out.p_hat.pow(2).sum() * 0.3 + (out.p_coarse * torch::tensor({0.7, -0.2}, torch::kDouble)).sum() + con.sum();
}

TEST(Prl, FiniteDifferenceGradient) {
  auto e = example(torch::kDouble);
  torch::manual_seed(11);
  auto F = (e.F + 0.3 * torch::randn({10, 2}, torch::kDouble)).set_requires_grad(true);
  auto a = e.a.clone().set_requires_grad(true);
  auto q = torch::tensor({{-0.8, 0.3}}, torch::kDouble).set_requires_grad(true);
  auto Wk = torch::tensor({{1.0, 0.2}, {-0.3, 0.9}}, torch::kDouble).set_requires_grad(true);
  auto L = objective(a, F, q, e.c, Wk);
  L.backward();
  const double eps = 1e-6;
  for (auto* t : {&a, &F, &q, &Wk}) {
    auto g = t->grad().clone();
    auto flat = t->detach().clone().reshape({-1});
    for (int64_t i = 0; i < flat.numel(); ++i) {
      auto plus = flat.clone(), minus = flat.clone();
      plus[i] += eps;
      minus[i] -= eps;
      auto mk = [&](const torch::Tensor& v) { return v.view(t->sizes()); };
      double lp, lm;
      {
        torch::NoGradGuard ng;
        lp = objective(t == &a ? mk(plus) : a.detach(), t == &F ? mk(plus) : F.detach(), t == &q ? mk(plus) : q.detach(),
                       e.c, t == &Wk ? mk(plus) : Wk.detach()).item<double>();
        lm = objective(t == &a ? mk(minus) : a.detach(), t == &F ? mk(minus) : F.detach(), t == &q ? mk(minus) : q.detach(),
                       e.c, t == &Wk ? mk(minus) : Wk.detach()).item<double>();
      }
      const double fd = (lp - lm) / (2 * eps);
      EXPECT_NEAR(g.reshape({-1})[i].item<double>(), fd, 1e-6 * std::max(1.0, std::fabs(fd))) << "element " << i;
    }
  }
  EXPECT_GT(a.grad().abs().sum().item<double>(), 0.0);  // L reaches g_prop's a_i through w_ij
}

}  // namespace
