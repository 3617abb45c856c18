#include "app/studio/studio_args.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "app/cli/args.h"
#include "model/text.h"

namespace app {

namespace {

constexpr const char* kUsage =
    "usage: spatiallidar-studio [options]\n"
    "  Desktop debugger and annotation tool for SpatialLiDAR-QA. A backend (--backend,\n"
    "  docs/backend.md) is started on the same dataroot, e.g.\n"
    "  --backend \"spatiallidar serve --checkpoint C --dataroot D\"; the Live panel's Restart\n"
    "  backend starts one again after it was stopped.\n";

// "points, boxes, ..., rings, hops": every name --layers takes besides "none".
std::string layer_key_list() {
  std::string s;
  for (const char* k : kLayerKeys) s += std::string(k) + ", ";
  return s + kHopsLayerKey + ", " + kObjectnessLayerKey;
}

// The studio's flags: the dataset, QA, checkpoint and traces ones are the CLI's (app::opt).
std::vector<OptionDef> studio_options() {
  return {
      opt::dataroot,
      opt::version,
      opt::qa,
      opt::checkpoint.with_help("side A's live model"),
      opt::checkpoint.renamed("checkpoint-b").with_help("side B's live model"),
      opt::traces.with_help("side A's traces (docs/traces.md)"),
      opt::traces.renamed("traces-b").with_help("side B's traces"),
      text_option("backend", "CMD", "run CMD (through /bin/sh -c) as side A's live model instead of a checkpoint"),
      text_option("backend-b", "CMD", "the same for side B"),
      real_option("backend-timeout", "S",
                  "seconds a backend has for each request (default 30); then it is stopped", 0, 86400, true, false),
      path_option("screenshot", "FILE", "render the whole UI once through OSMesa (no display needed) and exit"),
      text_option("select", "ID", "the QA record selected at start"),
      choice_option("layout", "the panels' layout (default triage)", layout_names()),
      text_option("size", "WxH", "window size, from 320x240 to 8192x8192 (default 1280x800)"),
      choice_option("colour", "initial point colouring (default height)", {"height", "intensity", "a_i", "beta"}),
      int_option("bench-frames", "N", "draw N frames with every layer on and print the median frame time", 0, 1e6),
      int_option("bench-sweeps", "K", "aggregate K copies of the scan for the benchmark (default 1)", 1, 50),
      int_option("frames", "N", "quit after N frames (scripted runs; 0 = run until closed)", 0, 1e9),
      path_option("ui-map", "FILE", "write the rectangles of the main widgets as JSON (scripted GUI tests)"),
      text_option("layers", "L1,L2,...",
                  "canvas layers shown at start: " + layer_key_list() + ", or none (default: all but objectness)"),
      switch_option("live", "run the checkpoint(s) on the selected record at start-up (as the Live panel's "
                            "button does) and print the answer"),
      text_option("ask", "Q", "ask the checkpoint(s) the question Q about the shown scan at start-up"),
      choice_option("redraw",
                    "full: draw the whole UI every frame; else only the canvas when nothing else changed, in a "
                    "window that keeps its back buffer (preserved) or in an offscreen copy (offscreen); auto "
                    "(default) picks one of those two",
                    {"auto", "full", "offscreen", "preserved"}),
      switch_option("no-cache", "neither read nor write the parsed tables and trace summaries kept in "
                                "$XDG_CACHE_HOME/spatiallidar (else ~/.cache/spatiallidar)")};
}

void parse_size(const std::string& s, int& w, int& h) {
  int a = 0, b = 0;
  char x = 0;
  if (std::sscanf(s.c_str(), "%d%c%d", &a, &x, &b) != 3 || (x != 'x' && x != 'X') || a < 320 || b < 240 ||
      a > 8192 || b > 8192)
    throw UsageError("--size: expected WxH with 320x240 <= size <= 8192x8192, got '" + s + "'");
  w = a;
  h = b;
}

}  // namespace

const char* layout_name(Layout l) {
  switch (l) {
    case Layout::triage: return "triage";
    case Layout::live: return "live";
    case Layout::annotate: return "annotate";
  }
  return "triage";
}

const std::vector<std::string>& layout_names() {
  static const std::vector<std::string> names{layout_name(Layout::triage), layout_name(Layout::live),
                                              layout_name(Layout::annotate)};
  return names;
}

Layout layout_from_name(const std::string& name) {
  const auto& names = layout_names();
  for (size_t i = 0; i < names.size(); ++i)
    if (name == names[i]) return static_cast<Layout>(i);
  throw UsageError("--layout: expected " + model::join_alternatives(names) + ", got '" + name + "'");
}

StudioArgs parse_studio_args(int argc, char** argv) {
  // app::Args skips argv[0] like a subcommand's argv; hand it the program name too.
  Args args(argc - 1, argv + 1, kUsage, studio_options());
  StudioArgs s;
  s.usage = args.usage();
  s.help = args.help();
  if (s.help) return s;
  s.dataroot = args.get("dataroot", "");
  s.version = args.get("version", "");
  s.qa = args.get("qa", "");
  s.checkpoint = {args.get("checkpoint", ""), args.get("checkpoint-b", "")};
  s.traces = {args.get("traces", ""), args.get("traces-b", "")};
  s.backend = {args.get("backend", ""), args.get("backend-b", "")};
  for (int side = 0; side < 2; ++side) {
    const char* flag = side == 0 ? "backend" : "backend-b";
    if (args.has(flag) && s.backend[side].find_first_not_of(" \t") == std::string::npos)
      throw UsageError(std::string("--") + flag + ": expected a command");
    if (!s.backend[side].empty() && !s.checkpoint[side].empty())
      throw UsageError(std::string("--") + flag + " and --checkpoint" + (side ? "-b" : "") +
                       ": one live model per side, got both");
  }
  s.backend_timeout = args.get_double("backend-timeout", 30);
  s.screenshot = args.get("screenshot", "");
  s.select = args.get("select", "");
  s.layout = layout_from_name(args.get("layout", "triage"));
  if (args.has("size")) parse_size(args.get("size", ""), s.width, s.height);
  s.bench_frames = static_cast<int>(args.get_int("bench-frames", 0));
  s.bench_sweeps = static_cast<int>(args.get_int("bench-sweeps", 1));
  s.frames = static_cast<int>(args.get_int("frames", 0));
  s.ui_map = args.get("ui-map", "");
  s.colour = args.get("colour", "");
  s.layers = args.get("layers", "");
  if (args.has("layers")) {
    size_t a = 0;
    while (a <= s.layers.size()) {
      const size_t b = std::min(s.layers.find(',', a), s.layers.size());
      const std::string key = s.layers.substr(a, b - a);
      bool known = key == "none" || key == kHopsLayerKey || key == kObjectnessLayerKey;
      for (const char* k : kLayerKeys) known = known || key == k;
      if (!known)
        throw UsageError("--layers: unknown layer '" + key + "' (" + layer_key_list() + ", none)");
      a = b + 1;
    }
  }
  s.live = args.has("live");
  s.no_cache = args.has("no-cache");
  s.ask = args.get("ask", "");
  if (args.has("ask") && s.ask.empty()) throw UsageError("--ask: expected a question");
  s.redraw = args.get("redraw", "auto");
  return s;
}

}  // namespace app
