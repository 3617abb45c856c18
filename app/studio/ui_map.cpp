#include "app/studio/ui_map.h"

#include <algorithm>

#include <imgui.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>

#include "model/output_file.h"

namespace app {

void UiMap::note_last_item(const std::string& name, const std::string& text) {
  // The part of the item that is on screen: a table row spans every column, also those
  // scrolled out of the panel, and a click on the middle of the whole row would miss it.
  ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  const ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 ca = dl->GetClipRectMin(), cb = dl->GetClipRectMax();
  a = {std::max(a.x, ca.x), std::max(a.y, ca.y)};
  b = {std::max(a.x, std::min(b.x, cb.x)), std::max(a.y, std::min(b.y, cb.y))};
  note(name, {a.x, a.y, b.x - a.x, b.y - a.y}, text);
}

void UiMap::tooltip_for_last_item(const char* text) {
  if (!ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) return;
  ImGui::SetTooltip("%s", text);
  note_last_item("tooltip", text);
}

void UiMap::note(const std::string& name, const ScreenRect& r, const std::string& text) {
  items.push_back({name, r, text});
}

void write_ui_map(const std::string& path, const UiMap& map, long frame) {
  nlohmann::json items = nlohmann::json::object();
  for (const auto& it : map.items)
    items[it.name] = {{"x", it.rect.x}, {"y", it.rect.y}, {"w", it.rect.w}, {"h", it.rect.h}, {"text", it.text}};
  // Written every frame for the scripted tests, so it must not wait for the disk: `bulk` still
  // renames into place (a reader never sees half a file) but does not fsync.
  model::OutputFile out(path, {}, model::Durability::bulk);
  out.write(nlohmann::json{{"frame", frame}, {"items", items}}.dump(1) + "\n");
  out.commit();
}

}  // namespace app
