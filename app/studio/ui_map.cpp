#include "app/studio/ui_map.h"

#include <imgui.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>

#include "model/output_file.h"

namespace app {

void UiMap::note_last_item(const std::string& name, const std::string& text) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  note(name, {a.x, a.y, b.x - a.x, b.y - a.y}, text);
}

void UiMap::note(const std::string& name, const ScreenRect& r, const std::string& text) {
  items.push_back({name, r, text});
}

void write_ui_map(const std::string& path, const UiMap& map) {
  nlohmann::json items = nlohmann::json::object();
  for (const auto& it : map.items)
    items[it.name] = {{"x", it.rect.x}, {"y", it.rect.y}, {"w", it.rect.w}, {"h", it.rect.h}, {"text", it.text}};
  model::write_output(path, nlohmann::json{{"items", items}}.dump(1) + "\n");
}

}  // namespace app
