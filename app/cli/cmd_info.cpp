// `spatiallidar info`: what a dataroot holds (keyframes per split, boxes per class,
// eligible boxes of docs/qa_rules.md section 1, points per scan) and every problem found.
// Fatal problems throw (exit 1 via main); skipped keyframes are listed, exit 0.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/dataset_args.h"
#include "model/dataset.h"

namespace app {
namespace {

const char* kUsage =
    "usage: spatiallidar info --dataroot D [options]\n"
    "\n"
    "Prints keyframes per split, boxes per class (and the ignored categories), eligible boxes\n"
    "(docs/qa_rules.md section 1: mapped class, num_lidar_pts >= 5, |x|,|y| <= 54 m), points per scan\n"
    "(min / median / max; reads every scan unless --no-points) and every problem found.\n"
    "Exits 1 on a fatal problem (not a dataroot, missing table, unreadable JSON); keyframes\n"
    "that were skipped are listed with the reason and do not change the exit code.\n";

std::vector<OptionDef> info_options() {
  return joined(dataset_option_defs(),
                {switch_option("no-points", "do not read the scans (no points-per-scan line, no scan checks)")});
}

constexpr int kMinPoints = 5;     // docs/qa_rules.md section 1 [paper]
constexpr double kRange = 54.0;   // docs/qa_rules.md section 1 [ours]

bool eligible(const model::Box& b) {
  return b.cls != model::ObjectClass::none && b.num_lidar_pts >= kMinPoints && std::abs(b.x) <= kRange &&
         std::abs(b.y) <= kRange;
}

}  // namespace

int cmd_info(int argc, char** argv) {
  Args args(argc, argv, kUsage, info_options());
  if (args.answered_help()) return 0;
  model::Dataset ds = model::load_dataset(dataset_options(args));

  std::printf("dataroot   %s\n", ds.dataroot.c_str());
  std::printf("format     %s", model::format_name(ds.format));
  if (!ds.version.empty()) std::printf(" (version %s)", ds.version.c_str());
  std::printf("\n");

  std::map<std::string, int> per_split;
  int per_class[model::kNumClasses] = {}, eligible_per_class[model::kNumClasses] = {};
  std::map<std::string, int> ignored;  // category -> boxes
  int boxes = 0, eligible_boxes = 0;
  for (const model::Scene& s : ds.keyframes) {
    per_split[s.split.empty() ? "(no split)" : s.split]++;
    for (const model::Box& b : s.boxes) {
      ++boxes;
      if (b.cls == model::ObjectClass::none) {
        ignored[b.category.empty() ? "(no category)" : b.category]++;
        continue;
      }
      per_class[model::class_index(b.cls)]++;
      if (eligible(b)) {
        ++eligible_boxes;
        eligible_per_class[model::class_index(b.cls)]++;
      }
    }
  }

  std::printf("\nkeyframes  %zu loaded, %d skipped\n", ds.keyframes.size(), ds.skipped_keyframes);
  for (const auto& [split, n] : per_split) std::printf("  %-12s %8d\n", split.c_str(), n);

  std::printf("\nboxes      %d (eligible %d: mapped class, num_lidar_pts >= %d, |x|,|y| <= %.0f m)\n", boxes,
              eligible_boxes, kMinPoints, kRange);
  std::printf("  %-22s %8s %8s\n", "class", "boxes", "eligible");
  for (int c = 0; c < model::kNumClasses; ++c)
    std::printf("  %-22s %8d %8d\n", std::string(model::kClassNames[c]).c_str(), per_class[c], eligible_per_class[c]);
  int ignored_total = 0;
  for (const auto& [cat, n] : ignored) ignored_total += n;
  std::printf("  %-22s %8d\n", "ignored (class none)", ignored_total);
  for (const auto& [cat, n] : ignored) std::printf("    %-36s %8d\n", cat.c_str(), n);

  std::vector<std::string> problems = ds.problems;
  if (!args.has("no-points")) {
    std::vector<size_t> counts;
    counts.reserve(ds.keyframes.size());
    for (model::Scene& s : ds.keyframes) {
      try {
        model::load_points(s);
        counts.push_back(s.points.size());
      } catch (const model::DataError& e) {
        problems.push_back(std::string(e.what()) + " (keyframe " + s.sample_token + ")");
      }
      s.points.clear();
      s.points.shrink_to_fit();
    }
    std::sort(counts.begin(), counts.end());
    if (counts.empty()) {
      std::printf("\npoints     no readable scan\n");
    } else {
      size_t n = counts.size();
      double median = n % 2 ? counts[n / 2] : 0.5 * (counts[n / 2 - 1] + counts[n / 2]);
      std::printf("\npoints     per scan over %zu scans: min %zu, median %.0f, max %zu\n", n, counts.front(), median,
                  counts.back());
    }
  }

  std::printf("\nproblems   %zu\n", problems.size());
  for (const std::string& p : problems) std::printf("  %s\n", p.c_str());
  if (ds.skipped_keyframes > 0) std::printf("skipped %d keyframes (listed above)\n", ds.skipped_keyframes);
  return 0;
}

}  // namespace app
