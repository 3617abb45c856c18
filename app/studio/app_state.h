// Everything the studio's UI shows and edits, in plain structs owned by one AppState
// (no function-local statics): open data, selection, triage view, canvas views and layers,
// the measuring tool, the live model and the annotation inputs.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/bev_view.h"
#include "app/studio/file_browser.h"
#include "app/studio/live_worker.h"
#include "app/studio/point_colouring.h"
#include "app/studio/recent_files.h"
#include "app/studio/studio_args.h"
#include "app/studio/studio_data.h"
#include "app/studio/ui_layout.h"
#include "app/studio/ui_map.h"
#include "viz/figure.h"
#include "viz/figure_layout.h"
#include "model/analysis/error_histogram.h"
#include "model/analysis/triage_table.h"

struct ImDrawList;

namespace viz {
class GlRenderer;
}

namespace app {

class AnnotationBridge;  // annotation_bridge.h: the journaled label store of the open QA file

// Number keys 1..7 toggle these in order; 8 cycles the point colouring.
struct Layers {
  bool points = true;
  bool boxes = true;
  bool proposals = true;  // p_j sized and shaded by alpha_j, seeds o_j, j*
  bool n_ref = true;      // N_ref coloured by beta_i, p~
  bool arrows = true;     // relation steps reference -> intermediate -> target
  bool pred_truth = true; // p^ vs the true centre, predicted vs true class
  bool error_rings = true;// the hit radii around the true centre
  bool range_rings = true;// every 20 m around the ego (no key)
  bool hops = true;       // where each retrieval hop landed, for a model that writes hops (no key)
  bool objectness = false;// the points the objectness seed gate calls object-like (no key)
  viz::PointColoring colour = viz::PointColoring::height;
  bool shared_scale = false;  // one colour range for every sample (else per sample)
};
constexpr int kNumLayerToggles = 7;
const char* layer_name(int index);       // "points", "boxes", ...
const char* layer_help(int index);       // what the layer draws, in a sentence (its tooltip)
bool& layer_flag(Layers& l, int index);  // index 0..6

// One BEV canvas (two in the comparison view, sharing one view): its viz::Panel, rebuilt
// when its inputs change, and what the draw callback needs to render it mid-frame.
struct CanvasRender {
  viz::Panel panel;
  uint64_t key = 0;
  bool built = false;
  viz::GlRenderer* renderer = nullptr;
  viz::PixelRect rect;  // framebuffer pixels, y down
  int fb_w = 0, fb_h = 0;
  BevView view;         // this canvas' rect with the shared centre and scale
};

enum class Tool { inspect, measure, pick_target };

struct MeasureState {
  int clicks = 0;                          // 0, 1 or 2 points placed
  std::array<double, 2> a{}, b{};
};

struct HoverInfo {
  bool valid = false;
  double x = 0, y = 0;
  std::string box_text, token_text, proposal_text, beta_text;
};

struct TriageState {
  // One row per record and side (rebuilt when data, traces or labels change); side A's rows
  // drive the filter and the sort, side B's are shown beside them when comparing.
  std::array<std::vector<model::TriageRow>, 2> side_rows;
  const std::vector<model::TriageRow>& rows() const { return side_rows[0]; }
  std::vector<int> view;               // indices into rows after filter + sort
  std::array<std::vector<model::FailureAnalysis>, 2> analyses;
  std::array<std::vector<std::optional<double>>, 2> errors;
  model::TriageFilter filter;
  model::TriageSort sort;
  model::ErrorHistogram histogram;     // side A's errors
  model::ErrorHistogram difference;    // comparing: error B - error A per row
  std::vector<std::optional<double>> differences;  // per row, error B - error A
  int a_right_b_wrong = 0, a_wrong_b_right = 0;  // comparing: over the rows shown without that filter
  std::array<model::FailureCounts, 2> counts;
  int selected_bar = -1, selected_difference_bar = -1;
  // Edit buffers of the filter widgets.
  int task_combo = 0, class_combo = 0, relation_combo = 0, correct_combo = 0, label_combo = 0, compare_combo = 0;
  bool error_above_on = false;
  float error_above = 1.0f;
  std::string text;
  bool dirty = true;  // rows need rebuilding
  bool view_dirty = true;
  bool scroll_to_selected = false;
  bool error_range_active() const { return filter.error_range.has_value(); }
};

// One side of the comparison (A = 0, B = 1): its traces file, its live source (a checkpoint or
// a backend, on its worker thread) and the last live answer of that source.
struct Side {
  TraceSet traces;
  std::unique_ptr<LiveWorker> worker;  // null: nothing runs live on this side
  std::optional<model::Trace> live;  // last live answer (overrides the file's trace)
  std::string live_for;              // record id it answers ("" = a typed question)
  std::string error;
  LiveAnswer timing;                 // times of the last live answer
};
constexpr int kNumSides = 2;
const char* side_name(int side);  // "A", "B"

struct LiveState {
  std::string question;
  std::vector<std::string> unknown_words; // named when a typed question is refused
  bool compare = false;  // side-by-side canvases with one shared view
};

struct AnnotateInputs {
  int status_combo = 0;
  std::string note;
  std::string question;
  int class_combo = 0;
  std::string loaded_for;  // record id the buffers were filled from
  std::vector<std::string> rule_violations;
  std::string message;
  std::string export_path;  // where Export writes; "" = <qa file>.corrected.jsonl
};

struct FileInputs {
  bool open = false;  // the Open panel is shown
  std::string dataroot, qa;
  std::array<std::string, kNumSides> checkpoint, traces;  // per side
  // The browser under the path fields: which field it fills (null = closed) and what it shows.
  std::string* browse_field = nullptr;
  bool browse_folders = false;  // the field takes a folder (a dataroot): "Use this folder"
  std::vector<std::string> browse_suffixes;
  FolderListing browse;
};

struct FrameStats {
  std::vector<double> frame_ms;
};

struct AppState {
  StudioArgs args;
  StudioData data;
  Layout layout = Layout::triage;
  int selected = -1;  // index into data.records
  Layers layers;
  BevView view;       // shared by both canvases
  bool fit_requested = true;
  CanvasRender canvas[2];
  const ImDrawList* canvas_draw_list = nullptr;  // this frame's canvas window list (UiComposer)
  viz::GlRenderer* renderer = nullptr;  // owned by the window / headless runner
  Tool tool = Tool::inspect;
  MeasureState measure;
  HoverInfo hover;
  TriageState triage;
  std::array<Side, kNumSides> sides;
  LiveState live;
  AnnotateInputs annotate;
  FileInputs files;
  RecentFiles recent;
  std::string recent_path;
  std::unique_ptr<AnnotationBridge> labels;
  // Why the open QA file's labels cannot be edited ("" = they can, or none is open): its journal
  // is held by another studio, or cannot be created or read. The records are then shown as the
  // file holds them, without the journal's changes, and nothing is written.
  std::string labels_readonly;
  std::array<PanelSplit, 3> splits;  // per Layout: where the user dragged the splitters
  std::string status;      // one line in the toolbar: last action or error
  std::vector<std::string> startup_log;  // what init_state opened, one line each
  bool startup_failed = false;           // a file, backend or live answer asked for on the command line failed
  bool headless = false;
  UiMap ui_map;            // widget rectangles of this frame (--ui-map)
  // Key presses queued by the window's key callback: ImGui 1.86 samples key state once per
  // frame, so a press and release between two frames would otherwise be lost.
  struct KeyPress {
    int key = 0;  // GLFW key code (letters and digits = upper-case ASCII)
    bool ctrl = false, shift = false;
  };
  std::vector<KeyPress> key_presses;
  int frame = 0;
  bool quit_requested = false;  // Ctrl+Q: the window closes after this frame

  AppState();
  ~AppState();
};

}  // namespace app
