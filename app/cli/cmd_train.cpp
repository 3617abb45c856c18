// `spatiallidar train`: trains SpatialLiDAR-LM on a dataroot and its QA records.
#include <csignal>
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

// A signal handler can only set a flag of static storage; the loop polls it after each step.
volatile std::sig_atomic_t g_stop_signal = 0;
void on_stop_signal(int sig) { g_stop_signal = sig; }

std::vector<OptionDef> train_options() {
  std::vector<std::string> variants;  // every model::Variant, by name
  for (int i = 0; i <= static_cast<int>(model::Variant::prl_keype_hops_offset); ++i)
    variants.push_back(model::variant_name(static_cast<model::Variant>(i)));
  return joined(dataset_option_defs(), {
          opt::qa,
          opt::out.with_help("the checkpoint to write"),
          choice_option("variant", "the model variant (default: the config's)", variants),
          opt::config,
          opt::tiny,
          path_option("encoder", "FILE", "a pretrained encoder (spatiallidar pretrain-encoder)"),
          path_option("init", "FILE", "start from a trained model of any variant"),
          path_option("resume", "FILE", "continue the run of this checkpoint exactly"),
          opt::split.with_help("which QA records to train on (default train)"),
          opt::epochs.with_help("passes over the data (default: the config's)"),
          opt::max_steps,
          opt::time_budget,
          opt::threads.with_help("worker threads (default 2)"),
          int_option("save-every", "N", "save a checkpoint every N steps (default 100)", 1, 1e9),
          int_option("log-every", "N", "log progress every N steps (default 10)", 1, 1e9),
          opt::log,
          opt::seed.with_help("random seed (default: the config's)"),
          path_option("export", "FILE", "also write the trained weights alone here"),
          opt::quiet,
          switch_option("allow-other-build", "resume a checkpoint saved by another build"),
          augment_option("the questions stay those of the original scan")});
}

}  // namespace

int cmd_train(int argc, char** argv) {
  Args a(argc, argv,
         "usage: spatiallidar train --dataroot D --qa qa.jsonl --out model.ckpt [options]\n"
         "Questions are grouped by scan so the point-token prefix is computed once per scan; with the\n"
         "default config the encoder is frozen (pretrain it first with `spatiallidar pretrain-encoder`)\n"
         "and its point tokens are cached. Progress (loss, rate, ETA) goes to stdout and the log file\n"
         "(default <out>.log); a checkpoint is saved every --save-every steps and at the end, and\n"
         "--resume continues from one exactly: the same schedule (--epochs / --max-steps give the\n"
         "total, not the remainder), optimiser state, data order and progress log. A resume on other\n"
         "data, or under another build, is refused (--allow-other-build overrides the latter).\n"
         "--init starts from a trained model of any variant: the tensors it holds are loaded, those it\n"
         "lacks (the offset head of prl_keype_offset) start as initialised; schedule and optimiser\n"
         "start fresh. --init with --encoder replaces the initial model's encoder by that one.\n"
         "SIGINT / SIGTERM finish the current step, save the checkpoint and exit with status 130.\n",
         train_options());
  if (a.answered_help()) return 0;
  model::NetConfig cfg = model::load_config(net_config_name(a));
  if (auto v = a.maybe("variant")) cfg.variant = model::variant_from_name(*v).value();  // one of the option's choices
  cfg.epochs = static_cast<int>(a.get_int("epochs", cfg.epochs));
  cfg.seed = static_cast<uint64_t>(a.get_int("seed", static_cast<long>(cfg.seed)));
  model::TrainOptions opt;
  opt.out = a.required("out");
  opt.log_path = a.get("log", "");
  opt.export_path = a.get("export", "");
  opt.resume = a.get("resume", "");
  opt.encoder_checkpoint = a.get("encoder", "");
  opt.init = a.get("init", "");
  if (!opt.init.empty() && !opt.resume.empty())
    throw UsageError("--init and --resume exclude each other (a resumed run continues its own weights)");
  opt.split = a.get("split", "train");
  opt.threads = static_cast<int>(a.get_int("threads", 2));
  opt.save_every = static_cast<int>(a.get_int("save-every", 100));
  opt.log_every = static_cast<int>(a.get_int("log-every", 10));
  opt.max_steps = a.get_int("max-steps", 0);
  opt.time_budget_s = a.get_double("time-budget", 0);
  opt.quiet = a.has("quiet");
  opt.allow_other_build = a.has("allow-other-build");
  opt.stop_requested = [] { return g_stop_signal != 0; };
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  opt.augment = augment_from(a);  // points only; the questions stay those of the original scan

  const model::LoadOptions lo = dataset_options(a);
  model::TrainData data;
  auto ds = model::load_dataset(lo);
  std::vector<std::string> inputs = model::dataset_inputs(ds);
  inputs.insert(inputs.end(), {a.required("qa"), opt.encoder_checkpoint, opt.init});  // not --resume: it may be --out
  std::vector<std::string> outputs{opt.out, opt.log_path.empty() ? opt.out + ".log" : opt.log_path};
  if (!opt.export_path.empty()) outputs.push_back(opt.export_path);
  model::check_outputs(outputs, inputs);
  data.scenes = std::move(ds.keyframes);
  data.records = model::read_qa_jsonl(a.required("qa"));
  auto sum = model::train_model(cfg, data, opt);
  if (sum.stopped_before_first_step) {
    std::fprintf(stderr, "spatiallidar train: interrupted while reading the scans, before the first step; nothing was "
                         "saved%s\n", opt.resume.empty() ? "" : (" (" + opt.resume + " is as it was)").c_str());
    return 130;
  }
  std::printf("trained %lld/%lld steps on %d questions (%d scans) in %.1f s -> %s\n",
              static_cast<long long>(sum.steps), static_cast<long long>(sum.total_steps), sum.questions, sum.scans,
              sum.seconds, opt.out.c_str());
  if (g_stop_signal) {
    std::fprintf(stderr, "spatiallidar train: interrupted at step %lld; continue with --resume %s\n",
                 static_cast<long long>(sum.steps), opt.out.c_str());
    return 130;
  }
  return 0;
}

}  // namespace app
