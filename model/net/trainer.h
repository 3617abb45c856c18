// Training SpatialLiDAR-LM: questions grouped by scan (one shared prefix per scan), AdamW
// (0.9, 0.95), weight decay, cosine schedule with warm-up, LR groups encoder / rest,
// progress and a log file, periodic checkpoints, resume. Torch-free interface.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "model/net/augment.h"
#include "model/net/config.h"
#include "model/qa_record.h"
#include "model/scene.h"

namespace model {

struct TrainOptions {
  std::string out;                  // checkpoint written here (periodically and at the end)
  std::string export_path;          // "" or a weights-only copy written at the end (to ship)
  std::string log_path;             // "" -> out + ".log"
  std::string resume;               // checkpoint to resume from ("" = start fresh)
  std::string encoder_checkpoint;   // pretrained encoder (spatiallidar pretrain-encoder)
  // A trained model to start from ("" = none): every tensor it holds, whatever its variant;
  // tensors it lacks (the offset head of prl_keype_offset) keep their initialisation. The
  // schedule and the optimiser start fresh. Not with encoder_checkpoint.
  std::string init;
  std::string split = "train";      // records of this split are trained on ("all" = every record)
  int threads = 2;
  int save_every = 100;             // steps between checkpoints
  int log_every = 10;               // steps between progress lines
  double time_budget_s = 0;         // > 0: stop, save and return once exceeded
  int64_t max_steps = 0;            // > 0: cap on optimiser steps
  bool quiet = false;               // no progress on stdout (the log file is still written)
  // Resuming under another build than the one that wrote the checkpoint is refused unless set:
  // the losses of a resumed run equal an uninterrupted one only for the same program.
  bool allow_other_build = false;
  // Asked after every optimiser step; true saves the checkpoint and returns (SIGINT, tests).
  std::function<bool()> stop_requested;
  PointAugment augment;             // points only, per step (model/net/augment.h); off by default
};

struct TrainData {
  std::vector<Scene> scenes;        // keyframes; points are loaded on demand when empty
  std::vector<QaRecord> records;
};

struct TrainSummary {
  int64_t steps = 0, total_steps = 0;
  int scans = 0, questions = 0;
  double seconds = 0;
  std::vector<double> loss_per_step;  // mean loss of each optimiser step this run
  bool interrupted = false;           // stopped by stop_requested or the time budget
  bool stopped_before_first_step = false;  // ... while reading the scans: nothing was saved
  std::string data_digest;            // what the run trained on (see train_model)
};

TrainSummary train_model(const NetConfig& cfg, TrainData& data, const TrainOptions& opt);

struct PretrainOptions {
  std::string out;                  // encoder checkpoint
  std::string log_path;             // "" -> out + ".log"
  int threads = 2;
  int epochs = 2;
  float lr = 1e-3f;
  int64_t max_steps = 0;
  double time_budget_s = 0;
  bool turn = false;                // each step's scan turned by a random yaw and mirrored half
                                    // the time (turn_points in augment.h); labels stay aligned
  PointAugment augment;             // each step's scan augmented (training_points); the labels
                                    // of the dropped points are dropped with them
  std::string init;                 // an encoder checkpoint to continue from ("" = fresh weights)
  bool quiet = false;
};

struct PretrainSummary {
  int64_t steps = 0;
  double seconds = 0, first_loss = 0, last_loss = 0, last_accuracy = 0;
};

// Segmentation pretraining of the point encoder on the scenes' per-point lidarseg labels
// (Scene::lidarseg_path); scenes without labels are skipped (counted in the log).
PretrainSummary pretrain_encoder(const NetConfig& cfg, std::vector<Scene>& scenes, const PretrainOptions& opt);

}  // namespace model
