// The window layout: every panel has a position and size computed from the window size, the
// layout and the two splitters the user may drag (PanelSplit), so screenshots and scripted clicks
// (xdotool) are repeatable: nothing comes from saved window state.
#pragma once

#include "app/studio/bev_view.h"
#include "app/studio/studio_args.h"

namespace app {

struct UiLayout {
  ScreenRect toolbar, left, canvas, right;
};

constexpr float kToolbarHeight = 58.0f;  // two rows: actions + status, layers
constexpr float kMinSideWidth = 240.0f;  // the left and right panels never get narrower
constexpr float kMinCanvasWidth = 200.0f;

// Where the user dragged the splitters of one layout: the left panel's and the right panel's
// width in pixels; 0 = the layout's default. compute_layout() clamps them to the window.
struct PanelSplit {
  float left = 0, right = 0;
};

UiLayout compute_layout(Layout layout, float width, float height, const PanelSplit& split = {});

}  // namespace app
