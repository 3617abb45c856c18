// The toolbar: Open..., the three layouts, the layer toggles (number keys), the colouring,
// the tools, undo / redo, and one status line.
#include <imgui.h>

#include <cstdarg>
#include <cstdio>

#include "app/studio/annotation_bridge.h"
#include "app/studio/panels.h"
#include "app/studio/studio_actions.h"

namespace app {

namespace {
void text_wrapped_v(const ImVec4& colour, const char* fmt, va_list args) {
  char buf[2048];
  std::vsnprintf(buf, sizeof buf, fmt, args);
  ImGui::PushStyleColor(ImGuiCol_Text, colour);
  ImGui::TextWrapped("%s", buf);
  ImGui::PopStyleColor();
}
}  // namespace

void text_wrapped_colored(const ImVec4& colour, const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  text_wrapped_v(colour, fmt, args);
  va_end(args);
}

void text_wrapped_disabled(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  text_wrapped_v(ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled), fmt, args);
  va_end(args);
}

bool begin_fixed_window(const char* name, const ScreenRect& r, bool padding) {
  ImGui::SetNextWindowPos({r.x, r.y}, ImGuiCond_Always);
  ImGui::SetNextWindowSize({r.w, r.h}, ImGuiCond_Always);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (!padding) ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {0, 0});
  const bool open = ImGui::Begin(name, nullptr,
                                 flags | (padding ? 0 : ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar |
                                                            ImGuiWindowFlags_NoScrollWithMouse |
                                                            ImGuiWindowFlags_NoBackground));
  if (!padding) ImGui::PopStyleVar();
  return open;
}

void draw_toolbar(AppState& s, const ScreenRect& r) {
  ImGui::SetNextWindowPos({r.x, r.y}, ImGuiCond_Always);
  ImGui::SetNextWindowSize({r.w, r.h}, ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {6, 5});
  ImGui::Begin("##toolbar", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::PopStyleVar();
  if (ImGui::Button("Open...")) s.files.open = !s.files.open;
  s.ui_map.note_last_item("open_files");
  ImGui::SameLine();
  const Layout layouts[] = {Layout::triage, Layout::live, Layout::annotate};
  const char* names[] = {"Triage", "Live model", "Annotate"};
  for (int i = 0; i < 3; ++i) {
    ImGui::SameLine();
    const bool on = s.layout == layouts[i];
    if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::Button(names[i])) s.layout = layouts[i];
    s.ui_map.note_last_item(std::string("layout_") + layout_name(layouts[i]));
    if (on) ImGui::PopStyleColor();
  }
  ImGui::SameLine(0, 12);
  if (ImGui::Button("Fit")) s.fit_requested = true;
  ImGui::SameLine();
  const bool measuring = s.tool == Tool::measure;
  if (measuring) ImGui::PushStyleColor(ImGuiCol_Button, IM_COL32(200, 0, 120, 255));
  if (ImGui::Button("Measure")) {
    s.tool = measuring ? Tool::inspect : Tool::measure;
    s.measure.clicks = 0;
  }
  if (measuring) ImGui::PopStyleColor();
  ImGui::SameLine();
  ImGui::BeginDisabled(!s.labels || !s.labels->can_undo());
  if (ImGui::Button("Undo")) undo_action(s);
  s.ui_map.note_last_item("undo");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!s.labels || !s.labels->can_redo());
  if (ImGui::Button("Redo")) redo_action(s);
  s.ui_map.note_last_item("redo");
  ImGui::EndDisabled();
  ImGui::SameLine(0, 16);
  ImGui::TextUnformatted(s.status.c_str());
  s.ui_map.note_last_item("status", s.status);
  // Second row: layers (number keys 1-7), colouring (8), colour scale.
  for (int i = 0; i < kNumLayerToggles; ++i) {
    if (i) ImGui::SameLine();
    char label[32];
    std::snprintf(label, sizeof label, "%d %s", i + 1, layer_name(i));
    ImGui::Checkbox(label, &layer_flag(s.layers, i));
    s.ui_map.note_last_item("layer" + std::to_string(i + 1), layer_name(i));
    s.ui_map.tooltip_for_last_item(layer_help(i));
  }
  ImGui::SameLine();
  ImGui::Checkbox("hops", &s.layers.hops);
  s.ui_map.note_last_item("layer_hops", "hops");
  s.ui_map.tooltip_for_last_item("Where each hop's <loc> readout landed (the reference, then the intermediate) in the "
                                 "hop variants.");
  ImGui::SameLine();
  ImGui::Checkbox("objectness", &s.layers.objectness);
  s.ui_map.note_last_item("layer_objectness", "objectness");
  s.ui_map.tooltip_for_last_item("The points the objectness seed gate calls object-like (orange): compact clusters "
                                 "0.6-4.5 m tall. A model with the gate seeds its proposals only there.");
  ImGui::SameLine(0, 16);
  ImGui::TextUnformatted("8 colour");
  ImGui::SameLine();
  ImGui::PushItemWidth(90);
  int colour = static_cast<int>(s.layers.colour);
  const char* colours[viz::kNumPointColorings];
  for (int c = 0; c < viz::kNumPointColorings; ++c) colours[c] = viz::point_coloring_name(static_cast<viz::PointColoring>(c));
  if (ImGui::Combo("##colour", &colour, colours, viz::kNumPointColorings))
    s.layers.colour = static_cast<viz::PointColoring>(colour);
  ImGui::PopItemWidth();
  ImGui::SameLine();
  ImGui::Checkbox("shared colour scale", &s.layers.shared_scale);
  ImGui::End();
}

}  // namespace app
