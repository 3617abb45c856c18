// `spatiallidar check-traces`: every problem of a traces file, one line each, as
// `file:line: field: what was expected` (docs/traces.md), and a non-zero exit when there is one.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/dataset_args.h"
#include "model/analysis/trace_checks.h"
#include "model/dataset.h"
#include "model/output_file.h"

namespace app {

namespace {
long line_of(const model::TraceProblem& p) {
  const auto colon = p.where.rfind(':');
  return colon == std::string::npos ? 0 : std::atol(p.where.c_str() + colon + 1);
}
std::vector<OptionDef> check_traces_options() {
  return joined(
      dataset_option_defs(opt::dataroot.with_help("dataset root: token centres and coordinates must lie inside their scan")),
      {opt::traces.with_help("the traces file to check"),
       opt::qa.with_help("QA records: every qa_id must be one of them (once)"),
       path_option("expand", "OUT", "write the records self-contained (no scan blocks) when there is no problem")});
}

}  // namespace

int cmd_check_traces(int argc, char** argv) {
  Args a(argc, argv,
         "usage: spatiallidar check-traces --traces T [options]\n"
         "Checks a traces file (docs/traces.md, formats 1 and 2): the schema and the version, every value\n"
         "finite and in range, indices and lengths, alpha and beta summing to 1, j* an argmax of s; with\n"
         "--qa that every qa_id is a record of Q (once); with --dataroot that the token centres and\n"
         "coordinates lie inside their scan. Prints each problem as file:line: field: expected, and\n"
         "exits 1 when there is one. --expand writes the file's records self-contained (no scan\n"
         "blocks) to OUT when there is no problem.\n",
         check_traces_options());
  if (a.answered_help()) return 0;
  const std::string path = a.required("traces");
  if (auto out = a.maybe("expand")) model::check_outputs({*out}, {path, a.get("qa", "")});
  model::TraceReadResult r = model::check_traces_file(path);
  std::vector<model::QaRecord> records;
  if (auto qa = a.maybe("qa")) records = model::read_qa_jsonl(*qa);
  model::Dataset ds;
  if (a.has("dataroot")) ds = model::load_dataset(dataset_options(a));
  auto more = model::check_trace_set(r.traces, r.lines, path, a.has("qa") ? &records : nullptr,
                                     a.has("dataroot") ? &ds.keyframes : nullptr);
  r.problems.insert(r.problems.end(), more.begin(), more.end());
  std::stable_sort(r.problems.begin(), r.problems.end(),
                   [](const auto& x, const auto& y) { return line_of(x) < line_of(y); });
  for (const auto& p : r.problems) std::printf("%s\n", p.message().c_str());
  if (!r.problems.empty()) {
    std::fprintf(stderr, "check-traces: %zu problems in %s (%zu of its question records are valid)\n",
                 r.problems.size(), path.c_str(), r.traces.size());
    return 1;
  }
  std::printf("check-traces: %s: %zu question records, no problems\n", path.c_str(), r.traces.size());
  if (auto out = a.maybe("expand")) {
    model::TraceWriter w(*out, {path, a.get("qa", "")}, model::TraceLayout::per_question);
    for (const auto& t : r.traces) w.add(t);
    w.commit();
  }
  return 0;
}

}  // namespace app
