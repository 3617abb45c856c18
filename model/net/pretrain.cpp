// Segmentation pretraining of the PTv3-style encoder on the simulator's per-point labels:
// the counterpart of the paper's nuScenes-segmentation-initialised PTv3.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "model/dataset.h"
#include "model/net/augment.h"
#include "model/net/checkpoint.h"
#include "model/net/spatial_lm.h"
#include "model/net/train_util.h"
#include "model/net/trainer.h"

namespace model {

using namespace model::net;

PretrainSummary pretrain_encoder(const NetConfig& cfg, std::vector<Scene>& scenes, const PretrainOptions& opt) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  torch::set_num_threads(opt.threads);
  torch::manual_seed(cfg.seed);
  Logger log(opt.log_path.empty() ? opt.out + ".log" : opt.log_path, opt.quiet);
  PointEncoder enc(cfg);
  if (!opt.init.empty()) {  // continue an encoder pretraining (e.g. with augmentation)
    load_tensors(*enc, read_encoder_checkpoint(opt.init, cfg), opt.init);
    log.line("encoder initialised from " + opt.init);
  }
  std::vector<Scene*> usable;
  for (auto& s : scenes)
    if (!s.lidarseg_path.empty()) usable.push_back(&s);
  log.line("pretraining the encoder on " + std::to_string(usable.size()) + " labelled scans (" +
           std::to_string(scenes.size() - usable.size()) + " without per-point labels skipped)" +
           (opt.turn ? "; each scan turned by a random yaw and mirrored half the time" : "") +
           (opt.augment.enabled ? "; each scan's points augmented, their labels following the kept points" : ""));
  if (usable.empty()) throw std::runtime_error("no keyframe has per-point labels (lidarseg); run `spatiallidar sim` data");

  torch::optim::AdamW optim(enc->parameters(), torch::optim::AdamWOptions(opt.lr)
                                                    .betas({cfg.adam_beta1, cfg.adam_beta2})
                                                    .weight_decay(cfg.weight_decay));
  int64_t total = static_cast<int64_t>(usable.size()) * opt.epochs;
  if (opt.max_steps > 0) total = std::min(total, opt.max_steps);
  const int64_t warmup = std::max<int64_t>(1, static_cast<int64_t>(std::ceil(cfg.warmup_ratio * total)));
  PretrainSummary sum;
  RunningMean m_loss, m_acc, m_fg;
  std::mt19937_64 rng(cfg.seed);
  std::vector<size_t> order(usable.size());
  int64_t step = 0;
  const auto tl = clock::now();
  // Foreground classes are rare in a scan; weight them up so the selection score learns them.
  auto weight = torch::ones({cfg.num_seg_classes});
  for (auto c : foreground_lidarseg_classes())
    if (c < cfg.num_seg_classes) weight[c] = cfg.seg_foreground_weight;
  const auto fg_idx = torch::tensor(foreground_lidarseg_classes(), torch::kLong);  // for the foreground IoU
  enc->train();
  for (int ep = 0; ep < opt.epochs && step < total; ++ep) {
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    for (size_t k = 0; k < order.size() && step < total; ++k) {
      Scene& sc = *usable[order[k]];
      const bool had = !sc.points.empty();
      if (!load_points_or_skip(sc, log, "pretraining")) continue;
      std::vector<unsigned char> labels;
      try {
        labels = load_point_labels(sc, sc.points.size());
      } catch (const DataError& e) {  // a missing or short label file skips the scan like a damaged scan
        log.line(std::string(e.what()) + " -> keyframe skipped (pretraining)");
        if (!had) sc.points.clear();
        continue;
      }
      const LabelledPoints seen = pretraining_points(sc, labels, opt.augment, opt.turn, cfg.seed, step);
      if (!had) sc.points.clear();
      VoxelHierarchy h;
      const EncoderInput in = scan_to_input(seen.points, cfg, &h);
      auto y = final_voxel_labels(h, seen.labels, cfg.num_seg_classes);  // (V_L)
      static_cast<torch::optim::AdamWOptions&>(optim.param_groups()[0].options()).lr(opt.lr * cosine_lr_factor(step, total, warmup));
      optim.zero_grad();
      auto out = enc->forward(in);
      auto loss = torch::nn::functional::cross_entropy(
          out.seg_logits, y, torch::nn::functional::CrossEntropyFuncOptions().ignore_index(-100).weight(weight));
      loss.backward();
      torch::nn::utils::clip_grad_norm_(enc->parameters(), cfg.grad_clip);
      optim.step();
      ++step;
      {
        torch::NoGradGuard ng;
        auto valid = y != -100;
        auto pred = out.seg_logits.argmax(1);
        m_acc.add(((pred == y) & valid).sum().item<double>() / std::max<double>(1, valid.sum().item<double>()));
        auto is_fg = torch::isin(y, fg_idx), pred_fg = torch::isin(pred, fg_idx);
        m_fg.add((is_fg & pred_fg).sum().item<double>() / std::max<double>(1, (is_fg | pred_fg).sum().item<double>()));
      }
      const double l = loss.item<double>();
      if (step == 1) sum.first_loss = l;
      sum.last_loss = l;
      m_loss.add(l);
      if (step % 20 == 0 || step == total) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "epoch %d seg loss %.4f voxel acc %.3f foreground IoU %.3f", ep, m_loss.mean(),
                      m_acc.mean(), m_fg.mean());
        log.progress("pretrain step", step, total, std::chrono::duration<double>(clock::now() - tl).count(), buf);
        sum.last_accuracy = m_acc.mean();
        m_loss.reset(); m_acc.reset(); m_fg.reset();
      }
      if (opt.time_budget_s > 0 && std::chrono::duration<double>(clock::now() - t0).count() > opt.time_budget_s) {
        log.line("time budget reached at step " + std::to_string(step));
        total = step;
      }
    }
  }
  Checkpoint ck;
  ck.kind = "encoder";
  ck.config = cfg;
  ck.vocabulary = Tokenizer().words();
  ck.state.step = step;
  ck.state.total_steps = total;
  ck.state.last_loss = sum.last_loss;
  ck.tensors = module_tensors(*enc);
  save_checkpoint(opt.out, ck);
  sum.steps = step;
  sum.seconds = std::chrono::duration<double>(clock::now() - t0).count();
  log.line("saved encoder " + opt.out + " after " + std::to_string(step) + " steps in " + std::to_string(sum.seconds) + " s");
  return sum;
}

}  // namespace model
