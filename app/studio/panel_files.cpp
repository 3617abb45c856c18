// Open...: path fields for the dataroot, the QA file, checkpoints and trace files (A and B
// for the comparison), each with its recent list (remembered in recent.json) and a Browse
// button that lists folders under the fields (file_browser.h) to pick the path by clicking.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>

#include "app/studio/panels.h"
#include "app/studio/studio_actions.h"

namespace app {

namespace {

// The ui_map name of a row's widgets: "qa", "dataroot", "traces_a", ...
std::string row_key(RecentKind kind, int side) {
  std::string k = recent_kind_name(kind);
  return kind == RecentKind::traces || kind == RecentKind::checkpoint ? k + (side ? "_b" : "_a") : k;
}

std::vector<std::string> suffixes_of(RecentKind kind) {
  switch (kind) {
    case RecentKind::qa: return {".jsonl"};
    case RecentKind::traces: return {".jsonl"};
    case RecentKind::checkpoint: return {".ckpt", ".pt"};
    case RecentKind::dataroot: break;
  }
  return {};
}

void browse_to(AppState& s, const std::string& folder) {
  auto& f = s.files;
  f.browse = list_folder(folder, f.browse_suffixes, !f.browse_folders);
}

bool path_row(AppState& s, const char* label, std::string& buf, RecentKind kind, int side = 0) {
  ImGui::PushID(label);
  ImGui::TextUnformatted(label);
  ImGui::PushItemWidth(-240);
  const bool enter = ImGui::InputText("##path", &buf, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::PopItemWidth();
  ImGui::SameLine();
  const std::string key = row_key(kind, side);
  if (ImGui::Button("Browse")) {
    auto& f = s.files;
    const bool same = f.browse_field == &buf;
    f.browse_field = same ? nullptr : &buf;  // a second click closes it
    f.browse_folders = kind == RecentKind::dataroot;
    f.browse_suffixes = suffixes_of(kind);
    if (!same) browse_to(s, browse_start(buf));
  }
  s.ui_map.note_last_item("browse_" + key);
  ImGui::SameLine();
  bool open = ImGui::Button("Open") || enter;
  s.ui_map.note_last_item("open_" + key);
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

// The browser's list: "..", the folders, the files the field takes. A click on a folder enters
// it; a click on a file puts its path in the field (Open then opens it).
void draw_browser(AppState& s) {
  auto& f = s.files;
  if (!f.browse_field) return;
  ImGui::Separator();
  ImGui::TextWrapped("%s", f.browse.folder.c_str());
  s.ui_map.note_last_item("browse_folder", f.browse.folder);
  if (f.browse_folders) {
    if (ImGui::Button("Use this folder")) {
      *f.browse_field = f.browse.folder;
      f.browse_field = nullptr;
      return;
    }
    s.ui_map.note_last_item("browse_use_folder");
  }
  if (!f.browse.error.empty()) text_wrapped_colored({0.8f, 0.2f, 0.0f, 1.0f}, "%s", f.browse.error.c_str());
  ImGui::BeginChild("##browser", {0, 0}, true);
  std::string enter;  // changed after the loop, which reads the listing
  if (ImGui::Selectable("..")) enter = std::filesystem::path(f.browse.folder).parent_path().string();
  s.ui_map.note_last_item("browse_up");
  for (const FolderEntry& e : f.browse.entries) {
    const std::string shown = e.is_folder ? e.name + "/" : e.name + "  (" + std::to_string(e.bytes / 1024) + " KB)";
    if (ImGui::Selectable(shown.c_str())) {
      const std::string path = (std::filesystem::path(f.browse.folder) / e.name).string();
      if (e.is_folder) {
        enter = path;
      } else {
        *f.browse_field = path;
        f.browse_field = nullptr;
      }
    }
    s.ui_map.note_last_item("browse_entry_" + e.name, e.name);
  }
  ImGui::EndChild();
  if (!enter.empty()) browse_to(s, enter);
}

}  // namespace

void draw_files_panel(AppState& s, const ScreenRect& r) {
  if (!s.files.open) return;
  const float h = s.files.browse_field ? std::min(r.h - 60, 720.0f) : 420.0f;
  const ScreenRect box{r.x + r.w * 0.5f - 330, r.y + 40, 660, h};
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
    if (path_row(s, ("Traces " + what + (side ? "" : " (.jsonl)")).c_str(), s.files.traces[side], RecentKind::traces,
                 side))
      open_traces_action(s, side, s.files.traces[side]);
    if (path_row(s, ("Checkpoint " + what).c_str(), s.files.checkpoint[side], RecentKind::checkpoint, side))
      open_checkpoint_action(s, side, s.files.checkpoint[side]);
  }
  ImGui::Separator();
  ImGui::TextWrapped("%s", s.status.c_str());
  draw_browser(s);
  ImGui::End();
}

}  // namespace app
