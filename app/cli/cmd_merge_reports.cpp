// `spatiallidar merge-reports`: the n shard reports of `eval --shard i/n` -> the report and
// tables of the unsharded run (model/analysis/report_merge.h).
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "model/analysis/report_merge.h"
#include "model/io/parsers.h"
#include "model/input_file.h"
#include "model/output_file.h"

namespace app {

int cmd_merge_reports(int argc, char** argv) {
  Args a(argc, argv,
         "usage: spatiallidar merge-reports --out merged.json [options] shard0.json shard1.json ...\n"
         "Combines the reports of `eval --shard i/n` (i = 0..n-1, any order) into the report of the\n"
         "unsharded run: the same counts, accuracies, failure taxonomy, PRL ceiling, mean errors and\n"
         "medians. Latency and memory are listed per shard. Refuses shards of different runs, a shard\n"
         "given twice and a missing shard.\n",
         {opt::out.with_help("the merged report (JSON) to write"), opt::md.with_help("the merged tables as Markdown")},
         "SHARD");
  if (a.answered_help()) return 0;
  const std::string out = a.required("out");
  const std::string md_path = a.get("md", "");
  const std::vector<std::string>& paths = a.positional();
  if (paths.empty()) throw UsageError("give the shard reports to merge (eval --shard i/n --out ...)");
  std::vector<std::string> outputs{out};
  if (!md_path.empty()) outputs.push_back(md_path);
  model::check_outputs(outputs, paths);
  std::vector<model::EvalReport> shards;
  for (const std::string& p : paths) shards.push_back(model::shard_report_from_json(model::read_file(p), p));
  const model::EvalReport merged = model::merge_shard_reports(shards, paths);
  const std::string tables = model::report_tables(merged);
  std::printf("%s", tables.c_str());
  model::write_output(out, model::report_to_json(merged) + "\n", paths);
  if (!md_path.empty()) model::write_output(md_path, tables, paths);
  return 0;
}

}  // namespace app
