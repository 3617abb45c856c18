// One function per panel (one file each); each draws into the fixed rectangle it is given
// and changes the AppState only through its fields and studio_actions.h.
#pragma once

#include <imgui.h>

#include "app/studio/app_state.h"
#include "app/studio/ui_layout.h"

namespace app {

void draw_toolbar(AppState& s, const ScreenRect& r);
void draw_files_panel(AppState& s, const ScreenRect& r);
void draw_triage_panel(AppState& s, const ScreenRect& r);
void draw_canvas_panel(AppState& s, const ScreenRect& r);
void draw_record_panel(AppState& s, const ScreenRect& r);
void draw_live_panel(AppState& s, const ScreenRect& r);
void draw_annotate_panel(AppState& s, const ScreenRect& r);

// The two handles between the panels (over the canvas's edges); dragging one sets the layout's
// PanelSplit (ui_map names "splitter_left", "splitter_right").
void draw_splitters(AppState& s, const UiLayout& l);

// When the labels are read-only (AppState::labels_readonly): why, and what that means, in a
// wrapped warning line (the triage and the annotate panel show it).
void draw_readonly_banner(AppState& s);

// Text wrapped at the panel's edge (never cut), in a colour or in the disabled grey.
void text_wrapped_colored(const ImVec4& colour, const char* fmt, ...) IM_FMTARGS(2);
void text_wrapped_disabled(const char* fmt, ...) IM_FMTARGS(1);

// Fixed window placement shared by the panels: no move, resize, collapse or saved settings.
bool begin_fixed_window(const char* name, const ScreenRect& r, bool padding = true);

// Canvas helpers (canvas_tools.cpp): hover readout and box picking under a world point.
HoverInfo hover_at(const AppState& s, int side, double wx, double wy, double px_per_m);
const model::Box* box_at(const model::Scene& scene, double wx, double wy);

}  // namespace app
