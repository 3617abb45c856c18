// Open...: path fields for the dataroot, the QA file, checkpoints and trace files (A and B
// for the comparison), each with its recent list (remembered in recent.json).
#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/studio/panels.h"
#include "app/studio/studio_actions.h"

namespace app {

namespace {

bool path_row(AppState& s, const char* label, std::string& buf, RecentKind kind) {
  ImGui::PushID(label);
  ImGui::TextUnformatted(label);
  ImGui::PushItemWidth(-170);
  const bool enter = ImGui::InputText("##path", &buf, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::PopItemWidth();
  ImGui::SameLine();
  bool open = ImGui::Button("Open") || enter;
  ImGui::SameLine();
  if (ImGui::BeginCombo("##recent", "recent", ImGuiComboFlags_NoPreview | ImGuiComboFlags_HeightLarge)) {
    for (const auto& p : s.recent.of(kind))
      if (ImGui::Selectable(p.c_str())) {
        buf = p;
        open = true;
      }
    if (s.recent.of(kind).empty()) ImGui::TextDisabled("(none yet)");
    ImGui::EndCombo();
  }
  ImGui::PopID();
  return open && !buf.empty();
}

}  // namespace

void draw_files_panel(AppState& s, const ScreenRect& r) {
  if (!s.files.open) return;
  const ScreenRect box{r.x + r.w * 0.5f - 330, r.y + 40, 660, 420};
  ImGui::SetNextWindowPos({box.x, box.y}, ImGuiCond_Always);
  ImGui::SetNextWindowSize({box.w, box.h}, ImGuiCond_Always);
  ImGui::Begin("Open files", &s.files.open,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  ImGui::TextWrapped("Paths are opened as typed; recent paths are kept in %s.", s.recent_path.c_str());
  ImGui::Separator();
  if (path_row(s, "Dataroot (nuScenes layout)", s.files.dataroot, RecentKind::dataroot))
    open_dataroot_action(s, s.files.dataroot);
  if (path_row(s, "QA file (.jsonl)", s.files.qa, RecentKind::qa) && open_qa_action(s, s.files.qa)) {
    refresh_triage(s);
    if (!s.triage.view.empty()) select_record(s, s.triage.rows()[s.triage.view.front()].record);
  }
  for (int side = 0; side < kNumSides; ++side) {
    const std::string what = std::string(side_name(side)) + (side ? " (comparison)" : "");
    if (path_row(s, ("Traces " + what + (side ? "" : " (.jsonl)")).c_str(), s.files.traces[side], RecentKind::traces))
      open_traces_action(s, side, s.files.traces[side]);
    if (path_row(s, ("Checkpoint " + what).c_str(), s.files.checkpoint[side], RecentKind::checkpoint))
      open_checkpoint_action(s, side, s.files.checkpoint[side]);
  }
  ImGui::Separator();
  ImGui::TextWrapped("%s", s.status.c_str());
  ImGui::End();
}

}  // namespace app
