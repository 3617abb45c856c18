// `spatiallidar eval`: the paper's tables for one checkpoint on QA records.
#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/dataset_args.h"
#include "model/dataset.h"
#include "model/net/evaluator.h"
#include "model/output_file.h"
#include "model/qa/generator.h"

namespace app {

namespace {

// An empty split is the user's choice of flag, not a model failure: say which splits the file
// holds before a model is loaded.
void check_split_has_records(const std::vector<model::QaRecord>& records, const std::string& split,
                             const std::string& qa_path) {
  if (split == "all") {
    if (records.empty()) throw std::runtime_error(qa_path + ": the file holds no QA records");
    return;
  }
  std::map<std::string, int> per_split;
  for (const auto& r : records) ++per_split[r.split];
  if (per_split.count(split)) return;
  std::string held;
  for (const auto& [name, n] : per_split) held += (held.empty() ? "" : ", ") + std::to_string(n) + " " + name;
  throw std::runtime_error(qa_path + ": no records of split '" + split + "' (the file holds " +
                           (held.empty() ? std::string("none") : held) + "); pass --split all to evaluate every record");
}

std::vector<OptionDef> eval_options() {
  return joined(dataset_option_defs(), {
          opt::qa,
          opt::out.with_help("the report (JSON) to write"),
          opt::checkpoint,
          opt::split.with_help("which records to evaluate (default val)"),
          opt::traces.with_help("write a trace per query here (docs/traces.md)"),
          opt::limit.with_help("evaluate at most N records (0 = all)"),
          opt::threads.with_help("worker threads (default: OMP_NUM_THREADS, else every core)"),
          opt::md.with_help("the tables as Markdown"),
          opt::quiet,
          opt::shard.with_help("evaluate the i-th (0-based) of n contiguous blocks of the scans"),
          real_option("seed-min-fg", "P", "NMS seeds only from point tokens with foreground probability >= P", 0, 1,
                      false, true),
          choice_option("seed-objectness", "NMS seeds only from point tokens over object-like clusters (on|off)",
                        {"on", "off"})});
}

}  // namespace

int cmd_eval(int argc, char** argv) {
  Args a(argc, argv,
         "usage: spatiallidar eval --dataroot D --qa qa.jsonl --out report.json [options]\n"
         "The checkpoint defaults to the shipped model (assets/model/spatiallidar_lm.ckpt). Prints\n"
         "accuracy within 0.5/1/2 m (localization, single-step, multi-step), exact match (object\n"
         "identification, class of single/multi-step answers, maneuver), mean per-query latency at\n"
         "batch 1 and peak memory; --traces writes a trace per query (docs/traces.md: one scan block\n"
         "per scan, then its question records).\n"
         "--shard i/n (0-based) evaluates the i-th contiguous block of the scans; `merge-reports`\n"
         "combines the n shard reports into the unsharded tables.\n"
         "--seed-min-fg P overrides the checkpoint's foreground seed gate (docs/model.md): NMS seeds\n"
         "only from point tokens with a foreground probability >= P; 0 = the paper's seeds.\n"
         "--seed-objectness on|off overrides the checkpoint's objectness seed gate (docs/model.md):\n"
         "NMS seeds only from point tokens over a compact cluster no taller than a truck.\n",
         eval_options());
  if (a.answered_help()) return 0;
  const std::string split = a.get("split", "val");
  const std::string ckpt = a.get("checkpoint", model::default_checkpoint_path());
  const std::string out = a.required("out");
  const std::string qa_path = a.required("qa");
  const std::string traces_path = a.get("traces", "");
  const std::string md_path = a.get("md", "");
  std::vector<std::string> outputs{out};
  for (const std::string& o : {md_path, traces_path})
    if (!o.empty()) outputs.push_back(o);
  model::check_outputs(outputs, {qa_path, ckpt});  // before the model loads: a bad --out fails at once
  const int threads = static_cast<int>(a.get_int("threads", 0));
  if (threads > 0) setenv("OMP_NUM_THREADS", std::to_string(threads).c_str(), 1);
  auto records = model::read_qa_jsonl(qa_path);
  check_split_has_records(records, split, qa_path);
  auto session = model::InferenceSession::load(ckpt);
  if (a.has("seed-min-fg")) session.set_seed_min_fg(static_cast<float>(a.get_double("seed-min-fg", 0)));
  if (a.has("seed-objectness")) session.set_seed_objectness(a.get("seed-objectness", "off") == "on");
  const model::LoadOptions lo = dataset_options(a);
  auto ds = model::load_dataset(lo);
  std::vector<std::string> inputs = model::dataset_inputs(ds);
  inputs.insert(inputs.end(), {qa_path, ckpt});
  model::check_outputs(outputs, inputs);
  model::OutputFile report(out, inputs);
  std::optional<model::OutputFile> md;
  if (!md_path.empty()) md.emplace(md_path, inputs);
  model::EvalOptions opt;
  opt.split = split;
  opt.traces_path = traces_path;
  opt.limit = static_cast<int>(a.get_int("limit", 0));
  opt.quiet = a.has("quiet");
  if (auto s = a.maybe("shard")) {
    try {
      const model::QaShard shard = model::parse_shard(*s);
      opt.shard_index = shard.index;
      opt.shard_count = shard.count;
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--") + e.what());
    }
  }
  auto rep = model::evaluate(session, ds.keyframes, records, opt);
  const std::string tables = model::report_tables(rep);
  std::printf("%s", tables.c_str());
  if (rep.queries == 0 && opt.shard_count == 1) throw std::runtime_error("no QA record of split '" + split + "' could be evaluated");
  report.write(model::report_to_json(rep) + "\n");
  report.commit();
  if (md) {
    md->write(tables);
    md->commit();
  }
  return 0;
}

}  // namespace app
