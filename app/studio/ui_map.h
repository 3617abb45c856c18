// Where the studio drew its main widgets this frame, by name ("row0", "layer2", "verified",
// "undo", "canvas", ...), written as JSON with --ui-map FILE so a scripted test (xdotool)
// clicks what a person would click even if a font or a margin changes.
#pragma once

#include <string>
#include <vector>

#include "app/studio/bev_view.h"

namespace app {

struct UiItem {
  std::string name;
  ScreenRect rect;
  std::string text;  // e.g. the record id of a table row
};

struct UiMap {
  std::vector<UiItem> items;  // this frame's
  void clear() { items.clear(); }
  // Records ImGui's last item under `name`.
  void note_last_item(const std::string& name, const std::string& text = "");
  void note(const std::string& name, const ScreenRect& r, const std::string& text = "");
  // Shows `text` as the tooltip of ImGui's last item while the mouse is over it, and records
  // it under "tooltip" (the scripted GUI tests read which one is shown).
  void tooltip_for_last_item(const char* text);
};

// {"frame": N, "items": {"row0": {"x":..,"y":..,"w":..,"h":..,"text":".."}, ...}} via a temporary
// file + rename. `frame` counts the frames drawn before this one: a script that sent input waits
// until it has grown by a few, and then knows the studio has seen the input.
void write_ui_map(const std::string& path, const UiMap& map, long frame);

}  // namespace app
