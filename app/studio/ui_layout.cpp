#include "app/studio/ui_layout.h"

#include <algorithm>
#include <cmath>

namespace app {

UiLayout compute_layout(Layout layout, float width, float height, const PanelSplit& split) {
  UiLayout l;
  const float body_h = std::max(100.0f, height - kToolbarHeight);
  // The canvas gets the space: the triage table's columns scroll sideways when they need more.
  float left_w = split.left > 0 ? split.left : std::floor(width * (layout == Layout::triage ? 0.36f : 0.28f));
  float right_w = split.right > 0 ? split.right : std::floor(std::clamp(width * 0.24f, 280.0f, 420.0f));
  // Each side keeps its minimum, and the canvas its own; a window too small for all three
  // shrinks the sides alike.
  const float sides = std::max(2 * kMinSideWidth, width - kMinCanvasWidth);
  right_w = std::clamp(right_w, kMinSideWidth, std::max(kMinSideWidth, sides - kMinSideWidth));
  left_w = std::clamp(left_w, kMinSideWidth, std::max(kMinSideWidth, sides - right_w));
  left_w = std::floor(left_w);
  right_w = std::floor(right_w);
  l.toolbar = {0, 0, width, kToolbarHeight};
  l.left = {0, kToolbarHeight, left_w, body_h};
  l.right = {width - right_w, kToolbarHeight, right_w, body_h};
  l.canvas = {left_w, kToolbarHeight, std::max(50.0f, width - left_w - right_w), body_h};
  return l;
}

}  // namespace app
