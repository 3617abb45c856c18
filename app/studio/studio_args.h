// Command line of `spatiallidar-studio`: what to open and, for the headless path,
// what to render. Parsed with app::Args so --help and unknown flags behave like the CLI.
#pragma once

#include <array>

#include <string>
#include <vector>

namespace app {

enum class Layout { triage, live, annotate };

const char* layout_name(Layout l);
// Every layout by name, in the order of Layout: the choices of --layout.
const std::vector<std::string>& layout_names();
// One of layout_names(); throws UsageError otherwise.
Layout layout_from_name(const std::string& name);

// Command-line names of the canvas layers, in the order of the number keys 1..7.
constexpr const char* kLayerKeys[7] = {"points", "boxes", "proposals", "n_ref", "arrows", "pred_truth", "rings"};
// The layers --layers also names that have no number key.
constexpr const char* kHopsLayerKey = "hops";
constexpr const char* kObjectnessLayerKey = "objectness";

struct StudioArgs {
  std::string dataroot, version, qa;
  std::array<std::string, 2> checkpoint, traces;  // side A (--checkpoint, --traces) and B (--checkpoint-b, ...)
  std::array<std::string, 2> backend;             // a backend command per side (--backend, --backend-b)
  double backend_timeout = 30;                    // s, per backend request
  std::string screenshot;  // non-empty: render one frame headless to this PNG and exit
  std::string select;      // QA id to select at start
  Layout layout = Layout::triage;
  std::string colour;    // initial point colouring: height | intensity | a_i | beta ("" = height)
  int width = 1280, height = 800;
  int bench_frames = 0;  // > 0: draw this many frames and print frame-time statistics
  int bench_sweeps = 1;  // aggregated sweeps for the benchmark (copies of the scan)
  int frames = 0;        // > 0: quit after this many frames (tests)
  std::string ui_map;    // non-empty: write widget rectangles here (scripted GUI tests)
  std::string layers;     // "" = the default layers (all but objectness); else the comma-separated
                          // kLayerKeys shown ("none": none)
  bool live = false;      // run checkpoint A (and B) on the selected record at start-up
  std::string ask;        // non-empty: ask checkpoint A (and B) this question at start-up
  std::string redraw = "auto";  // auto | full | offscreen | preserved (see ui_composer.h)
  bool no_cache = false;   // --no-cache: parse every file, write nothing to the cache folder
  bool help = false;
  std::string usage;
};

// Throws UsageError for a bad flag or value.
StudioArgs parse_studio_args(int argc, char** argv);

}  // namespace app
