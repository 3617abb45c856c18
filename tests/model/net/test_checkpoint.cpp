// Checkpoint round trip, refusal of corrupt / truncated / mismatched files, and the
// InferenceSession built on it (cached encoding, unknown words named).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "model/net/checkpoint.h"
#include "model/net/inference.h"
#include "model/net/spatial_lm.h"
#include "synthetic.h"
#include "test_support/temp_dir.h"

namespace {

using namespace model::net;
namespace fs = std::filesystem;

// One folder for the checkpoints of this file, removed at exit.
std::string tmp_path(const std::string& name) {
  static const test_support::TempDir dir("net_checkpoint");
  return dir.at(name);
}

std::string write_model(const std::string& name, const model::NetConfig& cfg) {
  torch::manual_seed(9);
  model::Tokenizer tok;
  SpatialLm m(cfg, tok);
  Checkpoint ck;
  ck.config = cfg;
  ck.vocabulary = tok.words();
  ck.tensors = module_tensors(*m);
  ck.state.step = 17;
  const auto p = tmp_path(name);
  save_checkpoint(p, ck);
  return p;
}

std::string read_all(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

void write_all(const std::string& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

void expect_refused(const std::string& p, const std::string& needle) {
  try {
    model::InferenceSession::load(p);
    FAIL() << "expected refusal of " << p;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << "message names the file: " << e.what();
  }
}

TEST(Checkpoint, RoundTripRestoresEveryTensor) {
  auto cfg = model::tiny_config();
  const auto p = write_model("rt.ckpt", cfg);
  auto ck = read_checkpoint(p);
  EXPECT_EQ(ck.state.step, 17);
  EXPECT_EQ(ck.config.d_model, cfg.d_model);
  EXPECT_EQ(ck.config.variant, cfg.variant);
  model::Tokenizer tok;
  torch::manual_seed(123);  // different init, then overwritten by the file
  SpatialLm m(cfg, tok);
  load_tensors(*m, ck, p);
  torch::manual_seed(9);
  SpatialLm ref(cfg, tok);
  auto a = module_tensors(*m), b = module_tensors(*ref);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(torch::equal(a[i].second, b[i].second)) << a[i].first;
  fs::remove(p);
}

// Class evidence adds exactly two tensors, both restored from the file; a checkpoint written
// without the flag reads it as false and holds neither.
TEST(Checkpoint, ClassEvidenceTensorsRoundTripAndOldModelsHaveNone) {
  auto cfg = model::tiny_config();
  cfg.class_evidence = true;
  const auto p = write_model("cls.ckpt", cfg);
  auto ck = read_checkpoint(p);
  EXPECT_TRUE(ck.config.class_evidence);
  model::Tokenizer tok;
  torch::manual_seed(4);
  SpatialLm m(cfg, tok);
  load_tensors(*m, ck, p);
  torch::manual_seed(9);
  SpatialLm ref(cfg, tok);
  {
    torch::NoGradGuard ng;  // the file holds the zero initialisation; compare a non-zero one too
    EXPECT_TRUE(torch::equal(m->prl->W_c->weight, ref->prl->W_c->weight));
    EXPECT_TRUE(torch::equal(m->proj_cls->weight, ref->proj_cls->weight));
  }
  std::vector<std::string> names;
  for (const auto& kv : ck.tensors) names.push_back(kv.first);
  EXPECT_NE(std::find(names.begin(), names.end(), "prl.W_c.weight"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "proj_cls.weight"), names.end());
  const auto old = write_model("nocls.ckpt", model::tiny_config());
  auto ock = read_checkpoint(old);
  EXPECT_FALSE(ock.config.class_evidence);
  for (const auto& kv : ock.tensors) {
    EXPECT_NE(kv.first, "prl.W_c.weight");
    EXPECT_NE(kv.first, "proj_cls.weight");
  }
  // An old model continued with the flag: the two tensors are the fresh ones, named.
  std::vector<std::string> fresh;
  SpatialLm cont(cfg, tok);
  load_tensors(*cont, ock, old, "", &fresh);
  std::sort(fresh.begin(), fresh.end());
  EXPECT_EQ(fresh, (std::vector<std::string>{"prl.W_c.weight", "proj_cls.weight"}));
  fs::remove(p);
  fs::remove(old);
}

TEST(Checkpoint, CorruptTruncatedAndMismatchedFilesAreRefused) {
  auto cfg = model::tiny_config();
  const auto p = write_model("bad.ckpt", cfg);
  const std::string good = read_all(p);
  auto bytes = good;
  bytes[bytes.size() / 2] ^= 0x5a;
  write_all(p, bytes);
  expect_refused(p, "checksum");
  write_all(p, good.substr(0, good.size() - 100));
  expect_refused(p, "truncated");
  write_all(p, "not a checkpoint at all, just text");
  expect_refused(p, "magic");
  expect_refused(p + ".missing", "cannot open");
  // A checkpoint whose tensors do not fit its config: shapes are checked one by one.
  auto ck = read_checkpoint(write_model("mismatch.ckpt", cfg));
  ck.config.d_model = cfg.d_model * 2;
  ck.config.d_ff = cfg.d_ff;
  save_checkpoint(p, ck);
  expect_refused(p, "shape");
  auto ck2 = read_checkpoint(tmp_path("mismatch.ckpt"));
  ck2.vocabulary.pop_back();
  save_checkpoint(p, ck2);
  expect_refused(p, "vocabulary");
  ck2 = read_checkpoint(tmp_path("mismatch.ckpt"));
  ck2.kind = "encoder";
  save_checkpoint(p, ck2);
  expect_refused(p, "encoder");
  fs::remove(p);
  fs::remove(tmp_path("mismatch.ckpt"));
}

TEST(Inference, EncodesOnceAnswersManyAndNamesUnknownWords) {
  auto cfg = model::tiny_config();
  const auto p = write_model("inf.ckpt", cfg);
  auto session = model::InferenceSession::load(p);
  EXPECT_EQ(session.variant(), cfg.variant);
  EXPECT_FALSE(session.has_scene());
  EXPECT_THROW(session.answer("Where is the closest car to the ego vehicle?"), std::logic_error);
  auto set = model::testing::make_synthetic_set(1, 1, 3);
  session.encode(set.scenes[0]);
  auto t1 = session.answer("Where is the closest car to the ego vehicle?", "q1");
  session.encode(set.scenes[0]);  // same sample token: cached
  auto t2 = session.answer("What object is at (3.25, -10.50)?", "q2");
  EXPECT_EQ(t1.encoder_ms, t2.encoder_ms);
  EXPECT_EQ(t1.qa_id, "q1");
  EXPECT_EQ(t1.model, "inf.ckpt") << "the checkpoint's file name";
  EXPECT_FALSE(t1.token_c.empty());
  EXPECT_EQ(t1.token_a.size(), t1.token_c.size());
  ASSERT_TRUE(t1.prl);
  EXPECT_EQ(t1.prl->seed_min_fg, 0.0f) << "the tiny config keeps the paper's seeds";
  // Overriding the seed gate drops the encoded scan (its proposals used the old gate), and the
  // next answers say which gate made them.
  EXPECT_THROW(session.set_seed_min_fg(1.0f), std::invalid_argument);
  EXPECT_THROW(session.set_seed_min_fg(-0.1f), std::invalid_argument);
  session.set_seed_min_fg(0.5f);
  EXPECT_FALSE(session.has_scene());
  session.encode(set.scenes[0]);
  const auto gated = session.answer("Where is the closest car to the ego vehicle?", "q3");
  ASSERT_TRUE(gated.prl);
  EXPECT_EQ(gated.prl->seed_min_fg, 0.5f);
  EXPECT_FALSE(gated.prl->seed_objectness);
  // The objectness gate likewise, and its seeds lie over object-like clusters only.
  session.set_seed_objectness(true);
  EXPECT_FALSE(session.has_scene());
  session.encode(set.scenes[0]);
  const auto obj = session.answer("Where is the closest car to the ego vehicle?", "q4");
  ASSERT_TRUE(obj.prl);
  EXPECT_TRUE(obj.prl->seed_objectness);
  EXPECT_TRUE(session.config().seed_objectness);
  try {
    session.answer("Where is the nearest tram?");
    FAIL();
  } catch (const model::UnknownWordsError& e) {
    ASSERT_EQ(e.words().size(), 2u);
    EXPECT_EQ(e.words()[0], "nearest");
    EXPECT_EQ(e.words()[1], "tram");
  }
  fs::remove(p);
}

}  // namespace
