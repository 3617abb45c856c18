// `spatiallidar export-vtp`: a scan (and the trace of one of its records) as VTK .vtp for
// ParaView: point arrays height, intensity, a_i, beta_i; proposals with alpha; boxes as lines.
#include <cstdio>
#include <string>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/dataset_args.h"
#include "model/dataset.h"
#include "model/output_file.h"
#include "model/trace.h"
#ifdef SL_HAVE_VTK
#include "viz/figure_builders.h"
#include "viz/vtp_export.h"
#endif

namespace app {
namespace {

const char* kUsage =
    "usage: spatiallidar export-vtp --dataroot D --sample TOKEN --out scan.vtp [options]\n"
    "\n"
    "Writes one VTK XML PolyData file that ParaView opens: the scan points (kind 0), the\n"
    "point tokens c_i (kind 1), proposal centres p_j (kind 2) and seeds o_j (kind 3) as\n"
    "vertices with the arrays height, intensity, a_i, beta_i, alpha; the boxes as lines\n"
    "(12 edges and a heading tick each; cell arrays box_class, box_index).\n";

std::vector<OptionDef> export_vtp_options() {
  return joined(dataset_option_defs(), {
          opt::sample.with_help("the keyframe (default: the trace's sample, else the first keyframe)"),
          opt::traces.with_help("traces JSONL (docs/traces.md) holding the trace of record --id"),
          text_option("id", "ID", "the QA id whose trace to attach (with --traces)"),
          opt::out.with_help("the .vtp to write")});
}

}  // namespace

int cmd_export_vtp(int argc, char** argv) {
  Args args(argc, argv, kUsage, export_vtp_options());
  if (args.answered_help()) return 0;
  if (args.has("traces") != args.has("id")) throw UsageError("--traces and --id go together");
  const std::string out = args.required("out");
#ifndef SL_HAVE_VTK
  throw UsageError("export-vtp needs a build with VTK (libvtk9-dev, scripts/setup.sh)");
#else
  const model::LoadOptions lo = dataset_options(args);
  model::Dataset ds = model::load_dataset(lo);
  if (ds.keyframes.empty()) throw model::DataError(lo.dataroot + ": no keyframes");

  std::vector<model::Trace> traces;
  const model::Trace* trace = nullptr;
  if (args.has("traces")) {
    traces = model::read_traces_jsonl(args.required("traces"));
    for (const auto& t : traces)
      if (t.qa_id == args.required("id")) trace = &t;
    if (!trace)
      throw model::DataError(args.required("traces") + ": no trace for id '" + args.required("id") + "' (" +
                             std::to_string(traces.size()) + " traces)");
  }
  std::string token = args.get("sample", "");
  if (token.empty() && trace) token = trace->qa_id.substr(0, trace->qa_id.find('/'));
  const model::Scene* found = token.empty() ? &ds.keyframes[0] : nullptr;
  for (const auto& s : ds.keyframes)
    if (s.sample_token == token) found = &s;
  if (!found)
    throw model::DataError(lo.dataroot + ": sample token '" + token + "' is not a keyframe (" +
                           std::to_string(ds.keyframes.size()) + " keyframes)");
  std::vector<std::string> inputs = model::dataset_inputs(ds);
  if (args.has("traces")) inputs.push_back(args.required("traces"));
  model::check_outputs({out}, inputs);
  model::Scene scene = *found;
  model::load_points(scene);
  if (trace) {
    try {
      viz::check_trace(*trace, scene, nullptr);
    } catch (const std::invalid_argument& e) {
      throw model::DataError(args.required("traces") + ": " + e.what());
    }
  }
  const viz::VtpStats st = viz::export_vtp(out, scene, trace);
  std::printf("wrote %s: %ld scan points, %ld point tokens, %ld proposals, %ld box edges\n", out.c_str(),
              st.scan_points, st.tokens, st.proposals, st.box_lines);
  return 0;
#endif
}

}  // namespace app
