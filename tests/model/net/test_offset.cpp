// prl_keype_offset: the learned offset starts at zero (the variant begins as prl_keype), stays
// within its bound for any weights, is added to the paper's p^ rather than replacing it, and
// lets p^ reach a target behind the only face that has points.
#include <gtest/gtest.h>

#include <cmath>

#include "model/net/prl.h"

namespace {

using namespace model::net;

constexpr int kC = 16;

model::NetConfig head_config(model::Variant v) {
  model::NetConfig cfg;
  cfg.variant = v;
  cfg.d_model = 32;
  cfg.d_attn = 16;
  cfg.M = 4;
  return cfg;
}

// Copies every parameter `from` shares with `to` by name (the offset head has two more).
void copy_shared(PrlHead& to, PrlHead& from) {
  torch::NoGradGuard ng;
  auto src = from->named_parameters();
  for (auto& kv : to->named_parameters())
    if (const auto* p = src.find(kv.key())) kv.value().copy_(*p);
}

// A face of a car seen from the sensor: 24 tokens on x in [9.9, 10.1], y in [-1, 1] and
// nothing else, so that every proposal lies on the face and only the refinement is tested;
// F_i random but fixed.
struct Scan {
  torch::Tensor c, F;
};
Scan face_scan() {
  torch::manual_seed(5);
  Scan s;
  s.c = torch::stack({9.9 + 0.2 * torch::rand({24}), -1 + 2 * torch::rand({24})}, 1).to(torch::kFloat);
  s.F = torch::randn({24, kC});
  return s;
}

TEST(Offset, StartsAtZeroSoTheVariantBeginsAsPrlKeype) {
  torch::manual_seed(1);
  PrlHead keype(head_config(model::Variant::prl_keype), kC);
  PrlHead off(head_config(model::Variant::prl_keype_offset), kC);
  copy_shared(off, keype);
  ASSERT_TRUE(off->off1 && off->off2);
  EXPECT_FALSE(keype->off1);  // the paper's variants hold none of the offset's tensors
  auto s = face_scan();
  auto props = keype->proposals(s.F, s.c);
  auto h = torch::randn({5, 32});
  auto a = keype->forward(h, props, s.F, s.c);
  auto b = off->forward(h, props, s.F, s.c);
  EXPECT_FALSE(a.offset.defined());
  ASSERT_TRUE(b.offset.defined());
  EXPECT_EQ(b.offset.abs().max().item<float>(), 0.0f);
  EXPECT_TRUE(torch::equal(a.p_hat, b.p_hat));
}

TEST(Offset, StaysWithinItsBoundAndIsAddedToThePapersCoordinate) {
  for (float bound : {0.5f, 3.0f}) {
    auto cfg = head_config(model::Variant::prl_keype_offset);
    cfg.offset_bound = bound;
    torch::manual_seed(2);
    PrlHead off(cfg, kC);
    PrlHead keype(head_config(model::Variant::prl_keype), kC);
    copy_shared(keype, off);
    {
      torch::NoGradGuard ng;  // weights far beyond anything training would reach
      off->off1->weight.normal_(0, 50);
      off->off2->weight.normal_(0, 50);
      off->off2->bias.fill_(1e3);
    }
    auto s = face_scan();
    auto props = off->proposals(s.F, s.c);
    auto h = torch::randn({64, 32}) * 100;
    auto o = off->forward(h, props, s.F, s.c);
    auto k = keype->forward(h, props, s.F, s.c);
    EXPECT_LE(o.offset.abs().max().item<float>(), bound) << "bound " << bound;
    EXPECT_GT(o.offset.abs().max().item<float>(), 0.9f * bound);  // the weights do push it
    EXPECT_TRUE(torch::allclose(o.p_hat - o.offset, k.p_hat, 1e-5, 1e-5));
    EXPECT_TRUE(torch::equal(o.j_star, k.j_star));
  }
}

// Smooth-L1 training of each head on one question whose target lies 1.2 m behind the face:
// the convex combination of prl_keype cannot get closer than the face; the offset can.
double trained_error(model::Variant v) {
  torch::manual_seed(3);
  PrlHead head(head_config(v), kC);
  auto s = face_scan();
  auto h = torch::randn({1, 32});
  auto target = torch::tensor({{11.3f, 0.0f}});
  torch::optim::Adam opt(head->parameters(), torch::optim::AdamOptions(1e-2));
  for (int step = 0; step < 300; ++step) {
    opt.zero_grad();
    auto props = head->proposals(s.F, s.c);
    auto out = head->forward(h, props, s.F, s.c);
    torch::nn::functional::smooth_l1_loss(out.p_hat, target).backward();
    opt.step();
  }
  torch::NoGradGuard ng;
  auto out = head->forward(h, head->proposals(s.F, s.c), s.F, s.c);
  return (out.p_hat - target).norm().item<double>();
}

TEST(Offset, LeavesTheHullOfTheSeenFace) {
  const double hull = trained_error(model::Variant::prl_keype);
  const double offset = trained_error(model::Variant::prl_keype_offset);
  EXPECT_GT(hull, 1.1);  // the face ends at x = 10.1: p^ stays inside the points' hull
  EXPECT_LT(offset, 0.3) << "prl_keype reached " << hull << " m";
}

}  // namespace
