// `spatiallidar realism`: how close a simulated dataroot is to a real one, as ~13 one-number
// statistics (the real value against the simulated 5-95 % band), a markdown report and one
// figure of the distributions behind them.
#include <cstdio>
#include <string>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "model/analysis/realism.h"
#include "model/dataset.h"
#include "model/json_util.h"
#include "model/output_file.h"
#include "viz/headless.h"
#include "viz/realism_figure.h"

namespace app {

namespace {

const char* kUsage =
    "usage: spatiallidar realism --sim D1 --real D2 [options]\n"
    "\n"
    "Compares two worlds keyframe by keyframe: points per ring, height and intensity\n"
    "histograms, the share of points inside annotated boxes, the share of points above the\n"
    "ground (5th percentile of z per 4 m cell + 0.3 m) in no box, points per object against\n"
    "distance (car, pedestrian, barrier). Each statistic of D2 (median over its keyframes) is\n"
    "checked against the 5-95 % band of the same statistic over the keyframes of D1.\n";

std::vector<OptionDef> realism_options() {
  return {path_option("sim", "D1", "the simulated dataroot (at least 50 keyframes for a useful band)"),
          path_option("real", "D2", "the real dataroot"),
          opt::out.with_help("write the report as markdown (the table is printed either way)"),
          path_option("figure", "FILE", "draw the distributions to PNG (headless); no points are drawn"),
          int_option("max-sim", "N", "use the first N keyframes of D1 (0, the default: all)", 0, kNoUpperBound),
          opt::format.with_help("layout of D1 (default nuscenes)").renamed("sim-format"),
          opt::format.with_help("layout of D2 (default nuscenes)").renamed("real-format")};
}

std::vector<model::KeyframeRealism> measure_all(const std::string& root, const std::string& format, long max_n) {
  model::LoadOptions lo;
  lo.dataroot = root;
  lo.format = model::parse_format(format);
  model::Dataset ds = model::load_dataset(lo);
  if (ds.keyframes.empty()) throw model::DataError(root + ": no keyframes to measure");
  std::vector<model::KeyframeRealism> out;
  for (auto& s : ds.keyframes) {
    if (max_n > 0 && static_cast<long>(out.size()) >= max_n) break;
    model::load_points(s);
    if (s.points.empty()) {
      std::fprintf(stderr, "realism: %s: sample %s has no points; skipped\n", root.c_str(), s.sample_token.c_str());
      continue;
    }
    out.push_back(model::measure_keyframe_realism(s));
    s.points.clear();
    s.points.shrink_to_fit();
  }
  if (out.empty()) throw model::DataError(root + ": every keyframe is empty");
  return out;
}

}  // namespace

int cmd_realism(int argc, char** argv) {
  Args args(argc, argv, kUsage, realism_options());
  if (args.answered_help()) return 0;
  const std::string sim_root = args.required("sim"), real_root = args.required("real");
  const long max_sim = args.get_int("max-sim", 0);
  const auto sim = measure_all(sim_root, args.get("sim-format", "nuscenes"), max_sim);
  const auto real = measure_all(real_root, args.get("real-format", "nuscenes"), 0);
  if (sim.size() < 50)
    std::fprintf(stderr, "realism: warning: only %zu simulated keyframes (the band needs at least 50)\n", sim.size());
  const model::RealismReport report = model::compare_realism(sim, real);
  const std::string md = model::realism_markdown(report, sim_root, real_root);
  std::printf("%s", md.c_str());
  if (args.has("out")) model::write_output(args.required("out"), md);
  if (args.has("figure")) {
    const viz::Figure fig = viz::build_realism_figure(report, 1400, 1000, "Realism");
    viz::HeadlessRenderer r(fig.width, fig.height);
    viz::write_png(args.required("figure"), r.render(fig));
  }
  return 0;
}

}  // namespace app
