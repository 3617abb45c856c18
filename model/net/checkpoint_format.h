// The checkpoint container without libtorch: framing (magic, format, lengths, FNV-1a checksum)
// and the JSON header (kind, config, vocabulary, training state, tensor table). Everything in
// it is checked here, before a tensor is allocated, so that the fuzz target and the torch side
// (checkpoint.cpp) read one parser.
//   "SLLMCKPT" | u32 format | u64 n | header JSON | u64 n | float32 tensors | u64 n | optimiser | u64 checksum
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "model/net/config.h"

namespace model::net {

constexpr uint32_t kCheckpointFormat = 1;

// What an exact resume needs besides the weights and the optimiser: where the schedule is,
// what it was trained on and with which build, and the progress log's open averaging window.
struct TrainState {
  int64_t step = 0, total_steps = 0;
  double last_loss = 0;
  std::string data_digest;            // training_data_digest() of the run ("" in older files)
  std::string build_commit;           // build_commit() of the program that wrote it
  std::vector<double> log_window;     // (sum, count) pairs of the log's running means
};

struct TensorEntry {
  std::string name;
  std::vector<int64_t> shape;
  size_t offset = 0;  // float index into the tensor data
  size_t count = 0;   // floats
};

struct CheckpointLayout {
  std::string kind;
  NetConfig config;
  std::vector<std::string> vocabulary;
  TrainState state;
  std::vector<TensorEntry> tensors;
  std::string_view tensor_data;  // count * 4 bytes per entry, in table order
  std::string_view optimizer;
};

// Frames a header and its data with the magic, lengths and checksum.
std::string pack_checkpoint(const std::string& header_json, std::string_view tensor_data, std::string_view optimizer);
// Parses and checks `data` (the whole file); the views point into it. Throws
// std::runtime_error "<path>: not a usable SpatialLiDAR-LM checkpoint: <why>", naming the
// field or tensor at fault: wrong magic or format, truncation, checksum, a header field
// missing or of the wrong type, a config out of range (config_from_json), a tensor shape that
// is negative or does not fit the data, a weight that is not finite.
CheckpointLayout parse_checkpoint(std::string_view data, const std::string& path);

}  // namespace model::net
