#include "app/studio/studio_ui.h"

#include <imgui.h>

#include <filesystem>

#include "app/studio/panels.h"
#include "app/studio/studio_actions.h"
#include "app/studio/ui_layout.h"

namespace app {

namespace {
constexpr const char* kLayerNames[kNumLayerToggles] = {"points", "boxes", "proposals", "N_ref",
                                                       "arrows", "pred/truth", "rings"};
constexpr const char* kLayerHelp[kNumLayerToggles] = {
    "The scan's points, coloured as the colour menu (key 8) says.",
    "The annotated boxes: the question's target, reference and intermediate in their roles' colours, the "
    "others by class.",
    "PRL's proposals: each centre p_j sized and coloured by its attention alpha_j, joined to its seed o_j.",
    "N_ref: the point tokens within r_agg of the retrieved proposal's centre p_j*, coloured by beta_i.",
    "The question's relations, one arrow from the object each step names to the next.",
    "The truth (a plus) and the model's p^ (a star), with the coarse p~ (a diamond).",
    "Circles of 0.5, 1 and 2 m around the truth: the three hit radii of the metrics.",
};
}  // namespace

const char* layer_help(int index) { return index >= 0 && index < kNumLayerToggles ? kLayerHelp[index] : ""; }

const char* layer_name(int index) { return index >= 0 && index < kNumLayerToggles ? kLayerNames[index] : "?"; }

bool& layer_flag(Layers& l, int index) {
  switch (index) {
    case 0: return l.points;
    case 1: return l.boxes;
    case 2: return l.proposals;
    case 3: return l.n_ref;
    case 4: return l.arrows;
    case 5: return l.pred_truth;
    default: return l.error_rings;
  }
}

void setup_imgui_style() {
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // fixed layout: nothing to remember between runs
  const char* font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  if (std::filesystem::exists(font)) io.Fonts->AddFontFromFileTTF(font, 15.0f);
  ImGui::StyleColorsLight();
  ImGuiStyle& st = ImGui::GetStyle();
  st.WindowRounding = 0;
  st.FrameRounding = 3;
  st.WindowBorderSize = 1;
  st.ItemSpacing = {6, 4};
  st.FramePadding = {5, 3};
}

void handle_keys(AppState& s) {
  std::vector<AppState::KeyPress> presses;
  presses.swap(s.key_presses);
  if (ImGui::GetIO().WantTextInput) return;  // typing in a field is not a shortcut
  constexpr int kEscape = 256;               // GLFW_KEY_ESCAPE
  for (const auto& k : presses) {
    if (k.ctrl) {
      if (k.key == 'Z') k.shift ? redo_action(s) : undo_action(s);
      if (k.key == 'Q') s.quit_requested = true;
      continue;
    }
    if (k.key == 'J') select_relative(s, +1);
    if (k.key == 'K') select_relative(s, -1);
    if (k.key == 'F') s.fit_requested = true;
    if (k.key == 'M') {
      s.tool = s.tool == Tool::measure ? Tool::inspect : Tool::measure;
      s.measure.clicks = 0;
    }
    if (k.key == kEscape) {
      s.tool = Tool::inspect;
      s.measure.clicks = 0;
    }
    if (k.key >= '1' && k.key < '1' + kNumLayerToggles) {
      bool& flag = layer_flag(s.layers, k.key - '1');
      flag = !flag;
    }
    if (k.key == '8')
      s.layers.colour = static_cast<viz::PointColoring>((static_cast<int>(s.layers.colour) + 1) % viz::kNumPointColorings);
  }
}

void release_gpu_resources(AppState& s) {
  for (auto& c : s.canvas) c.renderer = nullptr;  // the renderer owns every GL object the canvas uses
}

void draw_frame(AppState& s, float width, float height) {
  s.ui_map.clear();
  s.canvas_draw_list = nullptr;
  if (!s.headless) handle_keys(s);
  poll_live(s);
  if (s.triage.dirty) refresh_triage(s);
  const UiLayout l = compute_layout(s.layout, width, height, s.splits[static_cast<int>(s.layout)]);
  draw_toolbar(s, l.toolbar);
  draw_triage_panel(s, l.left);
  draw_canvas_panel(s, l.canvas);
  switch (s.layout) {
    case Layout::triage: draw_record_panel(s, l.right); break;
    case Layout::live: draw_live_panel(s, l.right); break;
    case Layout::annotate: draw_annotate_panel(s, l.right); break;
  }
  draw_splitters(s, l);
  draw_files_panel(s, {0, 0, width, height});
  s.ui_map.note("canvas", l.canvas);
  if (!s.args.ui_map.empty()) write_ui_map(s.args.ui_map, s.ui_map, s.frame);
  ++s.frame;
}

}  // namespace app
