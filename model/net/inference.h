// The torch-free face of SpatialLiDAR-LM: load a checkpoint, encode a scan once, answer
// any number of questions on it, each answer with its trace (docs/traces.md).
// The studio and `render --checkpoint` use only this header; libtorch stays in the .cpp.
#pragma once

#include <memory>
#include <string>

#include "model/net/config.h"
#include "model/net/tokenizer.h"
#include "model/scene.h"
#include "model/trace.h"

namespace model {

// The shipped checkpoint: $SL_CHECKPOINT when set, else <SL_SOURCE_DIR or the source tree
// this was built from>/assets/model/spatiallidar_lm.ckpt.
std::string default_checkpoint_path();

class InferenceSession {
 public:
  // Throws std::runtime_error naming the file and what is wrong for a missing, corrupt
  // (checksum), truncated or mismatched (vocabulary / config / tensor shapes) checkpoint.
  static InferenceSession load(const std::string& checkpoint_path);

  InferenceSession(InferenceSession&&) noexcept;
  InferenceSession& operator=(InferenceSession&&) noexcept;
  ~InferenceSession();

  // Runs the point encoder on scene.points (must be loaded) and keeps the point tokens.
  // Cached: a second call with the same sample_token (and point count) does nothing.
  void encode(const Scene& scene_with_points);
  bool has_scene() const;
  const std::string& encoded_sample_token() const;

  // Answers one question about the encoded scan (greedy decoding; PRL where `<loc>` is
  // emitted). Throws UnknownWordsError naming the words outside the vocabulary, and
  // std::logic_error when no scan has been encoded. The trace's encoder_ms is the time
  // of the last encode() that did real work.
  Trace answer(const std::string& question, const std::string& qa_id = "");

  // Overrides the checkpoint's foreground seed gate (NetConfig::seed_min_fg; 0 = the paper's
  // seeds), e.g. to measure the gate on a model trained without it. Throws std::invalid_argument
  // outside [0, 1); the next encode() recomputes the proposals.
  void set_seed_min_fg(float p);
  // Overrides the checkpoint's objectness seed gate (NetConfig::seed_objectness); the next
  // encode() recomputes the tokens' clusters and the proposals.
  void set_seed_objectness(bool on);

  const NetConfig& config() const;
  const Tokenizer& tokenizer() const;
  Variant variant() const;
  const std::string& checkpoint_path() const;
  std::string model_name() const;  // file name of the checkpoint, written to Trace::model

  struct Impl;

 private:
  explicit InferenceSession(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace model
