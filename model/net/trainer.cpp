// The training loop of SpatialLiDAR-LM (frozen-encoder phase with cached point tokens, or
// end-to-end with the encoder at its own LR).
#include "model/net/trainer.h"

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "model/dataset.h"
#include "model/net/build_info.h"
#include "model/net/augment.h"
#include "model/net/checkpoint.h"
#include "model/net/losses.h"
#include "model/net/spatial_lm.h"
#include "model/net/train_util.h"
#include "model/qa/rng.h"
#include "model/record_index.h"

namespace model {

using namespace model::net;

namespace {

struct ScanItem {
  Scene* scene = nullptr;
  std::vector<QuestionExample> questions;
  PointTokens tokens;  // cached when the encoder is frozen
};

// A digest of everything the run's gradient steps depend on besides the seed: the config, the
// point augmentation, and per scan (in training order) its token, point file size and every question record.
// A resumed run refuses other data, so "same losses as an uninterrupted run" can hold.
std::string training_data_digest(const NetConfig& cfg, const PointAugment& aug,
                                 const std::map<std::string, ScanItem>& items, const RecordIndex& index) {
  uint64_t h = fnv1a64(config_to_json(cfg));
  if (aug.enabled) {  // the augmented points are part of what a step sees
    char a[256];
    std::snprintf(a, sizeof a, "augment %g %g %g %g %g %g %d", aug.dropout, aug.jitter_m, aug.intensity_scale_lo,
                  aug.intensity_scale_hi, aug.intensity_offset, aug.thin_chance, aug.thin_rings_max);
    h = fnv1a64(a, h);
  }
  for (const auto& [token, item] : items) {
    h = fnv1a64(token, h);
    const auto& pts = item.scene->points;
    if (!pts.empty()) {  // in memory (tests, hand-built scenes): the points themselves
      h = fnv1a64(std::string_view(reinterpret_cast<const char*>(pts.data()), pts.size() * sizeof(pts[0])), h);
    } else {             // on disk: the scan file's size (reading every scan would cost minutes)
      std::error_code ec;
      const auto size = std::filesystem::file_size(item.scene->scan_path, ec);
      h = fnv1a64(item.scene->lidar_path + "|" + std::to_string(ec ? 0 : size), h);
    }
    for (const auto& q : item.questions) h = fnv1a64(to_json_line(*index.record(q.qa_id)), h);
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// Refuses a resume whose schedule, data or program differ from the checkpoint's.
void check_resume(const TrainState& st, int64_t total, const std::string& digest, const TrainOptions& opt) {
  const std::string& path = opt.resume;
  if (st.total_steps != total)
    throw std::runtime_error(path + ": the run was scheduled for " + std::to_string(st.total_steps) +
                             " steps, this one for " + std::to_string(total) +
                             "; pass the same --epochs / --max-steps (the total, not the remainder)");
  if (!st.data_digest.empty() && st.data_digest != digest)
    throw std::runtime_error(path + ": trained on data with digest " + st.data_digest + ", this run has " + digest +
                             " (other QA records, keyframes or config); regenerate the data from the same seeds");
  if (!opt.allow_other_build && !st.build_commit.empty() && st.build_commit != build_commit())
    throw std::runtime_error(path + ": written by the build of " + st.build_commit + ", this program is " +
                             build_commit() + "; rebuild that commit, or pass --allow-other-build to continue anyway");
}

// The weights the run starts from: the run it resumes (returned, with its state and optimizer),
// a trained model (--init), a pretrained encoder, or the initialisation.
Checkpoint load_start_weights(SpatialLm& model, const Tokenizer& tok, const NetConfig& cfg, const TrainOptions& opt,
                              Logger& log) {
  if (!opt.resume.empty()) {
    Checkpoint ck = read_checkpoint(opt.resume);
    check_vocabulary(ck, tok, opt.resume);
    if (ck.config.variant != cfg.variant)
      throw std::runtime_error(opt.resume + ": checkpoint variant " + variant_name(ck.config.variant) +
                               " differs from --variant " + variant_name(cfg.variant));
    load_tensors(*model, ck, opt.resume);
    log.line("resumed from " + opt.resume + " at step " + std::to_string(ck.state.step));
    return ck;
  }
  if (!opt.init.empty()) {
    auto init = read_checkpoint(opt.init);
    if (init.kind != "model") throw std::runtime_error(opt.init + ": expected a trained model checkpoint, found kind '" + init.kind + "'");
    check_vocabulary(init, tok, opt.init);
    if (opt.encoder_checkpoint.empty()) check_same_encoder_input(init.config, cfg, opt.init);  // it keeps its encoder
    std::vector<std::string> fresh;
    load_tensors(*model, init, opt.init, "", &fresh);
    std::string names;
    for (const auto& n : fresh) names += (names.empty() ? "" : ", ") + n;
    log.line("initialised from " + opt.init + " (" + variant_name(init.config.variant) + ")" +
             (fresh.empty() ? std::string() : "; new tensors: " + names));
  }
  if (!opt.encoder_checkpoint.empty()) {  // with --init: that model's encoder is replaced
    const auto enc = read_encoder_checkpoint(opt.encoder_checkpoint, cfg);
    load_tensors(*model, enc, opt.encoder_checkpoint, "encoder.");
    log.line("encoder initialised from " + opt.encoder_checkpoint + (opt.init.empty() ? "" : " (replacing the initial model's)"));
  }
  return {};
}

// The questions of the split, grouped by scan (ordered by sample token: the digest and the
// epoch order depend on it). Records whose keyframe is not loaded are counted in `missing`.
std::map<std::string, ScanItem> group_by_scan(TrainData& data, const RecordIndex& index, const TrainOptions& opt,
                                              const NetConfig& cfg, const Tokenizer& tok, int& missing) {
  std::map<std::string, ScanItem> items;
  for (const auto& r : data.records) {
    if (opt.split != "all" && r.split != opt.split) continue;
    const auto at = index.scene_index(r.sample_token);
    if (!at) { ++missing; continue; }
    Scene* scene = &data.scenes[*at];
    auto& item = items[r.sample_token];
    item.scene = scene;
    item.questions.push_back(make_example(r, scene, tok, cfg.variant));
  }
  return items;
}

// Every scan is read once before the first step: a damaged one skips its keyframe. With a
// frozen encoder the same pass caches the scan's point tokens.
// False when stop_requested() said so before every scan was read (nothing trained yet).
bool read_scans(std::map<std::string, ScanItem>& items, SpatialLm& model, const NetConfig& cfg,
                const TrainOptions& opt, Logger& log) {
  using clock = std::chrono::steady_clock;
  torch::NoGradGuard ng;
  const auto tc = clock::now();
  size_t done = 0, skipped = 0;
  const size_t n = items.size();
  for (auto it = items.begin(); it != items.end(); ++done) {
    if (opt.stop_requested && opt.stop_requested()) {
      log.line("stopped while reading the scans (" + std::to_string(done) + " of " + std::to_string(n) +
               "), before the first step: nothing was trained or saved");
      return false;
    }
    ScanItem& item = it->second;
    Scene& sc = *item.scene;
    const bool had = !sc.points.empty();
    if (!load_points_or_skip(sc, log, std::to_string(item.questions.size()) + " training questions")) {
      it = items.erase(it);
      ++skipped;
      continue;
    }
    if (cfg.freeze_encoder) {
      auto in = scan_to_input(training_points(sc, opt.augment, cfg.seed, -1), cfg);
      item.tokens = model->encoder->select_tokens(model->encoder->forward(in), in);
    }
    if (!had) { sc.points.clear(); sc.points.shrink_to_fit(); }
    ++it;
    if (cfg.freeze_encoder && ((done + 1) % 50 == 0 || done + 1 == n))
      log.progress("caching point tokens (frozen encoder)", static_cast<int64_t>(done + 1), static_cast<int64_t>(n),
                   std::chrono::duration<double>(clock::now() - tc).count(), "");
  }
  if (skipped) log.line(std::to_string(skipped) + " of " + std::to_string(n) + " scans could not be read and were skipped");
  return true;
}

// AdamW over the LM and heads (and the encoder at its own LR when it trains), with the
// resumed run's moments.
std::unique_ptr<torch::optim::AdamW> make_optimizer(SpatialLm& model, const NetConfig& cfg, const Checkpoint& resume) {
  std::vector<torch::optim::OptimizerParamGroup> groups;
  groups.emplace_back(model->head_parameters(), std::make_unique<torch::optim::AdamWOptions>(cfg.lr_lm));
  if (!cfg.freeze_encoder)
    groups.emplace_back(model->encoder_parameters(), std::make_unique<torch::optim::AdamWOptions>(cfg.lr_encoder));
  for (auto& g : groups) {
    auto& o = static_cast<torch::optim::AdamWOptions&>(g.options());
    o.betas({cfg.adam_beta1, cfg.adam_beta2}).weight_decay(cfg.weight_decay);
  }
  auto optim = std::make_unique<torch::optim::AdamW>(std::move(groups), torch::optim::AdamWOptions(cfg.lr_lm));
  if (!resume.optimizer_blob.empty()) {
    std::istringstream is(resume.optimizer_blob);
    torch::load(*optim, is);
  }
  return optim;
}

// The running means between two progress lines; saved in the checkpoint, so a resumed run's
// first line averages the same steps as an uninterrupted run's.
struct LossWindow {
  RunningMean loss, lm, l1, con, acc;
  std::array<RunningMean*, 5> all() { return {&loss, &lm, &l1, &con, &acc}; }
  void restore(const std::vector<double>& saved) {
    auto w = all();
    if (saved.size() != 2 * w.size()) return;
    for (size_t k = 0; k < w.size(); ++k) {
      w[k]->sum = saved[2 * k];
      w[k]->n = static_cast<int64_t>(saved[2 * k + 1]);
    }
  }
  std::vector<double> saved() {
    std::vector<double> out;
    for (const RunningMean* m : all()) {
      out.push_back(m->sum);
      out.push_back(static_cast<double>(m->n));
    }
    return out;
  }
  void reset() {
    for (RunningMean* m : all()) m->reset();
  }
};

// The scan order of an epoch: a shuffle that depends only on (seed, epoch), so a resumed run
// draws the same batches.
std::vector<size_t> epoch_order(size_t n, uint64_t seed, int64_t epoch) {
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::mt19937_64 rng(seed * 1000003ULL + static_cast<uint64_t>(epoch));
  std::shuffle(order.begin(), order.end(), rng);
  return order;
}

// The gradients of one step over `batch` (accumulated, each scan weighted 1/|batch|); returns
// the step's mean loss and adds its parts to the window.
double accumulate_step(SpatialLm& model, const std::vector<ScanItem*>& batch, const NetConfig& cfg,
                       const TrainOptions& opt, int64_t step, int pad_id, Logger& log, LossWindow& w) {
  double step_loss = 0;
  const double n = static_cast<double>(batch.size());
  for (ScanItem* item : batch) {
    PointTokens tokens = item->tokens;
    if (!cfg.freeze_encoder) {
      Scene& sc = *item->scene;
      const bool had = !sc.points.empty();
      if (!load_points_or_skip(sc, log, "step " + std::to_string(step))) continue;  // changed since the first pass
      auto in = scan_to_input(training_points(sc, opt.augment, cfg.seed, step), cfg);
      if (!had) sc.points.clear();
      tokens = model->encoder->select_tokens(model->encoder->forward(in), in);
    }
    auto st = model->prepare(tokens);
    std::vector<const QuestionExample*> qs;
    for (auto& q : item->questions) qs.push_back(&q);
    auto l = scan_loss(model, st, qs, pad_id);
    (l.total / n).backward();
    step_loss += l.total.item<double>() / n;
    w.lm.add(l.lm);
    if (l.grounded) { w.l1.add(l.l1); w.con.add(l.con); }
    if (l.answer_tokens) w.acc.add(static_cast<double>(l.answer_tokens_correct) / l.answer_tokens);
  }
  return step_loss;
}

}  // namespace

TrainSummary train_model(const NetConfig& cfg, TrainData& data, const TrainOptions& opt) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  torch::set_num_threads(opt.threads);
  torch::manual_seed(cfg.seed);
  Logger log(opt.log_path.empty() ? opt.out + ".log" : opt.log_path, opt.quiet);
  Tokenizer tok;
  SpatialLm model(cfg, tok);
  const bool resuming = !opt.resume.empty();
  const Checkpoint resume_ck = load_start_weights(model, tok, cfg, opt, log);

  const RecordIndex index(&data.scenes, &data.records);
  int missing = 0;
  std::map<std::string, ScanItem> items = group_by_scan(data, index, opt, cfg, tok, missing);
  if (cfg.freeze_encoder)
    for (auto& p : model->encoder_parameters()) p.set_requires_grad(false);
  if (!read_scans(items, model, cfg, opt, log)) {
    TrainSummary stopped;
    stopped.steps = resume_ck.state.step;  // a resumed run's checkpoint is left as it was
    stopped.interrupted = stopped.stopped_before_first_step = true;
    stopped.seconds = std::chrono::duration<double>(clock::now() - t0).count();
    return stopped;
  }
  std::vector<ScanItem*> scans;
  int nq = 0;
  for (auto& kv : items) { scans.push_back(&kv.second); nq += static_cast<int>(kv.second.questions.size()); }
  if (scans.empty()) throw std::runtime_error("no QA records of split '" + opt.split + "' match a readable keyframe of the dataset");
  log.line("training " + std::string(variant_name(cfg.variant)) + " on " + std::to_string(nq) + " questions over " +
           std::to_string(scans.size()) + " scans" + (missing ? " (" + std::to_string(missing) + " records without a keyframe skipped)" : ""));

  auto optim = make_optimizer(model, cfg, resume_ck);
  const std::vector<double> base_lr{cfg.lr_lm, cfg.lr_encoder};
  const int64_t spe = (static_cast<int64_t>(scans.size()) + cfg.scans_per_step - 1) / cfg.scans_per_step;
  int64_t total = spe * cfg.epochs;
  if (opt.max_steps > 0) total = std::min(total, opt.max_steps);
  int64_t step = resuming ? resume_ck.state.step : 0;
  const int64_t warmup = std::max<int64_t>(1, static_cast<int64_t>(std::ceil(cfg.warmup_ratio * total)));
  TrainSummary sum;
  sum.total_steps = total;
  sum.scans = static_cast<int>(scans.size());
  sum.questions = nq;
  const std::string digest = training_data_digest(cfg, opt.augment, items, index);
  sum.data_digest = digest;
  if (resuming) check_resume(resume_ck.state, total, digest, opt);
  LossWindow window;
  if (resuming) window.restore(resume_ck.state.log_window);
  auto save = [&](double last_loss, const std::string& path, bool with_optimizer) {
    Checkpoint ck;
    ck.config = cfg;
    ck.vocabulary = tok.words();
    ck.state.step = step;
    ck.state.total_steps = total;
    ck.state.last_loss = last_loss;
    ck.state.data_digest = digest;
    ck.state.build_commit = build_commit();
    ck.state.log_window = window.saved();
    ck.tensors = module_tensors(*model);
    if (with_optimizer) {
      std::ostringstream os;
      torch::save(*optim, os);
      ck.optimizer_blob = os.str();
    }
    save_checkpoint(path, ck);
  };

  model->train();
  const auto tl = clock::now();
  const int64_t start_step = step;
  std::vector<size_t> order;
  int64_t order_epoch = -1;
  double last_loss = resuming ? resume_ck.state.last_loss : 0;
  while (step < total) {
    const int64_t epoch = step / spe;
    if (epoch != order_epoch) {
      order = epoch_order(scans.size(), cfg.seed, epoch);
      order_epoch = epoch;
    }
    const double lr_f = cosine_lr_factor(step, total, warmup);
    for (size_t g = 0; g < optim->param_groups().size(); ++g)
      static_cast<torch::optim::AdamWOptions&>(optim->param_groups()[g].options()).lr(base_lr[g] * lr_f);
    optim->zero_grad();
    const size_t b0 = static_cast<size_t>((step % spe) * cfg.scans_per_step);
    const size_t b1 = std::min(order.size(), b0 + cfg.scans_per_step);
    std::vector<ScanItem*> batch;
    for (size_t b = b0; b < b1; ++b) batch.push_back(scans[order[b]]);
    const double step_loss = accumulate_step(model, batch, cfg, opt, step, tok.pad_id(), log, window);
    torch::nn::utils::clip_grad_norm_(model->parameters(), cfg.grad_clip);
    optim->step();
    ++step;
    last_loss = step_loss;
    window.loss.add(step_loss);
    sum.loss_per_step.push_back(step_loss);
    const double el = std::chrono::duration<double>(clock::now() - tl).count();
    if (step % opt.log_every == 0 || step == total) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "epoch %lld loss %.4f (lm %.4f l1 %.3f con %.3f) tok_acc %.3f lr %.2e",
                    static_cast<long long>(epoch), window.loss.mean(), window.lm.mean(), window.l1.mean(),
                    window.con.mean(), window.acc.mean(), base_lr[0] * lr_f);
      log.progress("step", step - start_step, total - start_step, el, buf, step, total);
      window.reset();
    }
    if (step % opt.save_every == 0) save(last_loss, opt.out, true);
    if (opt.time_budget_s > 0 && std::chrono::duration<double>(clock::now() - t0).count() > opt.time_budget_s) {
      log.line("time budget of " + std::to_string(opt.time_budget_s) + " s reached at step " + std::to_string(step));
      sum.interrupted = step < total;
      break;
    }
    if (opt.stop_requested && opt.stop_requested() && step < total) {
      log.line("stopped at step " + std::to_string(step) + "; continue with --resume " + opt.out);
      sum.interrupted = true;
      break;
    }
  }
  save(last_loss, opt.out, true);
  if (!opt.export_path.empty()) save(last_loss, opt.export_path, false);
  sum.steps = step;
  sum.seconds = std::chrono::duration<double>(clock::now() - t0).count();
  log.line("saved " + opt.out + " after " + std::to_string(step) + " steps in " + std::to_string(sum.seconds) + " s");
  return sum;
}

}  // namespace model
