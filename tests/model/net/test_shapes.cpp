// Tensor shapes through the network, the shared-prefix LM against a full causal pass, and
// determinism under a seed.
#include <gtest/gtest.h>

#include <algorithm>

#include "model/net/encoder.h"
#include "model/net/examples.h"
#include "model/net/losses.h"
#include "model/net/spatial_lm.h"
#include "model/sim/sim_world.h"
#include "synthetic.h"

namespace {

using namespace model::net;

model::NetConfig small_config(model::Variant v) {
  auto cfg = model::tiny_config();
  cfg.variant = v;
  return cfg;
}

// The foreground mass that selects tokens is the lidarseg categories of the 8 QA classes: a
// police officer and a bendy bus count, a police car, a barrier, a cone and the road do not.
TEST(Shapes, ForegroundLidarsegCategoriesAreThoseOfTheQaClasses) {
  const auto& fg = model::net::foreground_lidarseg_classes();
  const auto& names = model::lidarseg_category_names();
  auto has = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    return std::count(fg.begin(), fg.end(), it - names.begin()) == 1;
  };
  EXPECT_EQ(fg.size(), 12u);
  for (const char* n : {"vehicle.car", "vehicle.bus.bendy", "vehicle.bus.rigid", "human.pedestrian.police_officer",
                        "human.pedestrian.child", "vehicle.motorcycle", "vehicle.trailer", "vehicle.construction"})
    EXPECT_TRUE(has(n)) << n;
  for (const char* n : {"vehicle.emergency.police", "movable_object.barrier", "movable_object.trafficcone",
                        "flat.driveable_surface", "human.pedestrian.stroller", "static.vegetation"})
    EXPECT_FALSE(has(n)) << n;
}

TEST(Shapes, EncoderTokensAndPrl) {
  auto set = model::testing::make_synthetic_set(1, 1, 5);
  auto cfg = small_config(model::Variant::prl_keype);
  torch::manual_seed(1);
  model::Tokenizer tok;
  SpatialLm m(cfg, tok);
  model::VoxelHierarchy h;
  auto in = scan_to_input(set.scenes[0].points, cfg, &h);
  ASSERT_EQ(h.levels.size(), cfg.enc_channels.size());
  for (size_t s = 1; s < h.levels.size(); ++s) EXPECT_LE(h.levels[s].size(), h.levels[s - 1].size());
  auto out = m->encoder->forward(in);
  const int64_t VL = h.levels.back().size();
  EXPECT_EQ(out.F.sizes(), (std::vector<int64_t>{VL, cfg.enc_channels.back()}));
  EXPECT_EQ(out.xyz.sizes(), (std::vector<int64_t>{VL, 3}));
  EXPECT_EQ(out.seg_logits.sizes(), (std::vector<int64_t>{VL, cfg.num_seg_classes}));
  auto tokens = m->encoder->select_tokens(out, in);
  const int64_t P = tokens.c.size(0);
  EXPECT_EQ(P, std::min<int64_t>(VL, cfg.max_tokens));
  EXPECT_EQ(tokens.F.sizes(), (std::vector<int64_t>{P, cfg.enc_channels.back()}));
  auto st = m->prepare(tokens);
  EXPECT_EQ(st.prefix.sizes(), (std::vector<int64_t>{P, cfg.d_model}));
  ASSERT_EQ(static_cast<int>(st.cache.k.size()), cfg.lm_layers);
  EXPECT_EQ(st.cache.k[0].sizes(), (std::vector<int64_t>{cfg.lm_heads, P, cfg.d_model / cfg.lm_heads}));
  const int64_t Mp = st.props.seeds.size(0);
  EXPECT_GT(Mp, 0);
  EXPECT_LE(Mp, cfg.M);
  EXPECT_EQ(st.props.member.sizes(), (std::vector<int64_t>{Mp, P}));
  auto h_loc = torch::randn({3, cfg.d_model});
  auto prl = m->prl->forward(h_loc, st.props, tokens.F, tokens.c);
  EXPECT_EQ(prl.s.sizes(), (std::vector<int64_t>{3, Mp}));
  EXPECT_EQ(prl.beta.sizes(), (std::vector<int64_t>{3, P}));
  EXPECT_EQ(prl.p_hat.sizes(), (std::vector<int64_t>{3, 2}));
  EXPECT_TRUE(torch::allclose(prl.alpha.sum(1), torch::ones({3})));
}

TEST(Shapes, SharedPrefixEqualsOneCausalSequence) {
  auto cfg = small_config(model::Variant::prl);
  torch::manual_seed(2);
  model::Tokenizer tok;
  LanguageModel lm(cfg, tok);
  torch::NoGradGuard ng;
  auto prefix = torch::randn({12, cfg.d_model});
  auto ids = torch::tensor({{1L, 10L, 20L, 2L, 5L}, {1L, 11L, 30L, 40L, 2L}});  // (Q=2,T=5)
  auto cache = lm->run_prefix(prefix);
  auto shared = lm->run_text(ids, cache);  // (2,5,d)
  for (int q = 0; q < 2; ++q) {            // reference: [prefix; text q] through the causal prefix path
    auto h = torch::cat({prefix, lm->embed(ids.slice(0, q, q + 1))[0]}, 0);
    for (auto& layer : lm->layers) {
      torch::Tensor k, v;
      h = layer->forward_prefix(h, k, v);
    }
    auto ref = lm->ln_f->forward(h.slice(0, 12, 17));
    EXPECT_TRUE(torch::allclose(shared[q], ref, 1e-4, 1e-5)) << "question " << q;
  }
}

TEST(Shapes, LossIsFiniteForEveryVariant) {
  auto set = model::testing::make_synthetic_set(1, 1, 6);
  model::Tokenizer tok;
  for (auto v : {model::Variant::language_ce, model::Variant::smooth_l1, model::Variant::prl, model::Variant::prl_keype}) {
    auto cfg = small_config(v);
    torch::manual_seed(4);
    SpatialLm m(cfg, tok);
    auto in = scan_to_input(set.scenes[0].points, cfg);
    auto st = m->prepare(m->encoder->select_tokens(m->encoder->forward(in), in));
    std::vector<model::QuestionExample> ex;
    for (const auto& r : set.records) ex.push_back(model::make_example(r, &set.scenes[0], tok, v));
    std::vector<const model::QuestionExample*> qs;
    for (auto& e : ex) qs.push_back(&e);
    auto l = scan_loss(m, st, qs, tok.pad_id());
    EXPECT_TRUE(std::isfinite(l.total.item<double>())) << model::variant_name(v);
    if (v != model::Variant::language_ce) {  // language_ce: bins, no h_loc
      EXPECT_GT(l.grounded, 0);
    }
    l.total.backward();
  }
}

TEST(Shapes, LanguageCeWritesBinsAndPrlWritesLoc) {
  auto set = model::testing::make_synthetic_set(1, 1, 7);
  model::Tokenizer tok;
  const model::QaRecord* loc = nullptr;
  for (const auto& r : set.records)
    if (r.task == model::Task::localization) loc = &r;
  ASSERT_NE(loc, nullptr);
  auto e1 = model::make_example(*loc, &set.scenes[0], tok, model::Variant::prl_keype);
  auto e2 = model::make_example(*loc, &set.scenes[0], tok, model::Variant::language_ce);
  EXPECT_EQ(e1.input[e1.loc_pos], tok.loc_id());
  EXPECT_TRUE(e1.has_box);
  EXPECT_EQ(e2.loc_pos, -1);
  EXPECT_TRUE(tok.is_bin(e2.input[e2.prompt_len]));
  EXPECT_EQ(e2.target.back(), tok.eos_id());
  EXPECT_EQ(e1.input.size(), e1.target.size());
}

TEST(Determinism, SameSeedSameOutputs) {
  auto set = model::testing::make_synthetic_set(1, 1, 8);
  auto cfg = small_config(model::Variant::prl_keype);
  model::Tokenizer tok;
  auto run = [&] {
    torch::manual_seed(42);
    SpatialLm m(cfg, tok);
    auto in = scan_to_input(set.scenes[0].points, cfg);
    auto st = m->prepare(m->encoder->select_tokens(m->encoder->forward(in), in));
    auto h = m->run_questions(st, torch::tensor({{1L, 7L, 8L, 2L}}));
    return std::make_pair(st.props.seeds.clone(), h.detach().clone());
  };
  auto [s1, h1] = run();
  auto [s2, h2] = run();
  EXPECT_TRUE(torch::equal(s1, s2));
  EXPECT_TRUE(torch::equal(h1, h2));
}

}  // namespace

TEST(Shapes, PointsNearTheSensorAreDropped) {
  std::vector<model::LidarPoint> pts{{0.3f, 0.2f, -0.5f, 10, 0},   // the ego roof
                                     {0.0f, 0.0f, 0.0f, 0, 0},     // a no-return placeholder
                                     {1.5f, -0.4f, -1.0f, 10, 0},  // 1.55 m: inside
                                     {1.2f, 1.2f, -1.0f, 10, 0},   // 1.70 m: kept
                                     {10.0f, 3.0f, 0.0f, 10, 0}};
  auto h = model::build_voxel_hierarchy(pts, 0.4f, 1, 54.0f, -4.0f, 4.0f, 1.6f);
  EXPECT_EQ(h.kept_points, (std::vector<int64_t>{3, 4}));
  auto all = model::build_voxel_hierarchy(pts, 0.4f, 1, 54.0f, -4.0f, 4.0f);
  EXPECT_EQ(all.kept_points.size(), pts.size());
  EXPECT_FLOAT_EQ(model::default_config().near_range, 1.6f);
}

// height_above_ground: the third input feature is the point's height above its cell's ground
// level instead of its z, and the grid is unchanged. A scan on a road 2 m lower then gives the
// same features as on the original road.
TEST(Shapes, HeightAboveGroundMakesTheFeaturesIndependentOfTheRoadLevel) {
  std::vector<model::LidarPoint> flat, low;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) flat.push_back({5.0f + 0.1f * i, 5.0f + 0.1f * j, -1.8f, 10, 0});  // one 4 m cell of road
  for (int k = 0; k < 10; ++k) flat.push_back({6.0f, 6.0f, -1.8f + 0.15f * k, 30, 0});            // a post on it
  for (auto p : flat) low.push_back({p.x, p.y, p.z - 2.0f, p.intensity, p.ring});
  model::NetConfig cfg = model::tiny_config();
  cfg.height_above_ground = true;
  model::VoxelHierarchy hf, hl;
  model::net::scan_to_input(flat, cfg, &hf);
  model::net::scan_to_input(low, cfg, &hl);
  ASSERT_EQ(hf.point_feats.size(), hl.point_feats.size());
  for (size_t i = 0; i < hf.point_feats.size(); ++i) EXPECT_NEAR(hf.point_feats[i], hl.point_feats[i], 1e-5) << i;
  EXPECT_NEAR(hf.point_feats[2], 0.0f, 1e-5);                     // a road point: at the ground
  const size_t top = (hf.kept_points.size() - 1) * 5 + 2;          // the post's top: 1.35 m up
  EXPECT_NEAR(hf.point_feats[top], 1.35f / 4.0f, 1e-5);
  cfg.height_above_ground = false;  // the paper's input: sensor-frame z
  model::VoxelHierarchy hz;
  model::net::scan_to_input(low, cfg, &hz);
  EXPECT_NEAR(hz.point_feats[2], -3.8f / 4.0f, 1e-5);
  EXPECT_EQ(hz.levels[0].grid, hl.levels[0].grid);  // the grid is built on z either way
}

// seed_objectness: scan_to_input flags the final voxels over an object-like cluster, and the
// tokens carry those flags to the PRL head; a wall's voxels stay unflagged.
TEST(Shapes, ObjectnessFlagsReachTheTokens) {
  std::vector<model::LidarPoint> pts;
  for (int i = -40; i <= 40; ++i)
    for (int j = -40; j <= 40; ++j) pts.push_back({0.5f * i, 0.5f * j, -1.8f, 10, 0});  // the road
  auto block = [&](float x0, float x1, float y0, float y1) {
    for (float x = x0; x <= x1; x += 0.1f)
      for (float y = y0; y <= y1; y += 0.1f)
        for (float h = 0.5f; h <= 1.5f; h += 0.25f) pts.push_back({x, y, -1.8f + h, 40, 5});
  };
  block(5.0f, 9.5f, 5.0f, 6.9f);        // a car
  block(-18.0f, 18.0f, -12.0f, -11.8f);  // a 36 m wall
  model::NetConfig cfg = model::tiny_config();
  cfg.seed_objectness = true;
  torch::manual_seed(1);
  model::net::PointEncoder enc(cfg);
  auto in = model::net::scan_to_input(pts, cfg);
  ASSERT_TRUE(in.object_like.defined());
  ASSERT_EQ(in.object_like.size(0), in.neighbours.back().size(0));
  auto t = enc->select_tokens(enc->forward(in), in);
  ASSERT_TRUE(t.object_like.defined());
  int car = 0, wall = 0, flagged_elsewhere = 0;
  for (int64_t k = 0; k < t.c.size(0); ++k) {
    const float x = t.c[k][0].item<float>(), y = t.c[k][1].item<float>();
    const bool f = t.object_like[k].item<bool>();
    if (x > 5.5f && x < 9.0f && y > 5.3f && y < 6.6f) car += f;
    else if (y > -12.2f && y < -11.6f) wall += f;
    else flagged_elsewhere += f && (x < 4.0f || x > 10.5f || y < 4.0f || y > 8.0f);
  }
  EXPECT_GT(car, 0);
  EXPECT_EQ(wall, 0);
  EXPECT_EQ(flagged_elsewhere, 0);
  cfg.seed_objectness = false;
  EXPECT_FALSE(model::net::scan_to_input(pts, cfg).object_like.defined());
}

// class_evidence: the tokens carry the segmentation head's class probabilities of their own
// final voxels (rows of the softmax), and the prefix gains W_cls pi, zero at the start.
TEST(Shapes, ClassEvidenceTokensCarryTheirSegmentationProbabilities) {
  auto cfg = model::tiny_config();
  cfg.class_evidence = true;
  torch::manual_seed(2);
  model::Tokenizer tok;
  model::net::SpatialLm m(cfg, tok);
  auto set = model::testing::make_synthetic_set(1, 1, 3);
  auto in = model::net::scan_to_input(set.scenes[0].points, cfg);
  auto out = m->encoder->forward(in);
  auto t = m->encoder->select_tokens(out, in);
  ASSERT_TRUE(t.cls.defined());
  ASSERT_EQ(t.cls.size(0), t.c.size(0));
  ASSERT_EQ(t.cls.size(1), cfg.num_seg_classes);
  EXPECT_TRUE(torch::allclose(t.cls, torch::softmax(out.seg_logits.index_select(0, t.index), 1)));
  EXPECT_FALSE(t.cls.requires_grad());
  auto with = m->project(t);
  auto without = t;
  without.cls = torch::Tensor();
  EXPECT_TRUE(torch::allclose(with, m->project(without))) << "W_cls starts at zero";
  {
    torch::NoGradGuard ng;
    m->proj_cls->weight.fill_(0.5f);
  }
  EXPECT_FALSE(torch::allclose(m->project(t), m->project(without)));
  cfg.class_evidence = false;
  model::net::PointEncoder plain(cfg);
  EXPECT_FALSE(plain->select_tokens(plain->forward(in), in).cls.defined());
}
