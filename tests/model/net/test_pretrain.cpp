// Segmentation pretraining of the encoder on simulated per-point labels: with point
// augmentation the run trains on every step (the labels follow the kept points), and --init
// continues from an encoder checkpoint of the same input, refusing one of another input by name.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "model/dataset.h"
#include "model/net/checkpoint.h"
#include "model/net/config.h"
#include "model/net/trainer.h"
#include "model/sim/simulator.h"
#include "test_support/temp_dir.h"

namespace {

class Pretrain : public ::testing::Test {
 protected:
  void SetUp() override {
    model::SimOptions o;
    o.out_dir = dir_.at("sim");
    o.scenes = 1;
    o.frames = 3;
    o.seed = 17;
    o.val_fraction = 0;
    model::simulate_dataset(o);
    model::LoadOptions lo;
    lo.dataroot = o.out_dir;
    scenes_ = model::load_dataset(lo).keyframes;
    cfg_ = model::tiny_config();
  }
  model::PretrainOptions options(const std::string& name) const {
    model::PretrainOptions p;
    p.out = dir_.at(name + ".ckpt");
    p.quiet = true;
    p.threads = 1;
    p.epochs = 1;
    return p;
  }
  // Pretraining one step from `init` must be refused; returns what it said ("" when it was not).
  std::string refusal_of_init(const std::string& init) {
    auto next = options("next");
    next.init = init;
    next.max_steps = 1;
    try {
      model::pretrain_encoder(cfg_, scenes_, next);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    ADD_FAILURE() << init << " was accepted as the encoder to continue";
    return "";
  }
  test_support::TempDir dir_{"pretrain"};
  std::vector<model::Scene> scenes_;
  model::NetConfig cfg_;
};

TEST_F(Pretrain, AugmentedRunTrainsEveryScanAndInitContinuesFromItsWeights) {
  auto first = options("first");
  first.augment = model::parse_point_augment("dropout=0.3,thin=1:6");
  const auto s1 = model::pretrain_encoder(cfg_, scenes_, first);
  EXPECT_EQ(s1.steps, 3);  // no scan skipped for labels out of step with the dropped points
  EXPECT_GT(s1.first_loss, 0);

  // lr 0: AdamW leaves every parameter where --init put it.
  auto again = options("again");
  again.init = first.out;
  again.lr = 0;
  again.max_steps = 1;
  model::pretrain_encoder(cfg_, scenes_, again);
  const auto a = model::net::read_checkpoint(first.out), b = model::net::read_checkpoint(again.out);
  ASSERT_EQ(a.tensors.size(), b.tensors.size());
  int compared = 0;
  for (size_t i = 0; i < a.tensors.size(); ++i) {
    ASSERT_EQ(a.tensors[i].first, b.tensors[i].first);
    if (a.tensors[i].first.find("running_") != std::string::npos || a.tensors[i].first.find("num_batches") != std::string::npos)
      continue;  // batch-norm statistics move in a training pass, whatever the LR
    EXPECT_TRUE(a.tensors[i].second.equal(b.tensors[i].second)) << a.tensors[i].first;
    ++compared;
  }
  EXPECT_GT(compared, 4);

  // Without --init, a fresh encoder of the same seed: the first run's weights are not kept.
  auto fresh = options("fresh");
  fresh.lr = 0;
  fresh.max_steps = 1;
  model::pretrain_encoder(cfg_, scenes_, fresh);
  const auto c = model::net::read_checkpoint(fresh.out);
  bool differs = false;
  for (size_t i = 0; i < a.tensors.size(); ++i) differs |= !a.tensors[i].second.equal(c.tensors[i].second);
  EXPECT_TRUE(differs);
}

// The foreground weight is the config's, not a constant: the same fresh encoder on the same
// first scan reports another loss under another weight, and the value survives a checkpoint.
TEST_F(Pretrain, ForegroundWeightComesFromTheConfigAndIsKeptInTheCheckpoint) {
  auto run = [&](float w, const std::string& name) {
    model::NetConfig c = cfg_;
    c.seg_foreground_weight = w;
    auto o = options(name);
    o.max_steps = 1;
    o.lr = 0;
    return model::pretrain_encoder(c, scenes_, o).first_loss;
  };
  const double heavy = run(4.0f, "w4"), plain = run(1.0f, "w1");
  EXPECT_GT(std::abs(heavy - plain), 1e-4) << "the weight did not reach the loss";
  EXPECT_FLOAT_EQ(model::net::read_checkpoint(dir_.at("w1.ckpt")).config.seg_foreground_weight, 1.0f);
  model::NetConfig zero = cfg_;
  zero.seg_foreground_weight = 0;
  try {
    model::config_from_json(model::config_to_json(zero), "zero.json");
    FAIL() << "a zero foreground weight was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("seg_foreground_weight"), std::string::npos) << e.what();
  }
}

TEST_F(Pretrain, InitFromAnEncoderOfAnotherInputIsRefusedByName) {
  auto first = options("ground");
  first.max_steps = 1;
  model::NetConfig ground = cfg_;
  ground.height_above_ground = !cfg_.height_above_ground;
  model::pretrain_encoder(ground, scenes_, first);
  const std::string what = refusal_of_init(first.out);
  EXPECT_NE(what.find(first.out), std::string::npos) << what;
  EXPECT_NE(what.find("height_above_ground"), std::string::npos) << what;
}

TEST_F(Pretrain, InitFromACheckpointOfAnotherKindIsRefusedByName) {
  auto first = options("encoder");
  first.max_steps = 1;
  model::pretrain_encoder(cfg_, scenes_, first);
  auto ck = model::net::read_checkpoint(first.out);
  ck.kind = "model";
  const std::string other = dir_.at("model.ckpt");
  model::net::save_checkpoint(other, ck);
  const std::string what = refusal_of_init(other);
  EXPECT_NE(what.find(other + ": expected an encoder checkpoint, found kind 'model'"), std::string::npos) << what;
}

}  // namespace
