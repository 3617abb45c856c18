// An interrupted and resumed run is the uninterrupted run: the same loss at every step and
// the same progress log, at the same thread count. A resume on other data, with another
// total, or under another build is refused by name.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <unistd.h>

#include "model/net/checkpoint.h"
#include "model/net/encoder.h"
#include "model/net/tokenizer.h"
#include "model/net/trainer.h"
#include "synthetic.h"
#include "test_support/temp_dir.h"

namespace {

namespace fs = std::filesystem;

// The whole text of a run's log.
std::string log_text(const std::string& path) {
  std::ifstream f(path);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// The "step G/T epoch E loss ... lr X" part of each progress line (no time stamp, rate, ETA).
std::vector<std::string> progress_lines(const std::string& log_path) {
  std::ifstream f(log_path);
  std::vector<std::string> out;
  const std::regex re("(step [0-9]+/[0-9]+ epoch .* lr [^ ]+)");
  for (std::string line; std::getline(f, line);) {
    std::smatch m;
    if (std::regex_search(line, m, re)) out.push_back(m[1]);
  }
  return out;
}

class TrainResume : public ::testing::Test {
 protected:
  void SetUp() override {
    set_ = model::testing::make_synthetic_set(/*scenes=*/10, /*train=*/10, /*seed=*/5);
    cfg_ = model::tiny_config();
    cfg_.scans_per_step = 2;
  }

  model::TrainOptions options(const std::string& name) const {
    model::TrainOptions o;
    o.out = (dir_ / (name + ".ckpt")).string();
    o.quiet = true;
    o.threads = 1;
    o.max_steps = kTotal;
    o.log_every = 2;     // an odd stop step leaves the log's averaging window half full
    o.save_every = 1000;
    return o;
  }
  model::TrainSummary train(const model::TrainOptions& o) {
    model::TrainData data{set_.scenes, set_.records};
    return model::train_model(cfg_, data, o);
  }

  static constexpr int64_t kTotal = 9;
  static constexpr int kScans = 10;  // the synthetic set's scans: stop_requested is polled once for each
  test_support::TempDir tmp_{"net_resume"};
  const fs::path& dir_ = tmp_.path();
  model::testing::SyntheticSet set_;
  model::NetConfig cfg_;
};

TEST_F(TrainResume, InterruptedThenResumedEqualsUninterrupted) {
  const auto whole = train(options("whole"));
  ASSERT_EQ(whole.steps, kTotal);
  ASSERT_FALSE(whole.interrupted);

  auto first = options("parts");
  int polls = 0;
  first.stop_requested = [&] { return ++polls == kScans + 5; };  // once per scan read, then per step
  const auto a = train(first);
  ASSERT_TRUE(a.interrupted);
  ASSERT_EQ(a.steps, 5);
  EXPECT_EQ(model::net::read_checkpoint(first.out).state.step, 5);

  auto second = options("parts");  // same out and log: the run continues in place
  second.resume = second.out;
  const auto b = train(second);
  EXPECT_FALSE(b.interrupted);
  ASSERT_EQ(b.steps, kTotal);

  std::vector<double> joined = a.loss_per_step;
  joined.insert(joined.end(), b.loss_per_step.begin(), b.loss_per_step.end());
  ASSERT_EQ(joined.size(), whole.loss_per_step.size());
  for (size_t i = 0; i < joined.size(); ++i) EXPECT_EQ(joined[i], whole.loss_per_step[i]) << "step " << i + 1;

  const auto log_whole = progress_lines(options("whole").out + ".log");
  const auto log_parts = progress_lines(first.out + ".log");
  EXPECT_EQ(log_whole.size(), 5u);  // steps 2, 4, 6, 8 and the last
  EXPECT_EQ(log_parts, log_whole);
  EXPECT_EQ(a.data_digest, whole.data_digest);
}

TEST_F(TrainResume, RefusesAnotherTotalOtherDataAndAnotherBuild) {
  auto first = options("run");
  int polls = 0;
  first.stop_requested = [&] { return ++polls == kScans + 3; };
  ASSERT_TRUE(train(first).interrupted);

  auto other_total = options("run");
  other_total.resume = other_total.out;
  other_total.out = (dir_ / "other_total.ckpt").string();
  other_total.max_steps = kTotal - 2;  // the remainder instead of the total
  try {
    train(other_total);
    FAIL() << "a resume with another total was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("scheduled for 9 steps"), std::string::npos) << e.what();
  }

  auto other_data = options("run");
  other_data.resume = other_data.out;
  other_data.out = (dir_ / "other_data.ckpt").string();
  set_.records.pop_back();
  try {
    train(other_data);
    FAIL() << "a resume on other data was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("digest"), std::string::npos) << e.what();
  }
  set_ = model::testing::make_synthetic_set(10, 10, 5);

  auto ck = model::net::read_checkpoint(first.out);
  ck.state.build_commit = "0000000000000000000000000000000000000000";
  const std::string foreign = (dir_ / "foreign.ckpt").string();
  model::net::save_checkpoint(foreign, ck);
  auto other_build = options("run");
  other_build.resume = foreign;
  other_build.out = (dir_ / "other_build.ckpt").string();
  try {
    train(other_build);
    FAIL() << "a resume under another build was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--allow-other-build"), std::string::npos) << e.what();
  }
  other_build.allow_other_build = true;
  EXPECT_EQ(train(other_build).steps, kTotal);
}

// A scan that cannot be read at training time (here: truncated on disk) skips its keyframe with
// a message naming the file; the run trains on the others instead of ending.
TEST_F(TrainResume, UnreadableScanSkipsItsKeyframe) {
  model::Scene& damaged = set_.scenes[3];
  const std::string path = (dir_ / "damaged.pcd.bin").string();
  std::ofstream(path, std::ios::binary) << "0123456789";  // 10 bytes: not a whole 20-byte point
  damaged.points.clear();
  damaged.scan_path = path;
  int questions_of_damaged = 0;
  for (const auto& r : set_.records) questions_of_damaged += r.sample_token == damaged.sample_token;
  ASSERT_GT(questions_of_damaged, 0);

  auto o = options("skip");
  o.max_steps = 2;
  const auto sum = train(o);
  EXPECT_EQ(sum.steps, 2);
  EXPECT_EQ(sum.scans, 9) << "the other 9 scans train";
  const std::string text = log_text(o.out + ".log");
  EXPECT_NE(text.find(path), std::string::npos) << text;
  EXPECT_NE(text.find("keyframe skipped (" + std::to_string(questions_of_damaged) + " training questions)"),
            std::string::npos) << text;
}

// --init: a prl_keype_offset run starts from a prl_keype model: every tensor the model had is
// loaded, the offset head (which it lacks) starts at zero output, and the log names it. A
// model of another size is refused.
TEST_F(TrainResume, InitStartsANewVariantFromAnotherVariantsModel) {
  const auto base = options("base");
  train(base);
  const auto from = model::net::read_checkpoint(base.out);

  auto init = options("offset");
  init.init = base.out;
  init.max_steps = 0;
  const model::NetConfig paper_cfg = cfg_;
  cfg_.variant = model::Variant::prl_keype_offset;
  cfg_.epochs = 0;  // no step: the saved weights are the initial ones
  train(init);
  const auto got = model::net::read_checkpoint(init.out);
  std::map<std::string, torch::Tensor> by_name(got.tensors.begin(), got.tensors.end());
  for (const auto& [name, t] : from.tensors) {
    ASSERT_TRUE(by_name.count(name)) << name;
    EXPECT_TRUE(torch::equal(by_name[name], t)) << name;
  }
  ASSERT_TRUE(by_name.count("prl.off2.weight"));
  EXPECT_EQ(by_name["prl.off2.weight"].abs().sum().item<float>(), 0.0f);
  EXPECT_EQ(got.tensors.size(), from.tensors.size() + 4);  // off1, off2: weight and bias
  const std::string text = log_text(init.out + ".log");
  EXPECT_NE(text.find("new tensors: prl.off1.weight"), std::string::npos) << text;

  // The other way round, the offset model holds every tensor a prl_keype needs.
  cfg_ = paper_cfg;
  auto back = options("back");
  back.init = init.out;
  back.max_steps = 0;
  cfg_.epochs = 0;
  EXPECT_NO_THROW(train(back));
  // A model of another size is refused, naming the file and the tensor.
  cfg_ = paper_cfg;
  cfg_.d_attn = paper_cfg.d_attn * 2;
  auto bad = options("bad");
  bad.init = base.out;
  try {
    train(bad);
    ADD_FAILURE() << "a run initialised from a model of another size";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(base.out), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("shape"), std::string::npos) << e.what();
  }
}

// --init with --encoder: the initial model's encoder is replaced by the encoder checkpoint's
// tensors, and everything else (projector, LM, heads) is the initial model's.
TEST_F(TrainResume, InitWithAnEncoderReplacesOnlyTheEncoder) {
  const auto base = options("base");
  train(base);
  const auto from = model::net::read_checkpoint(base.out);

  model::NetConfig other = cfg_;
  other.seed = cfg_.seed + 17;  // an encoder with other weights
  torch::manual_seed(other.seed);
  model::net::PointEncoder enc(other);
  model::net::Checkpoint ek;
  ek.kind = "encoder";
  ek.config = other;
  ek.vocabulary = model::Tokenizer().words();
  ek.tensors = model::net::module_tensors(*enc);
  const std::string enc_path = (dir_ / "other_encoder.ckpt").string();
  model::net::save_checkpoint(enc_path, ek);

  auto init = options("replaced");
  init.init = base.out;
  init.encoder_checkpoint = enc_path;
  init.max_steps = 0;
  cfg_.epochs = 0;  // no step: the saved weights are the initial ones
  train(init);
  const auto got = model::net::read_checkpoint(init.out);
  std::map<std::string, torch::Tensor> by_name(got.tensors.begin(), got.tensors.end());
  int replaced = 0, kept = 0;
  for (const auto& [name, t] : ek.tensors) {
    ASSERT_TRUE(by_name.count("encoder." + name)) << name;
    EXPECT_TRUE(torch::equal(by_name["encoder." + name], t)) << name;
    ++replaced;
  }
  bool some_encoder_tensor_differs = false;
  for (const auto& [name, t] : from.tensors) {
    ASSERT_TRUE(by_name.count(name)) << name;
    if (name.rfind("encoder.", 0) == 0) {
      some_encoder_tensor_differs |= !torch::equal(by_name[name], t);
    } else {
      EXPECT_TRUE(torch::equal(by_name[name], t)) << name;
      ++kept;
    }
  }
  EXPECT_TRUE(some_encoder_tensor_differs);
  EXPECT_GT(replaced, 0);
  EXPECT_GT(kept, 0);
  const std::string text = log_text(init.out + ".log");
  EXPECT_NE(text.find("replacing the initial model's"), std::string::npos) << text;
}

// An encoder (or an initial model that keeps its own) trained on another height input is
// refused by name: every shape is the same, but its tokens would be wrong.
TEST_F(TrainResume, RefusesAnEncoderTrainedOnAnotherHeightInput) {
  const auto base = options("base");
  train(base);
  auto init = options("other_input");
  init.init = base.out;
  init.max_steps = 0;
  cfg_.height_above_ground = !cfg_.height_above_ground;
  cfg_.epochs = 0;
  try {
    train(init);
    ADD_FAILURE() << "an initial model with another height input was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(base.out), std::string::npos) << e.what();
    const std::string trained = cfg_.height_above_ground ? "false" : "true";  // the base run's value
    EXPECT_NE(std::string(e.what()).find("height_above_ground = " + trained), std::string::npos) << e.what();
  }
}

// A stop asked for while the scans are read (the frozen encoder's token cache can take
// minutes) ends the run at once: no step, nothing saved.
TEST_F(TrainResume, StopWhileReadingTheScansSavesNothing) {
  auto o = options("stopped_early");
  int asked = 0;
  o.stop_requested = [&] { return ++asked > 3; };  // during the fourth scan of ten
  const auto sum = train(o);
  EXPECT_TRUE(sum.stopped_before_first_step);
  EXPECT_TRUE(sum.interrupted);
  EXPECT_EQ(sum.steps, 0);
  EXPECT_EQ(asked, 4);
  EXPECT_FALSE(fs::exists(o.out));
  const std::string text = log_text(o.out + ".log");
  EXPECT_NE(text.find("stopped while reading the scans (3 of"), std::string::npos) << text;
}

}  // namespace
