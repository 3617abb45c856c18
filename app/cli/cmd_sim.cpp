// `spatiallidar sim`: writes a simulated nuScenes-layout dataroot (v1.0-sim).
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "model/progress.h"
#include "model/sim/simulator.h"

namespace app {

namespace {

const char* kUsage =
    "usage: spatiallidar sim --out DIR [options]\n"
    "\n"
    "Simulates N procedural urban scenes of K keyframes each (0.5 s apart) seen by a 32-beam\n"
    "LIDAR_TOP model and writes them as a nuScenes-layout dataroot: DIR/v1.0-sim/*.json,\n"
    "DIR/samples/LIDAR_TOP/*.pcd.bin, DIR/lidarseg/v1.0-sim/*_lidarseg.bin and\n"
    "DIR/v1.0-sim/split.json (train/val by scene). The output is identical for the same seed.\n";

std::vector<OptionDef> sim_options() {
  return {opt::out.with_help("output dataroot (must be empty or missing unless --force)", "DIR"),
          int_option("scenes", "N", "number of scenes (default 10)", 1, 100000),
          int_option("frames", "K", "keyframes per scene (default 10)", 1, 10000),
          opt::seed.with_help("random seed (default 1)"),
          real_option("val-fraction", "F", "share of scenes in the val split (default 0.2)", 0, 1),
          switch_option("force", "write into a non-empty DIR, replacing an earlier simulation there"),
          opt::quiet.with_help("no progress on stderr")};
}

}  // namespace

int cmd_sim(int argc, char** argv) {
  Args args(argc, argv, kUsage, sim_options());
  if (args.answered_help()) return 0;
  model::SimOptions o;
  o.out_dir = args.required("out");
  o.scenes = static_cast<int>(args.get_int("scenes", 10));
  o.frames = static_cast<int>(args.get_int("frames", 10));
  o.seed = static_cast<uint64_t>(args.get_int("seed", 1));
  o.val_fraction = args.get_double("val-fraction", 0.2);
  o.force = args.has("force");
  model::Progress bar("sim", int64_t{o.scenes} * o.frames, "keyframes",
                      !args.has("quiet") && model::Progress::stderr_is_terminal());
  const model::SimSummary sum = model::simulate_dataset(o, [&](int done, int) { bar.update(done); });
  bar.finish();
  std::printf("wrote %s: %d scenes (%zu train, %zu val), %d keyframes, %d boxes, %.0f points per scan\n",
              o.out_dir.c_str(), sum.scenes, sum.train.size(), sum.val.size(), sum.keyframes, sum.boxes,
              sum.keyframes ? static_cast<double>(sum.points) / sum.keyframes : 0.0);
  return 0;
}

}  // namespace app
