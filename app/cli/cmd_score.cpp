// `spatiallidar score`: the paper's tables, the failure taxonomy and the PRL ceiling for a
// traces file, by the same code that `eval` reports with (model/analysis/eval_report.h).
#include <cstdio>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/dataset_args.h"
#include "model/analysis/eval_report.h"
#include "model/dataset.h"
#include "model/output_file.h"

namespace app {

namespace {

std::vector<OptionDef> score_options() {
  return joined(dataset_option_defs(opt::dataroot.with_help("dataset root: the failure taxonomy takes the target boxes")),
                {opt::traces.with_help("the traces to score (docs/traces.md)"), opt::qa.with_help("their QA records"),
                 opt::out.with_help("the report (JSON) to write"), opt::md,
                 opt::split.with_help("which records to score (default all)")});
}

}  // namespace

int cmd_score(int argc, char** argv) {
  Args a(argc, argv,
         "usage: spatiallidar score --traces T --qa Q --out report.json [options]\n"
         "Scores any model's traces (docs/traces.md) against their QA records: accuracy within 0.5/1/2 m,\n"
         "exact match, the failure taxonomy and the PRL ceiling, the same tables `eval` prints. With\n"
         "--dataroot the taxonomy takes the target boxes (as eval does); without, the 2 m rule around the\n"
         "target centre. Latency comes from the traces' timing_ms. --split (default all) picks records.\n",
         score_options());
  if (a.answered_help()) return 0;
  model::ScoreOptions opt;
  opt.split = a.get("split", "all");
  const std::string traces_path = a.required("traces");
  const std::string qa_path = a.required("qa");
  std::vector<std::string> outputs{a.required("out")};
  if (auto md = a.maybe("md")) outputs.push_back(*md);
  std::vector<std::string> inputs{traces_path, qa_path};
  model::check_outputs(outputs, inputs);
  const auto traces = model::read_traces_jsonl(traces_path);
  const auto records = model::read_qa_jsonl(qa_path);
  model::Dataset ds;
  if (a.has("dataroot")) {
    ds = model::load_dataset(dataset_options(a));
    const auto more = model::dataset_inputs(ds);
    inputs.insert(inputs.end(), more.begin(), more.end());
  }
  const auto rep = model::score_traces(traces, records, ds.keyframes, opt, traces_path);
  const std::string tables = model::report_tables(rep);
  std::printf("%s", tables.c_str());
  if (rep.queries == 0) throw std::runtime_error(traces_path + ": no trace answers a record of split '" + opt.split + "'");
  model::write_output(outputs[0], model::report_to_json(rep) + "\n", inputs);
  if (outputs.size() > 1) model::write_output(outputs[1], tables, inputs);
  return 0;
}

}  // namespace app
