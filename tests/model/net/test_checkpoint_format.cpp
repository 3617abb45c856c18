// The checkpoint header and config checks (torch-free): what a file with a valid checksum can
// still hold that must not reach libtorch or the network builder.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include <nlohmann/json.hpp>

#include "model/net/checkpoint_format.h"

namespace {

using nlohmann::json;
using model::net::pack_checkpoint;
using model::net::parse_checkpoint;

json header_with(const json& shape) {
  json h;
  h["kind"] = "model";
  h["config"] = json::parse(model::config_to_json(model::tiny_config()));
  h["vocabulary"] = {"a", "b"};
  h["state"] = {{"step", 3}, {"total_steps", 9}, {"last_loss", 0.5}};
  h["tensors"] = json::array({{{"name", "w"}, {"shape", shape}}});
  return h;
}

std::string floats(const std::vector<float>& v) { return std::string(reinterpret_cast<const char*>(v.data()), v.size() * 4); }

std::string refusal(const json& header, const std::vector<float>& weights) {
  try {
    parse_checkpoint(pack_checkpoint(header.dump(), floats(weights), ""), "m.ckpt");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

void expect_refused(const json& header, const std::vector<float>& weights, const std::string& needle) {
  const std::string msg = refusal(header, weights);
  EXPECT_EQ(msg.rfind("m.ckpt: ", 0), 0u) << msg;
  EXPECT_NE(msg.find(needle), std::string::npos) << msg;
}

TEST(CheckpointFormat, AValidFileParsesWithItsTable) {
  const std::vector<float> w{1, 2, 3, 4, 5, 6};
  const std::string bytes = pack_checkpoint(header_with({2, 3}).dump(), floats(w), "opt");
  const auto ck = parse_checkpoint(bytes, "m.ckpt");
  ASSERT_EQ(ck.tensors.size(), 1u);
  EXPECT_EQ(ck.tensors[0].shape, (std::vector<int64_t>{2, 3}));
  EXPECT_EQ(ck.tensors[0].count, 6u);
  EXPECT_EQ(ck.state.total_steps, 9);
  EXPECT_EQ(ck.optimizer, "opt");
}

TEST(CheckpointFormat, ShapesThatAreNegativeOverflowOrOverrunAreRefusedByName) {
  const std::vector<float> w{1, 2, 3, 4, 5, 6};
  expect_refused(header_with({-2, -3}), w, "tensor #0 'w': shape: sizes must be whole numbers >= 0");
  expect_refused(header_with({uint64_t(1) << 62, uint64_t(1) << 62}), w, "runs past the tensor data");
  expect_refused(header_with({2, 4}), w, "runs past the tensor data");
  expect_refused(header_with({2, 2}), w, "covers 4 of 6 floats");
  expect_refused(header_with({1.5, 4}), w, "whole numbers");
  expect_refused(header_with("six"), w, "shape: expected an array");
}

TEST(CheckpointFormat, NonFiniteWeightsAreRefusedNamingTheTensor) {
  std::vector<float> w{1, 2, 3, 4, 5, 6};
  w[4] = std::numeric_limits<float>::quiet_NaN();
  expect_refused(header_with({6}), w, "tensor 'w': value 4 is nan");
  w[4] = std::numeric_limits<float>::infinity();
  expect_refused(header_with({6}), w, "must be finite");
}

TEST(CheckpointFormat, ConfigIsValidatedBeforeAnythingIsBuilt) {
  const std::vector<float> w{1, 2, 3, 4, 5, 6};
  auto with = [&](const char* field, const json& v) {
    json h = header_with({6});
    h["config"][field] = v;
    return h;
  };
  expect_refused(with("lm_heads", 0), w, "config field 'lm_heads': expected 1..64, got 0");
  expect_refused(with("lm_heads", 5), w, "'d_model': expected a multiple of lm_heads");
  expect_refused(with("enc_heads", 0), w, "'enc_heads'");
  expect_refused(with("d_model", 1e30), w, "'d_model': expected a whole number");
  json big = with("d_model", 2048);
  big["config"]["lm_layers"] = 64;
  expect_refused(big, w, "at most 1e8 weights");
  expect_refused(with("tau", -1), w, "'tau'");
  expect_refused(with("M", -5), w, "'M'");
  expect_refused(with("enc_channels", json::array()), w, "'enc_channels'");
  expect_refused(with("variant", 3), w, "'variant'");
  expect_refused(with("seed_min_fg", 1.0), w, "'seed_min_fg'");  // no token could ever pass
  expect_refused(with("seed_min_fg", -0.1), w, "'seed_min_fg'");
  // A checkpoint without the field (written before the gate existed) keeps the paper's seeds.
  EXPECT_EQ(model::config_from_json("{}", "old").seed_min_fg, 0.0f);
  model::NetConfig gated = model::default_config();
  gated.seed_min_fg = 0.7f;
  EXPECT_EQ(model::config_from_json(model::config_to_json(gated), "gated").seed_min_fg, 0.7f);
  EXPECT_NO_THROW(model::config_from_json(model::config_to_json(model::default_config()), "default"));
}

TEST(CheckpointFormat, FramingDamageIsRefused) {
  const std::vector<float> w{1, 2};
  std::string bytes = pack_checkpoint(header_with({2}).dump(), floats(w), "");
  EXPECT_THROW(parse_checkpoint(bytes.substr(0, bytes.size() - 1), "m.ckpt"), std::runtime_error);
  std::string huge = bytes;
  const uint64_t n = ~uint64_t(0) - 4;  // a header length that wraps a careless bounds check
  std::memcpy(huge.data() + 12, &n, 8);
  EXPECT_THROW(parse_checkpoint(huge, "m.ckpt"), std::runtime_error);
  expect_refused(json::object(), {}, "field 'kind' missing");
  json h = header_with({2});
  h["state"]["step"] = 1e300;
  expect_refused(h, w, "state.step: expected a whole number");
}

}  // namespace
