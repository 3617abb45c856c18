// The splitters: a thin handle on each edge of the canvas. Dragging one resizes the panel beside
// it (and the canvas); the widths live in AppState::splits for the session, never in a file.
#include <imgui.h>

#include <string>

#include "app/studio/panels.h"

namespace app {

namespace {

constexpr float kHandle = 8.0f;  // px, centred on the edge

// One handle at x; returns the drag since the last frame (0 when not dragged).
float handle(AppState& s, const char* name, float x, const ScreenRect& body) {
  const ScreenRect r{x - kHandle / 2, body.y, kHandle, body.h};
  ImGui::SetNextWindowPos({r.x, r.y}, ImGuiCond_Always);
  ImGui::SetNextWindowSize({r.w, r.h}, ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {0, 0});
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, {1, 1});
  ImGui::Begin(name, nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  ImGui::InvisibleButton(name, {r.w, r.h});
  const bool hot = ImGui::IsItemHovered() || ImGui::IsItemActive();
  float dx = 0;
  if (ImGui::IsItemActive()) dx = ImGui::GetIO().MouseDelta.x;
  if (hot) {
    ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
    ImGui::GetWindowDrawList()->AddRectFilled({x - 1.5f, body.y}, {x + 1.5f, body.y + body.h},
                                              IM_COL32(0, 114, 178, 200));
  }
  ImGui::End();
  ImGui::PopStyleVar(2);
  s.ui_map.note(name, r, "drag to resize the panels");
  return dx;
}

}  // namespace

void draw_splitters(AppState& s, const UiLayout& l) {
  PanelSplit& split = s.splits[static_cast<int>(s.layout)];
  const ScreenRect body{0, l.canvas.y, 0, l.canvas.h};
  const float dl = handle(s, "splitter_left", l.canvas.x, body);
  const float dr = handle(s, "splitter_right", l.canvas.x + l.canvas.w, body);
  if (dl == 0 && dr == 0) return;
  split.left = l.left.w + dl;
  split.right = l.right.w - dr;
  // Kept as compute_layout() clamps them, so dragging back past a limit moves at once.
  const UiLayout clamped = compute_layout(s.layout, l.toolbar.w, l.canvas.y + l.canvas.h, split);
  split = {clamped.left.w, clamped.right.w};
}

}  // namespace app
