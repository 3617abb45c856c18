// `spatiallidar train`: trains SpatialLiDAR-LM on a dataroot and its QA records.
#include <csignal>
#include <cstdio>

#include "app/cli/args.h"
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

}  // namespace

int cmd_train(int argc, char** argv) {
  Args a(argc, argv,
         "usage: spatiallidar train --dataroot D --qa qa.jsonl --out model.ckpt\n"
         "         [--variant language_ce|smooth_l1|prl|prl_keype|prl_keype_offset|prl_keype_hops|prl_keype_hops_offset]\n"
         "         [--config default|tiny|cfg.json]\n"
         "         [--tiny] [--encoder encoder.ckpt | --init model.ckpt] [--resume ckpt] [--split train|all] [--epochs N] [--max-steps N]\n"
         "         [--time-budget SECONDS] [--threads 2] [--save-every 100] [--log train.log] [--seed S]\n"
         "         [--export weights.ckpt] [--version V] [--format nuscenes|kitti] [--allow-other-build]\n"
         "         [--augment on|dropout=0.08,jitter=0.02,scale=0.8:1.25,offset=3,thin=0.25:8]\n"
         "Questions are grouped by scan so the point-token prefix is computed once per scan; with the\n"
         "default config the encoder is frozen (pretrain it first with `spatiallidar pretrain-encoder`)\n"
         "and its point tokens are cached. Progress (loss, rate, ETA) goes to stdout and the log file\n"
         "(default <out>.log); a checkpoint is saved every --save-every steps and at the end, and\n"
         "--resume continues from one exactly: the same schedule (--epochs / --max-steps give the\n"
         "total, not the remainder), optimiser state, data order and progress log. A resume on other\n"
         "data, or under another build, is refused (--allow-other-build overrides the latter).\n"
         "--init starts from a trained model of any variant: the tensors it holds are loaded, those it\n"
         "lacks (the offset head of prl_keype_offset) start as initialised; schedule and optimiser\n"
         "start fresh.\n"
         "SIGINT / SIGTERM finish the current step, save the checkpoint and exit with status 130.\n",
         {"tiny", "quiet", "allow-other-build"});
  if (a.answered_help()) return 0;
  a.reject_unknown({"dataroot", "qa", "out", "variant", "config", "tiny", "encoder", "resume", "split", "epochs",
                    "max-steps", "time-budget", "threads", "save-every", "log", "seed", "version", "format", "quiet",
                    "log-every", "export", "allow-other-build", "augment", "init"});
  model::NetConfig cfg = model::load_config(a.has("tiny") ? "tiny" : a.get("config", "default"));
  if (auto v = a.maybe("variant")) {
    auto var = model::variant_from_name(*v);
    if (!var) throw UsageError("--variant must be language_ce, smooth_l1, prl, prl_keype, prl_keype_offset, prl_keype_hops or "
                       "prl_keype_hops_offset, got '" + *v + "'");
    cfg.variant = *var;
  }
  cfg.epochs = static_cast<int>(a.get_int("epochs", cfg.epochs));
  cfg.seed = static_cast<uint64_t>(a.get_int("seed", static_cast<long>(cfg.seed)));
  model::TrainOptions opt;
  opt.out = a.required("out");
  opt.log_path = a.get("log", "");
  opt.export_path = a.get("export", "");
  opt.resume = a.get("resume", "");
  opt.encoder_checkpoint = a.get("encoder", "");
  opt.init = a.get("init", "");
  if (!opt.init.empty() && !opt.encoder_checkpoint.empty())
    throw UsageError("--init and --encoder exclude each other (the initial model holds its encoder)");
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
  if (a.has("augment")) {  // points only; the questions stay those of the original scan
    try {
      opt.augment = model::parse_point_augment(a.required("augment"));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--augment: ") + e.what());
    }
  }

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
