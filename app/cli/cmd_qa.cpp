// `spatiallidar qa`: SpatialLiDAR-QA records (docs/qa_rules.md) for every keyframe of a dataroot,
// written as JSONL only once the whole run has succeeded, plus Table I-style statistics.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/dataset_args.h"
#include "model/dataset.h"
#include "model/output_file.h"
#include "model/progress.h"
#include "model/qa/generator.h"
#include "model/qa_record.h"

namespace app {
namespace {

const char* kUsage =
    "usage: spatiallidar qa --dataroot DIR --out qa.jsonl [options]\n"
    "\n"
    "Generates the SpatialLiDAR-QA records of docs/qa_rules.md (five tasks, all filters, maneuver\n"
    "balancing per split) for every LIDAR_TOP keyframe and writes them as JSONL, sorted by\n"
    "(scene, timestamp, sample token), then task, then k. The output does not depend on --jobs,\n"
    "and the files of --shard 0/n .. n-1/n concatenate to the unsharded file. Nothing is\n"
    "written unless the whole run succeeds. The caps per keyframe default to docs/qa_rules.md\n"
    "section 6.\n";

std::vector<OptionDef> qa_options() {
  return joined(
      dataset_option_defs(opt::dataroot.with_help("dataset root (nuScenes layout: holds the version folder; or KITTI object)"),
                          opt::format.with_choices({"nuscenes", "kitti"})),
      {opt::out.with_help("QA JSONL to write"),
       opt::seed.with_help("run seed of every draw and of the balancing (default 0)"),
       opt::jobs,
       opt::shard.with_help("only the i-th (0-based) of n contiguous blocks of keyframes"),
       path_option("stats", "FILE.md", "statistics in Markdown, and the same as JSON in FILE.json"),
       int_option("localization", "N", "cap: classes drawn among those that pass (1)", 0, model::kNumClasses),
       int_option("object-identification", "N", "cap: isolated objects drawn (1) ...", 0, 1000),
       real_option("object-identification-prob", "P", "... in a keyframe drawn with probability P (0.25)", 0, 1),
       int_option("single-step", "N", "cap: valid pairs drawn (1)", 0, 100000),
       int_option("multi-step", "N", "cap: valid chains drawn (1)", 0, 100000),
       int_option("maneuver", "N", "cap: maneuvers drawn (1)", 0, model::kNumManeuvers),
       switch_option("no-balance", "keep every maneuver record (breaks docs/qa_rules.md balance)"),
       switch_option("all-items", "every valid item of every task (dense training QA; the maneuver balance "
                                  "still applies unless --no-balance)")});
}

std::string stats_json_path(const std::string& md) {
  const std::filesystem::path p(md);
  if (p.extension() == ".md") return std::filesystem::path(p).replace_extension(".json").string();
  return md + ".json";
}

}  // namespace

int cmd_qa(int argc, char** argv) {
  Args args(argc, argv, kUsage, qa_options());
  if (args.answered_help()) return 0;

  const model::LoadOptions load = dataset_options(args);
  const std::string out = args.required("out");

  model::QaRunOptions run;
  model::QaOptions& qa = run.qa;
  qa.seed = static_cast<uint64_t>(args.get_int("seed", 0));
  run.jobs = static_cast<int>(args.get_int("jobs", 1));
  if (auto s = args.maybe("shard")) {
    try {
      run.shard = model::parse_shard(*s);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--") + e.what());
    }
  }
  qa.localization = static_cast<int>(args.get_int("localization", qa.localization));
  qa.object_identification = static_cast<int>(args.get_int("object-identification", qa.object_identification));
  qa.object_identification_prob = args.get_double("object-identification-prob", qa.object_identification_prob);
  qa.single_step = static_cast<int>(args.get_int("single-step", qa.single_step));
  qa.multi_step = static_cast<int>(args.get_int("multi-step", qa.multi_step));
  qa.maneuver = static_cast<int>(args.get_int("maneuver", qa.maneuver));
  qa.balance_maneuvers = !args.has("no-balance");
  if (args.has("all-items")) {  // every valid item: the caps at their largest
    qa.localization = model::kNumClasses;
    qa.object_identification = 1000;
    qa.object_identification_prob = 1.0;
    qa.single_step = qa.multi_step = 100000;
    qa.maneuver = model::kNumManeuvers;
  }
  const std::string stats_md = args.get("stats", "");
  std::vector<std::string> outputs{out};
  if (!stats_md.empty()) outputs.insert(outputs.end(), {stats_md, stats_json_path(stats_md)});
  model::check_outputs(outputs, {});

  // Everything is computed in memory first; files are written only at the end.
  const model::Dataset ds = model::load_dataset(load);
  const std::vector<std::string> inputs = model::dataset_inputs(ds);
  model::check_outputs(outputs, inputs);
  if (ds.skipped_keyframes > 0 || !ds.problems.empty()) {
    std::fprintf(stderr, "spatiallidar qa: skipped %d broken keyframe(s); %zu problem(s), first: %s\n",
                 ds.skipped_keyframes, ds.problems.size(), ds.problems.empty() ? "-" : ds.problems[0].c_str());
  }
  if (ds.keyframes.empty()) throw model::DataError(load.dataroot + ": no usable keyframe to generate QA from");

  model::Progress progress("qa", static_cast<int64_t>(ds.keyframes.size()), "keyframes");
  if (progress.enabled()) run.progress = [&](size_t done, size_t) { progress.update(static_cast<int64_t>(done)); };
  const model::QaResult res = model::generate_qa(ds.keyframes, run);
  progress.finish();

  // A run is complete with all its files or not at all: each is written to its temp file
  // first, and only then are they renamed into place.
  std::vector<model::OutputFile> files;
  files.emplace_back(out, inputs).write(model::qa_jsonl_text(res.records));
  if (!stats_md.empty()) {
    files.emplace_back(stats_md, inputs).write(model::qa_stats_markdown(res.stats));
    files.emplace_back(outputs[2], inputs).write(model::qa_stats_json(res.stats));
  }
  for (auto& f : files) f.commit();
  long per_task[model::kNumTasks] = {};
  for (const auto& r : res.records) ++per_task[static_cast<int>(r.task)];
  std::printf("qa: %zu records from %ld keyframes -> %s (", res.records.size(), res.stats.keyframes, out.c_str());
  for (int t = 0; t < model::kNumTasks; ++t)
    std::printf("%s%s %ld", t ? ", " : "", model::task_name(static_cast<model::Task>(t)), per_task[t]);
  std::printf(")\n");
  return 0;
}

}  // namespace app
