#include "app/studio/ui_composer.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "viz/gl_api.h"

#include <algorithm>
#include <cmath>

namespace app {

namespace {

template <typename T>
void put(std::vector<unsigned char>& out, const T& v) {
  const auto* p = reinterpret_cast<const unsigned char*>(&v);
  out.insert(out.end(), p, p + sizeof(T));
}

void put_bytes(std::vector<unsigned char>& out, const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  out.insert(out.end(), p, p + n);
}

PixelBox intersect(const PixelBox& a, const PixelBox& b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

// The pixels imgui_impl_opengl3 (1.86) scissors a command to, with DisplayPos 0 and
// FramebufferScale 1: the same float arithmetic and truncations, in rows from the top.
PixelBox scissor_box(const ImVec4& c, int fb_h) {
  if (c.z <= c.x || c.w <= c.y) return {};
  const int x = static_cast<int>(c.x), w = static_cast<int>(c.z - c.x);
  const int y_gl = static_cast<int>(static_cast<float>(fb_h) - c.w), h = static_cast<int>(c.w - c.y);
  return {x, fb_h - y_gl - h, x + w, fb_h - y_gl};
}

bool draws(const ImDrawCmd& cmd) {
  return cmd.UserCallback ? cmd.UserCallback != ImDrawCallback_ResetRenderState : cmd.ElemCount > 0;
}

// The pixels a command of `l` can touch: its scissor box cut to the bounding box of its
// vertices (ImGui clips some commands only by the whole display).
PixelBox touched(const ImDrawList& l, const ImDrawCmd& cmd, int fb_h) {
  const PixelBox s = scissor_box(cmd.ClipRect, fb_h);
  if (cmd.UserCallback || s.empty()) return s;
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  for (unsigned k = 0; k < cmd.ElemCount; ++k) {
    const ImVec2 p = l.VtxBuffer.Data[cmd.VtxOffset + l.IdxBuffer.Data[cmd.IdxOffset + k]].pos;
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  if (x1 < x0) return {};
  const PixelBox v{static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1,
                   static_cast<int>(std::ceil(x1)) + 1, static_cast<int>(std::ceil(y1)) + 1};
  return intersect(s, v);
}

// The canvas region: the union of the canvas list's scissor boxes, within the framebuffer.
PixelBox region_of(const ImDrawList& l, int fb_w, int fb_h) {
  PixelBox u{fb_w, fb_h, 0, 0};
  for (const ImDrawCmd& cmd : l.CmdBuffer) {
    if (!draws(cmd)) continue;
    const PixelBox b = scissor_box(cmd.ClipRect, fb_h);
    if (b.empty()) continue;
    u = {std::min(u.x0, b.x0), std::min(u.y0, b.y0), std::max(u.x1, b.x1), std::max(u.y1, b.y1)};
  }
  return intersect(u, {0, 0, fb_w, fb_h});
}

// Cuts every command of `l` to the region `r` (an empty rectangle: skipped by the backend).
void clip_list_to(ImDrawList& l, const PixelBox& r, int fb_h) {
  for (ImDrawCmd& cmd : l.CmdBuffer) {
    const PixelBox b = intersect(scissor_box(cmd.ClipRect, fb_h), r);
    cmd.ClipRect = b.empty() ? ImVec4(0, 0, 0, 0)
                             : ImVec4(static_cast<float>(b.x0), static_cast<float>(b.y0), static_cast<float>(b.x1),
                                      static_cast<float>(b.y1));
  }
}

}  // namespace

std::vector<PixelBox> clear_boxes(const PixelBox& r, const PixelBox& repainted) {
  const PixelBox k = intersect(r, repainted);
  if (k.empty()) return {r};
  std::vector<PixelBox> out;
  for (const PixelBox& b : {PixelBox{r.x0, r.y0, r.x1, k.y0}, PixelBox{r.x0, k.y1, r.x1, r.y1},
                            PixelBox{r.x0, k.y0, k.x0, k.y1}, PixelBox{k.x1, k.y0, r.x1, k.y1}})
    if (!b.empty()) out.push_back(b);
  return out;
}

UiComposer::~UiComposer() {
  if (!viz::gl_api().loaded) return;
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (tex_) glDeleteTextures(1, &tex_);
}

bool UiComposer::ensure_offscreen(int w, int h) {
  if (fbo_ && w == w_ && h == h_) return true;
  GLint prev_tex = 0, prev_fb = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &prev_tex);
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &prev_fb);
  if (!tex_) glGenTextures(1, &tex_);
  glBindTexture(GL_TEXTURE_2D, tex_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  if (!fbo_) glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex_, 0);
  const bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(prev_fb));
  glBindTexture(GL_TEXTURE_2D, GLuint(prev_tex));
  w_ = ok ? w : 0;
  h_ = ok ? h : 0;
  valid_ = false;
  if (!ok) {
    glDeleteFramebuffers(1, &fbo_);
    fbo_ = 0;
  }
  return ok;
}

bool UiComposer::snapshot(const ImDrawData* dd, const ImDrawList* canvas, const PixelBox& r, int fb_w, int fb_h) {
  cur_.clear();
  touching_.clear();
  put(cur_, fb_w);
  put(cur_, fb_h);
  put(cur_, r);
  put(cur_, dd->CmdListsCount);
  bool canvas_seen = false;
  for (int n = 0; n < dd->CmdListsCount; ++n) {
    ImDrawList* l = dd->CmdLists[n];
    if (l == canvas) {
      canvas_seen = true;
      touching_.push_back(l);
      put(cur_, -1);  // the canvas' place in the order
      continue;
    }
    put(cur_, l->VtxBuffer.Size);
    put(cur_, l->IdxBuffer.Size);
    put(cur_, l->CmdBuffer.Size);
    put_bytes(cur_, l->VtxBuffer.Data, size_t(l->VtxBuffer.Size) * sizeof(ImDrawVert));
    put_bytes(cur_, l->IdxBuffer.Data, size_t(l->IdxBuffer.Size) * sizeof(ImDrawIdx));
    bool touches = false;
    for (const ImDrawCmd& cmd : l->CmdBuffer) {
      if (cmd.UserCallback && cmd.UserCallback != ImDrawCallback_ResetRenderState) return false;
      touches = touches || (draws(cmd) && touched(*l, cmd, fb_h).overlaps(r));
      put(cur_, cmd.ClipRect);
      put(cur_, cmd.TextureId);
      put(cur_, cmd.VtxOffset);
      put(cur_, cmd.IdxOffset);
      put(cur_, cmd.ElemCount);
      put(cur_, cmd.UserCallback != nullptr);
    }
    if (touches) touching_.push_back(l);
  }
  return canvas_seen;
}

void UiComposer::render(ImDrawData* dd, const ImDrawList* canvas, int fb_w, int fb_h, const float clear[4],
                        const PixelBox& repainted) {
  ++stats_.frames;
  GLint target = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  const bool offscreen = mode_ == Redraw::offscreen && fb_w > 0 && fb_h > 0 && ensure_offscreen(fb_w, fb_h);
  const bool exact = dd->DisplayPos.x == 0 && dd->DisplayPos.y == 0 && dd->FramebufferScale.x == 1 &&
                     dd->FramebufferScale.y == 1 && dd->DisplaySize.x == fb_w && dd->DisplaySize.y == fb_h;
  const bool keeps_pixels = mode_ == Redraw::preserved || offscreen;
  const PixelBox r = canvas && exact && keeps_pixels ? region_of(*canvas, fb_w, fb_h) : PixelBox{};
  const bool comparable = !r.empty() && snapshot(dd, canvas, r, fb_w, fb_h);
  const bool partial = comparable && valid_ && cur_ == prev_;

  if (offscreen) glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, fb_w, fb_h);
  glClearColor(clear[0], clear[1], clear[2], clear[3]);
  if (partial) {
    // The canvas region only: cleared as the full frame clears it (less what the canvas'
    // callback repaints opaquely anyway), then every list that draws there, in the frame's
    // order, scissored to it.
    glEnable(GL_SCISSOR_TEST);
    for (const PixelBox& b : clear_boxes(r, repainted)) {
      glScissor(b.x0, fb_h - b.y1, b.x1 - b.x0, b.y1 - b.y0);
      glClear(GL_COLOR_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);
    for (ImDrawList* l : touching_) clip_list_to(*l, r, fb_h);
    ImDrawData part = *dd;
    part.CmdLists = touching_.data();
    part.CmdListsCount = static_cast<int>(touching_.size());
    part.TotalVtxCount = part.TotalIdxCount = 0;
    for (const ImDrawList* l : touching_) {
      part.TotalVtxCount += l->VtxBuffer.Size;
      part.TotalIdxCount += l->IdxBuffer.Size;
    }
    ImGui_ImplOpenGL3_RenderDrawData(&part);
    ++stats_.partial;
  } else {
    glDisable(GL_SCISSOR_TEST);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(dd);
  }
  valid_ = comparable;
  if (comparable) prev_.swap(cur_);
  if (!offscreen) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(target));
  glBlitFramebuffer(0, 0, fb_w, fb_h, 0, 0, fb_w, fb_h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target));
}

bool back_buffer_preserved(const std::function<void()>& swap) {
  bool ok = true;
  for (int k = 0; k < 3; ++k) {
    const float v = (238 + k) / 255.0f;
    glDisable(GL_SCISSOR_TEST);
    glClearColor(v, v, v, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    swap();
    unsigned char px[4] = {0, 0, 0, 0};
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    ok = ok && px[0] == 238 + k && px[1] == 238 + k && px[2] == 238 + k;
  }
  return ok;
}

const char* redraw_name(Redraw r) {
  switch (r) {
    case Redraw::full: return "full";
    case Redraw::preserved: return "preserved";
    case Redraw::offscreen: return "offscreen";
  }
  return "?";
}

}  // namespace app
