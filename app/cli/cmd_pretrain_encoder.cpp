// `spatiallidar pretrain-encoder`: segmentation pretraining of the point encoder on the
// per-point labels the simulator writes (nuScenes lidarseg layout).
#include <cstdio>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/augment_option.h"
#include "app/cli/commands.h"
#include "app/cli/dataset_args.h"
#include "model/dataset.h"
#include "model/net/trainer.h"
#include "model/output_file.h"

namespace app {

namespace {

std::vector<OptionDef> pretrain_options() {
  return joined(
      dataset_option_defs(opt::dataroot, opt::format.with_choices({"nuscenes"}).with_help(
                                             "dataset layout (the per-point labels are nuScenes lidarseg)")),
      {opt::out.with_help("the encoder checkpoint to write"),
       opt::config,
       opt::tiny,
       opt::split.with_help("which keyframes to train on (default train)"),
       opt::epochs.with_help("passes over the keyframes (default 2)"),
       real_option("lr", "RATE", "peak learning rate (default 1e-3)", 0, 1, true, false),
       opt::max_steps,
       opt::time_budget,
       opt::threads.with_help("worker threads (default 2)"),
       switch_option("turn", "turn each step's scan by a random yaw and mirror it half the time, so the "
                             "segmentation head cannot learn where the simulator puts objects"),
       augment_option("the labels of dropped points are dropped with them"),
       path_option("init", "FILE", "an encoder checkpoint to continue from (same input config)"),
       opt::log,
       opt::quiet});
}

}  // namespace

int cmd_pretrain_encoder(int argc, char** argv) {
  Args a(argc, argv,
         "usage: spatiallidar pretrain-encoder --dataroot D --out encoder.ckpt [options]\n"
         "Trains the PTv3-style encoder and its segmentation head on the keyframes' per-point labels\n"
         "(lidarseg); the result initialises `spatiallidar train --encoder`.\n",
         pretrain_options());
  if (a.answered_help()) return 0;
  model::NetConfig cfg = model::load_config(net_config_name(a));
  model::PretrainOptions opt;
  opt.out = a.required("out");
  opt.log_path = a.get("log", "");
  opt.epochs = static_cast<int>(a.get_int("epochs", 2));
  opt.lr = static_cast<float>(a.get_double("lr", 1e-3));
  opt.max_steps = a.get_int("max-steps", 0);
  opt.time_budget_s = a.get_double("time-budget", 0);
  opt.threads = static_cast<int>(a.get_int("threads", 2));
  opt.turn = a.has("turn");
  opt.init = a.get("init", "");
  opt.augment = augment_from(a);
  opt.quiet = a.has("quiet");
  const model::LoadOptions lo = dataset_options(a);  // lidarseg labels: the nuScenes layout
  auto ds = model::load_dataset(lo);
  auto inputs = model::dataset_inputs(ds);
  if (!opt.init.empty()) inputs.push_back(opt.init);
  model::check_outputs({opt.out, opt.log_path.empty() ? opt.out + ".log" : opt.log_path}, inputs);
  const std::string split = a.get("split", "train");
  std::vector<model::Scene> scenes;
  for (auto& s : ds.keyframes)
    if (split == "all" || s.split == split) scenes.push_back(std::move(s));
  if (scenes.empty()) throw UsageError("no keyframes of split '" + split + "' in " + lo.dataroot);
  auto sum = model::pretrain_encoder(cfg, scenes, opt);
  std::printf("pretrained %lld steps in %.1f s: seg loss %.4f -> %.4f, voxel accuracy %.3f -> %s\n",
              static_cast<long long>(sum.steps), sum.seconds, sum.first_loss, sum.last_loss, sum.last_accuracy,
              opt.out.c_str());
  return 0;
}

}  // namespace app
