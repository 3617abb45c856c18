// Draws a Figure with OpenGL 3.3 core into whatever context is current: a GLFW window
// (the studio), an offscreen texture shown by ImGui::Image, or a headless OSMesa buffer.
// Points come from a vertex buffer as GL_POINTS (round, anti-aliased in the shader);
// lines, glyphs and text are built with ImDrawList geometry (anti-aliased fringes, the
// TTF atlas of FontSet) and drawn with one small shader. Two programs in all.
//
// Requires viz::gl_load() to have succeeded on this thread for the current context.
// Every call saves and restores the GL state it touches (program, VAO, buffers, texture,
// framebuffer, viewport, scissor, blend), so it can run in the middle of an ImGui frame.
#pragma once

#include <memory>
#include <string>

#include "viz/figure.h"
#include "viz/figure_layout.h"

namespace viz {

class FontSet;

// How the plot's splat layer (the scan's small points, splatted on the CPU) reaches the
// framebuffer. `blit` is the cheaper per frame (a window drawing many frames); `quad` draws it
// with the figure program and so compiles no extra shader: llvmpipe compiles one for its
// blits on first use, ~18 ms of a one-figure process. Both give the same pixels.
enum class SplatCopy { blit, quad };

struct RendererOptions {
  std::string font_path;  // "" = default_font_path()
  SplatCopy splat_copy = SplatCopy::blit;
};

class GlRenderer {
 public:
  // Compiles the shaders; throws std::runtime_error with the GL info log on failure.
  explicit GlRenderer(const RendererOptions& opt = {});
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  // Draws `fig` into the pixel rectangle `rect` (y down from the top) of the currently
  // bound draw framebuffer, whose size is fb_w x fb_h. Clears `rect` to the figure
  // background first.
  void draw(const Figure& fig, const PixelRect& rect, int fb_w, int fb_h);

  // Draws one panel into `rect` (the studio's BEV canvas uses this with its own view).
  void draw_panel(const Panel& panel, const PixelRect& rect, int fb_w, int fb_h);

  // Renders `fig` at w x h into a texture owned by the renderer (re-created when the
  // size changes) and returns its GL name, e.g. for ImGui::Image((ImTextureID)(intptr_t)id,
  // ...). Rows are bottom-up as GL stores them: pass uv0 = (0,1), uv1 = (1,0) to ImGui.
  unsigned render_to_texture(const Figure& fig, int w, int h);

  // Layout of panel `index` of `fig` drawn at w x h (for hover / picking).
  PanelLayout layout(const Figure& fig, int index, int w, int h) const;
  PanelLayout layout_panel_in(const Panel& panel, const PixelRect& rect) const;

  FontSet& fonts();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace viz
