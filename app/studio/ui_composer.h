// Draws each ImGui frame and redraws only what changed. On llvmpipe a frame's cost is
// fragment work, and most of the window (toolbar, triage table, record panel) stays the same
// while the BEV canvas pans. So: if every draw list other than the canvas window's is
// byte-identical to the previous frame's (vertices, indices, commands, clip rectangles,
// textures), only the canvas region (the union of the canvas list's scissor boxes) is
// cleared and redrawn: the canvas list and whatever other list reaches into that region,
// every command scissored to it. Otherwise the whole frame is drawn. The picture is the one
// a full redraw gives, pixel for pixel (tests/app/test_screenshot.py compares the two).
//
// Where the previous frame's pixels live:
//   preserved  the target keeps them (OSMesa's single buffer; a GLX window whose swap copies
//              the back buffer, as Mesa's software winsys does: see back_buffer_preserved).
//   offscreen  otherwise: a persistent texture the frame is composed in, then blitted to the
//              target (on llvmpipe the blit of a 1280x800 frame costs ~5 ms).
// The canvas is redrawn every frame (its viz callback, overlay and colour bar), so a moving
// view costs a real redraw. A callback in another list, a display offset or a framebuffer
// scale other than 1 force full redraws (what they draw is not in the compared data, or the
// scissor arithmetic would not be exact).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

struct ImDrawData;
struct ImDrawList;

namespace app {

enum class Redraw { full, preserved, offscreen };
const char* redraw_name(Redraw r);

struct ComposerStats {
  int frames = 0;   // frames composed
  int partial = 0;  // of which only the canvas region was redrawn
};

// Integer pixel rectangle [x0, x1) x [y0, y1), y down from the top.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool overlaps(const PixelBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

// The parts of `r` outside `repainted`: at most four strips (top, bottom, left, right).
std::vector<PixelBox> clear_boxes(const PixelBox& r, const PixelBox& repainted);

class UiComposer {
 public:
  explicit UiComposer(Redraw mode) : mode_(mode) {}
  ~UiComposer();  // deletes its GL objects (the context must still be current)
  UiComposer(const UiComposer&) = delete;
  UiComposer& operator=(const UiComposer&) = delete;

  // Renders `dd` (ImGui_ImplOpenGL3_RenderDrawData) into the framebuffer bound when called,
  // of fb_w x fb_h pixels, over `clear` (RGBA 0..1). `canvas` is the canvas window's draw
  // list (its region: the union of its clip rectangles); nullptr: a full redraw.
  // `repainted`: a rectangle that the canvas list's callback clears to an opaque colour
  // before drawing anything else there (viz::GlRenderer::draw_panel does), so a canvas-only
  // frame need not clear it first; empty: none.
  void render(ImDrawData* dd, const ImDrawList* canvas, int fb_w, int fb_h, const float clear[4],
              const PixelBox& repainted = {});
  // The next frame is drawn in full (e.g. after a texture's content changed under the same id).
  void invalidate() { valid_ = false; }
  Redraw mode() const { return mode_; }
  const ComposerStats& stats() const { return stats_; }

 private:
  bool ensure_offscreen(int w, int h);
  // Serialises every list but `canvas` into cur_ and notes in touching_ the lists that draw
  // into the canvas region `r`; false if a list carries a callback (then only a full redraw is right).
  bool snapshot(const ImDrawData* dd, const ImDrawList* canvas, const PixelBox& r, int fb_w, int fb_h);

  Redraw mode_;
  unsigned fbo_ = 0, tex_ = 0;
  int w_ = 0, h_ = 0;
  bool valid_ = false;
  std::vector<unsigned char> prev_, cur_;
  std::vector<ImDrawList*> touching_;
  ComposerStats stats_;
};

// Whether the current double-buffered window keeps its back buffer across swaps (a copy
// swap): three clears of three near-background greys, each read back from the back buffer
// after `swap`. Leaves the back buffer cleared.
bool back_buffer_preserved(const std::function<void()>& swap);

}  // namespace app
