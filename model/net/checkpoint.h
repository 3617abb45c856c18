// Checkpoint file: magic, a JSON header (kind, config, vocabulary, variant, tensor table,
// training state), raw float32 tensors, an optional optimiser blob, and an FNV-1a checksum
// over everything before it. Corrupt, truncated or mismatched files are refused by name.
#pragma once

#include <torch/torch.h>

#include <string>
#include <vector>

#include "model/net/config.h"
#include "model/net/tokenizer.h"

namespace model::net {

// What an exact resume needs besides the weights and the optimiser: where the schedule is,
// what it was trained on and with which build, and the progress log's open averaging window.
struct TrainState {
  int64_t step = 0, total_steps = 0;
  double last_loss = 0;
  std::string data_digest;            // training_data_digest() of the run ("" in older files)
  std::string build_commit;           // build_commit() of the program that wrote it
  std::vector<double> log_window;     // (sum, count) pairs of the log's running means
};

struct Checkpoint {
  std::string kind = "model";                 // "model" | "encoder"
  NetConfig config;
  std::vector<std::string> vocabulary;
  TrainState state;
  std::vector<std::pair<std::string, torch::Tensor>> tensors;  // named parameters + buffers
  std::string optimizer_blob;                 // torch::save of the optimiser ("" = none)
};

// Written through model::write_output (exclusive temp file, checked writes, rename).
void save_checkpoint(const std::string& path, const Checkpoint& ck);
// Throws std::runtime_error naming the file: missing, not a checkpoint, truncated, checksum.
Checkpoint read_checkpoint(const std::string& path);

// All named parameters and buffers of `m`.
std::vector<std::pair<std::string, torch::Tensor>> module_tensors(torch::nn::Module& m);
// Copies ck's tensors into m; throws naming the file and tensor for a missing tensor or a
// shape mismatch. With `prefix`, only tensors of m named "<prefix>..." are filled, from
// ck names without the prefix (loading an encoder checkpoint into the full model).
void load_tensors(torch::nn::Module& m, const Checkpoint& ck, const std::string& path, const std::string& prefix = "");

// Throws when the checkpoint's vocabulary differs from this build's tokenizer.
void check_vocabulary(const Checkpoint& ck, const Tokenizer& tok, const std::string& path);

}  // namespace model::net
