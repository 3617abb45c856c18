// Checkpoint file: magic, a JSON header (kind, config, vocabulary, variant, tensor table,
// training state), raw float32 tensors, an optional optimiser blob, and an FNV-1a checksum
// over everything before it. Corrupt, truncated or mismatched files are refused by name.
#pragma once

#include <torch/torch.h>

#include <string>
#include <vector>

#include "model/net/checkpoint_format.h"
#include "model/net/config.h"
#include "model/net/tokenizer.h"

namespace model::net {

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
// `missing` null: a tensor of `m` absent from `ck` is refused. Non-null: it keeps its value and
// its name is appended (initialising a new variant from another's checkpoint).
void load_tensors(torch::nn::Module& m, const Checkpoint& ck, const std::string& path, const std::string& prefix = "",
                  std::vector<std::string>* missing = nullptr);

// Throws when the checkpoint's vocabulary differs from this build's tokenizer.
void check_vocabulary(const Checkpoint& ck, const Tokenizer& tok, const std::string& path);

// An encoder trained on one input (grid, range, height feature) gives wrong tokens on another,
// with every tensor shape the same: throws naming `path` and the first field where the config
// `enc` that trained the encoder differs from the config `cfg` that is to use it.
void check_same_encoder_input(const NetConfig& enc, const NetConfig& cfg, const std::string& path);

// read_checkpoint of a pretrained encoder that `cfg` may use: throws naming `path` when it is
// another kind of checkpoint or was trained on another input (check_same_encoder_input).
Checkpoint read_encoder_checkpoint(const std::string& path, const NetConfig& cfg);

}  // namespace model::net
