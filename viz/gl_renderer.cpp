// The one GL renderer: a single small GLSL 3.30 program for everything (ImDrawList
// triangles textured by the font atlas, and the points as quads from one vertex buffer,
// round and anti-aliased in the fragment shader). One program and one vertex layout keep
// llvmpipe's shader compiles to a minimum; quads avoid its slow wide-point path (35k
// GL_POINTS with gl_PointSize cost ~65 ms of CPU there, as quads a fraction of it).
// GL state is saved and restored around every draw so it can run inside an ImGui frame.
#include "viz/gl_renderer.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "viz/draw_list.h"
#include "viz/fonts.h"
#include "viz/gl_api.h"

namespace viz {
namespace {

const char* kListVs = R"(#version 330 core
layout(location = 0) in vec2 pos;    // pixels, y down
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 color;
uniform vec2 fb;                     // framebuffer size
out vec2 v_uv;
out vec4 v_color;
void main() {
  gl_Position = vec4(pos.x / fb.x * 2.0 - 1.0, 1.0 - pos.y / fb.y * 2.0, 0.0, 1.0);
  v_uv = uv;
  v_color = color;
}
)";

const char* kListFs = R"(#version 330 core
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D atlas;             // alpha in the red channel
uniform sampler2D splat;             // the plot's small points over its background, RGBA
out vec4 frag;
// uv.x >= 5: a point quad, uv - (10, 0) in [-1, 1]^2 across the disc; uv.x <= -5: the splat
// layer at uv + (10, 0); else atlas coverage.
void main() {
  if (v_uv.x <= -5.0) {
    frag = texture(splat, v_uv + vec2(10.0, 0.0)) * v_color;
    return;
  }
  float a;
  if (v_uv.x >= 5.0) {
    float d = length(v_uv - vec2(10.0, 0.0));
    a = clamp((1.0 - d) / max(fwidth(d), 1e-4) + 0.5, 0.0, 1.0);
  } else {
    a = texture(atlas, v_uv).r;
  }
  frag = vec4(v_color.rgb, v_color.a * a);
}
)";

// Throws with the info log (and deletes the object) when a shader did not compile or a program
// did not link: `get_iv`, `get_log` and `del` are the shader or the program functions.
void check_built(GLuint id, GLenum status, void (*get_iv)(GLuint, GLenum, GLint*),
                 void (*get_log)(GLuint, GLsizei, GLsizei*, GLchar*), void (*del)(GLuint), const std::string& what) {
  GLint ok = 0;
  get_iv(id, status, &ok);
  if (ok) return;
  char log[2048] = {0};
  get_log(id, sizeof log, nullptr, log);
  del(id);
  throw std::runtime_error("GlRenderer: " + what + ": " + log);
}

GLuint compile(GLenum type, const char* src, const char* what) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  check_built(s, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, glDeleteShader, std::string(what) + " shader");
  return s;
}

GLuint link(const char* vs, const char* fs, const char* what) {
  GLuint v = compile(GL_VERTEX_SHADER, vs, what), f = compile(GL_FRAGMENT_SHADER, fs, what);
  GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDetachShader(p, v);
  glDetachShader(p, f);
  glDeleteShader(v);
  glDeleteShader(f);
  check_built(p, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, glDeleteProgram, std::string(what) + " program");
  return p;
}

constexpr int kQuadsPerChunk = 16383;  // 4 vertices each: fits 16-bit indices

// The GL state the renderer changes, captured and put back.
struct SavedState {
  GLint program, vao, array_buffer, texture, texture1, active_texture, draw_fb, read_fb;
  GLint viewport[4], scissor[4];
  GLint blend_src_rgb, blend_dst_rgb, blend_src_a, blend_dst_a, blend_eq_rgb, blend_eq_a;
  GLboolean blend, scissor_test, cull, depth, stencil;
  GLfloat clear[4];
  void save() {
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &array_buffer);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active_texture);
    glActiveTexture(GL_TEXTURE1);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture1);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fb);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fb);
    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetIntegerv(GL_SCISSOR_BOX, scissor);
    glGetIntegerv(GL_BLEND_SRC_RGB, &blend_src_rgb);
    glGetIntegerv(GL_BLEND_DST_RGB, &blend_dst_rgb);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &blend_src_a);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &blend_dst_a);
    glGetIntegerv(GL_BLEND_EQUATION_RGB, &blend_eq_rgb);
    glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &blend_eq_a);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
    blend = glIsEnabled(GL_BLEND);
    scissor_test = glIsEnabled(GL_SCISSOR_TEST);
    cull = glIsEnabled(GL_CULL_FACE);
    depth = glIsEnabled(GL_DEPTH_TEST);
    stencil = glIsEnabled(GL_STENCIL_TEST);
  }
  static void set(GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); }
  void restore() const {
    glUseProgram(GLuint(program));
    glBindVertexArray(GLuint(vao));
    glBindBuffer(GL_ARRAY_BUFFER, GLuint(array_buffer));
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, GLuint(texture1));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, GLuint(texture));
    glActiveTexture(GLenum(active_texture));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw_fb));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read_fb));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    glScissor(scissor[0], scissor[1], scissor[2], scissor[3]);
    glBlendEquationSeparate(GLenum(blend_eq_rgb), GLenum(blend_eq_a));
    glBlendFuncSeparate(GLenum(blend_src_rgb), GLenum(blend_dst_rgb), GLenum(blend_src_a), GLenum(blend_dst_a));
    glClearColor(clear[0], clear[1], clear[2], clear[3]);
    set(GL_BLEND, blend);
    set(GL_SCISSOR_TEST, scissor_test);
    set(GL_CULL_FACE, cull);
    set(GL_DEPTH_TEST, depth);
    set(GL_STENCIL_TEST, stencil);
  }
};

}  // namespace

struct GlRenderer::Impl {
  FontSet fonts;
  PanelPainter painter;
  GLuint list_prog = 0;
  GLint u_fb = -1, u_atlas = -1, u_splat = -1;
  SplatCopy splat_copy;
  GLuint splat_tex = 0, splat_fbo = 0;
  int splat_w = 0, splat_h = 0;
  std::vector<uint32_t> splat_acc;  // RGBA8 of the plot area: background, then points over it
  GLint target_fb = 0;              // the framebuffer being drawn (for the splat blit)
  GLuint list_vao = 0, list_vbo = 0, list_ibo = 0, quad_ibo = 0;
  GLuint atlas_tex = 0;
  int atlas_generation = -1;
  GLuint target_fbo = 0, target_tex = 0;
  int target_w = 0, target_h = 0;
  std::vector<ImDrawVert> quads;
  int fb_w = 0, fb_h = 0;

  explicit Impl(const RendererOptions& o)
      : fonts(o.font_path.empty() ? default_font_path() : o.font_path), splat_copy(o.splat_copy) {}

  void upload_atlas() {
    if (atlas_generation == fonts.generation()) return;
    unsigned char* px = nullptr;
    int w = 0, h = 0;
    fonts.atlas()->GetTexDataAsAlpha8(&px, &w, &h);
    if (!atlas_tex) glGenTextures(1, &atlas_tex);
    glBindTexture(GL_TEXTURE_2D, atlas_tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, w, h, 0, GL_RED, GL_UNSIGNED_BYTE, px);
    atlas_generation = fonts.generation();
  }

  void scissor(const PixelRect& r) {
    glScissor(GLint(r.x), GLint(fb_h - (r.y + r.h)), GLsizei(r.w), GLsizei(r.h));
  }

  // The draw-list program with the font atlas and the splat layer bound, its vertex array and
  // vertex buffer. Every draw binds the same two textures: llvmpipe compiles one shader
  // variant per texture and blend set-up, ~15 ms each.
  void use_list_program() {
    glUseProgram(list_prog);
    glUniform2f(u_fb, float(fb_w), float(fb_h));
    glUniform1i(u_atlas, 0);
    glUniform1i(u_splat, 1);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, splat_tex);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, atlas_tex);
    glBindVertexArray(list_vao);
    glBindBuffer(GL_ARRAY_BUFFER, list_vbo);
  }

  void draw_list(const ImDrawList& dl) {
    if (dl.VtxBuffer.Size == 0) return;
    use_list_program();
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(dl.VtxBuffer.Size) * sizeof(ImDrawVert), dl.VtxBuffer.Data, GL_STREAM_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, list_ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(dl.IdxBuffer.Size) * sizeof(ImDrawIdx), dl.IdxBuffer.Data,
                 GL_STREAM_DRAW);
    const GLenum idx_type = sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;
    for (const ImDrawCmd& cmd : dl.CmdBuffer) {
      if (cmd.ElemCount == 0 || cmd.UserCallback) continue;
      const ImVec4& c = cmd.ClipRect;
      if (c.z <= c.x || c.w <= c.y) continue;
      scissor({c.x, c.y, c.z - c.x, c.w - c.y});
      glDrawElementsBaseVertex(GL_TRIANGLES, GLsizei(cmd.ElemCount), idx_type,
                               reinterpret_cast<void*>(size_t(cmd.IdxOffset) * sizeof(ImDrawIdx)),
                               GLint(cmd.VtxOffset));
    }
  }

  // Small points (<= kSplatMax px: the scan) are splatted on the CPU into one RGBA layer
  // of the plot area, drawn as a single textured quad by the figure program; larger ones (tokens, N_ref) are
  // quads with a round anti-aliased disc. On llvmpipe each primitive costs ~1-2 us of
  // set-up and binning: 35k GL_POINTS cost ~55 ms of CPU, sprites (gl_PointSize) and
  // quads more, the splat ~2 ms. The studio's software-GL window gains the same.
  static constexpr float kSplatMax = 3.5f;

  // Source-over of a square of `size` px centred at (px, py) into the opaque plot image,
  // stored bottom-up like a GL texture.
  void splat(float px, float py, float size, Rgba c) {
    if (!(size > 0 && size <= 64)) size = 1;
    const int s = std::max(1, int(std::lround(size)));
    // Outside the layer (or not a number): nothing to draw, and no float-to-int overflow below.
    if (!(px > -float(s) && px < float(splat_w + s) && py > -float(s) && py < float(splat_h + s))) return;
    const int x0 = int(std::floor(px - 0.5f * s + 0.5f)), y0 = int(std::floor(py - 0.5f * s + 0.5f));
    const uint32_t a = c.a, ia = 255 - a;
    const uint32_t pr = c.r * a, pg = c.g * a, pb = c.b * a;
    for (int y = std::max(0, y0); y < std::min(splat_h, y0 + s); ++y) {
      uint32_t* row = &splat_acc[size_t(splat_h - 1 - y) * size_t(splat_w)];
      for (int x = std::max(0, x0); x < std::min(splat_w, x0 + s); ++x) {
        const uint32_t d = row[x];
        row[x] = ((pr + (d & 0xff) * ia + 127) / 255) | (((pg + ((d >> 8) & 0xff) * ia + 127) / 255) << 8) |
                 (((pb + ((d >> 16) & 0xff) * ia + 127) / 255) << 16) | 0xff000000u;
      }
    }
  }

  void bind_program(const PanelLayout& L) {
    use_list_program();
    scissor(L.plot);
  }

  // The plot background with every small-point layer splatted over it, or a plain clear.
  // The layer is copied in by a same-size blit or drawn as one opaque quad whose pixels map
  // one to one onto its texels (nearest): see SplatCopy.
  void draw_plot_base(const Panel& p, const PanelLayout& L) {
    const Rgba bg = p.plot_background;
    bool any = false;
    for (const auto& layer : p.points) any = any || (layer.size.empty() && layer.size_px <= kSplatMax && !layer.xy.empty());
    if (!any) {
      scissor(L.plot);
      glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      return;
    }
    splat_w = int(L.plot.w);
    splat_h = int(L.plot.h);
    splat_acc.assign(size_t(splat_w) * size_t(splat_h), uint32_t(bg.r) | (uint32_t(bg.g) << 8) | (uint32_t(bg.b) << 16) | 0xff000000u);
    const float cx = L.plot.w * 0.5f, cy = L.plot.h * 0.5f;
    for (const auto& layer : p.points) {
      if (!(layer.size.empty() && layer.size_px <= kSplatMax)) continue;
      for (size_t i = 0; i < layer.xy.size(); ++i) {
        const Rgba c = !layer.color.empty() ? layer.color[i]
                       : !layer.value.empty() ? layer.scale.color(layer.value[i])
                                              : layer.uniform_color;
        splat(cx + (layer.xy[i][0] - L.view.center[0]) * L.px_per_m, cy - (layer.xy[i][1] - L.view.center[1]) * L.px_per_m,
              layer.size_px, c);
      }
    }
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, splat_tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, splat_w, splat_h, 0, GL_RGBA, GL_UNSIGNED_BYTE, splat_acc.data());
    glActiveTexture(GL_TEXTURE0);
    if (splat_copy == SplatCopy::blit) {
      blit_splat_layer(L);
      return;
    }
    // The scissor's pixels (scissor(L.plot)): x from GLint(plot.x), rows counted from the
    // bottom from GLint(fb_h - plot bottom), in the y-down pixels of the vertex shader. The
    // texture's first row is the plot's bottom one (v = 0); uv.x is shifted by -10.
    const float x0 = float(GLint(L.plot.x)), x1 = x0 + float(splat_w);
    const float bottom = float(fb_h - GLint(fb_h - (L.plot.y + L.plot.h))), top = bottom - float(splat_h);
    const ImU32 white = IM_COL32(255, 255, 255, 255);
    quads.assign({{ImVec2(x0, top), ImVec2(-10, 1), white},
                  {ImVec2(x1, top), ImVec2(-9, 1), white},
                  {ImVec2(x1, bottom), ImVec2(-9, 0), white},
                  {ImVec2(x0, bottom), ImVec2(-10, 0), white}});
    bind_program(L);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(quads.size() * sizeof(ImDrawVert)), quads.data(), GL_STREAM_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, quad_ibo);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, list_ibo);
  }

  void blit_splat_layer(const PanelLayout& L) {
    if (!splat_fbo) glGenFramebuffers(1, &splat_fbo);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(splat_fbo));
    glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, splat_tex, 0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(target_fb));
    glDisable(GL_SCISSOR_TEST);
    const GLint dx = GLint(L.plot.x), dy = GLint(fb_h - (L.plot.y + L.plot.h));
    glBlitFramebuffer(0, 0, splat_w, splat_h, dx, dy, dx + splat_w, dy + splat_h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glEnable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(target_fb));
  }

  // Large points (tokens, N_ref; > kSplatMax px or sized per point): quads with a round,
  // anti-aliased disc drawn by the figure program.
  void draw_points(const Panel& p, const PanelLayout& L) {
    const float cx = L.plot.x + L.plot.w * 0.5f, cy = L.plot.y + L.plot.h * 0.5f;
    const float x0 = L.plot.x - 32, x1 = L.plot.x + L.plot.w + 32, y0 = L.plot.y - 32, y1 = L.plot.y + L.plot.h + 32;
    bool bound = false;
    for (const auto& layer : p.points) {
      if (layer.size.empty() && layer.size_px <= kSplatMax) continue;
      quads.clear();
      for (size_t i = 0; i < layer.xy.size(); ++i) {
        const float px = cx + (layer.xy[i][0] - L.view.center[0]) * L.px_per_m;
        const float py = cy - (layer.xy[i][1] - L.view.center[1]) * L.px_per_m;
        if (px < x0 || px > x1 || py < y0 || py > y1) continue;
        const Rgba c = !layer.color.empty() ? layer.color[i]
                       : !layer.value.empty() ? layer.scale.color(layer.value[i])
                                              : layer.uniform_color;
        const ImU32 col = IM_COL32(c.r, c.g, c.b, c.a);
        const float r = 0.5f * ((layer.size.empty() ? layer.size_px : layer.size[i]) + 1.0f);
        // uv spans [-k, k] with k = r / (r - 0.5), so the disc edge sits at the point's radius.
        const float k = r / std::max(0.25f, r - 0.5f);
        quads.push_back({ImVec2(px - r, py - r), ImVec2(10 - k, -k), col});
        quads.push_back({ImVec2(px + r, py - r), ImVec2(10 + k, -k), col});
        quads.push_back({ImVec2(px + r, py + r), ImVec2(10 + k, k), col});
        quads.push_back({ImVec2(px - r, py + r), ImVec2(10 - k, k), col});
      }
      if (quads.empty()) continue;
      if (!bound) {
        bind_program(L);
        bound = true;
      }
      glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(quads.size() * sizeof(ImDrawVert)), quads.data(), GL_STREAM_DRAW);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, quad_ibo);
      const size_t n_quads = quads.size() / 4;
      for (size_t q0 = 0; q0 < n_quads; q0 += kQuadsPerChunk) {
        const size_t nq = std::min<size_t>(kQuadsPerChunk, n_quads - q0);
        glDrawElementsBaseVertex(GL_TRIANGLES, GLsizei(nq * 6), GL_UNSIGNED_SHORT, nullptr, GLint(q0 * 4));
      }
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, list_ibo);
    }
  }

  void begin(int w, int h) {
    fb_w = w;
    fb_h = h;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target_fb);
    glViewport(0, 0, w, h);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glEnable(GL_SCISSOR_TEST);
  }

  void ensure_fonts(const std::vector<const Panel*>& panels, const std::vector<PixelRect>& rects, float sheet_px) {
    std::vector<float> sizes;
    for (size_t i = 0; i < panels.size(); ++i) {
      const TextPixels tp = text_pixels_for(rects[i].w, rects[i].h);
      sizes.insert(sizes.end(), {tp.small, tp.normal, tp.large});
    }
    if (sheet_px > 0) sizes.push_back(sheet_px);
    fonts.ensure(sizes);
    upload_atlas();
  }

  // Layers of each panel in order: under list, points, over list.
  void draw_panels(const std::vector<const Panel*>& panels, const std::vector<PixelRect>& rects,
                   const std::string& sheet_title, const PixelRect& sheet_band) {
    for (size_t i = 0; i < panels.size(); ++i) {
      painter.begin(fonts, fb_w, fb_h);
      const PanelLayout L = layout_panel(*panels[i], rects[i], fonts);
      painter.paint_panel(*panels[i], L, fonts);
      if (i == 0 && !sheet_title.empty()) painter.paint_sheet_title(sheet_title, sheet_band, fonts);
      scissor(rects[i]);
      const Rgba bg = panels[i]->background;
      glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, bg.a / 255.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      draw_plot_base(*panels[i], L);
      draw_list(painter.under());
      draw_points(*panels[i], L);
      draw_list(painter.over());
    }
  }
};

GlRenderer::GlRenderer(const RendererOptions& opt) {
  if (!gl_api().loaded)
    throw std::runtime_error("GlRenderer: no GL table on this thread (call viz::gl_load with a current context)");
  impl_.reset(new Impl(opt));
  Impl& I = *impl_;
  SavedState st;
  st.save();
  I.list_prog = link(kListVs, kListFs, "figure");
  I.u_fb = glGetUniformLocation(I.list_prog, "fb");
  I.u_atlas = glGetUniformLocation(I.list_prog, "atlas");
  I.u_splat = glGetUniformLocation(I.list_prog, "splat");
  glGenTextures(1, &I.splat_tex);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, I.splat_tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  // Complete from the start (one texel), so a figure without a scan binds the same kind of
  // texture as one with it and reuses its compiled shader.
  const uint32_t texel = 0xffffffffu;
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, &texel);
  glActiveTexture(GL_TEXTURE0);

  glGenVertexArrays(1, &I.list_vao);
  glGenBuffers(1, &I.list_vbo);
  glGenBuffers(1, &I.list_ibo);
  glBindVertexArray(I.list_vao);
  glBindBuffer(GL_ARRAY_BUFFER, I.list_vbo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, I.list_ibo);  // recorded in the VAO
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert), reinterpret_cast<void*>(offsetof(ImDrawVert, pos)));
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert), reinterpret_cast<void*>(offsetof(ImDrawVert, uv)));
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(ImDrawVert), reinterpret_cast<void*>(offsetof(ImDrawVert, col)));
  // The fixed index pattern of the point quads (0 1 2, 0 2 3 per quad).
  std::vector<uint16_t> idx(size_t(kQuadsPerChunk) * 6);
  for (int q = 0; q < kQuadsPerChunk; ++q) {
    const uint16_t b = uint16_t(q * 4);
    const uint16_t v[6] = {b, uint16_t(b + 1), uint16_t(b + 2), b, uint16_t(b + 2), uint16_t(b + 3)};
    std::copy(v, v + 6, &idx[size_t(q) * 6]);
  }
  glGenBuffers(1, &I.quad_ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, I.quad_ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(idx.size() * sizeof(uint16_t)), idx.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, I.list_ibo);
  st.restore();
}

GlRenderer::~GlRenderer() {
  if (!impl_ || !gl_api().loaded) return;  // the context is gone; its objects went with it
  Impl& I = *impl_;
  glDeleteProgram(I.list_prog);
  glDeleteVertexArrays(1, &I.list_vao);
  const GLuint bufs[] = {I.list_vbo, I.list_ibo, I.quad_ibo};
  glDeleteBuffers(3, bufs);
  if (I.atlas_tex) glDeleteTextures(1, &I.atlas_tex);
  if (I.splat_tex) glDeleteTextures(1, &I.splat_tex);
  if (I.splat_fbo) glDeleteFramebuffers(1, &I.splat_fbo);
  if (I.target_tex) glDeleteTextures(1, &I.target_tex);
  if (I.target_fbo) glDeleteFramebuffers(1, &I.target_fbo);
}

FontSet& GlRenderer::fonts() { return impl_->fonts; }

void GlRenderer::draw(const Figure& fig, const PixelRect& rect, int fb_w, int fb_h) {
  Impl& I = *impl_;
  SavedState st;
  st.save();
  I.begin(fb_w, fb_h);
  I.scissor(rect);
  glClearColor(fig.background.r / 255.0f, fig.background.g / 255.0f, fig.background.b / 255.0f, fig.background.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);

  const float sheet_px = fig.title.empty() ? 0 : text_pixels_for(rect.w, rect.w).large * 1.15f;
  std::vector<const Panel*> panels;
  for (const auto& p : fig.panels) panels.push_back(&p);
  // Fonts first (the title band height depends on them), then the grid below the band.
  std::vector<PixelRect> rects(panels.size(), rect);
  I.ensure_fonts(panels, rects, sheet_px);
  const float band = sheet_title_height(fig, I.fonts, rect.w);
  for (size_t i = 0; i < panels.size(); ++i) {
    PixelRect r = panel_rect(fig, int(i), rect.w, rect.h - band);
    rects[i] = {rect.x + r.x, rect.y + band + r.y, r.w, r.h};
  }
  I.ensure_fonts(panels, rects, sheet_px);
  I.draw_panels(panels, rects, fig.title, {rect.x, rect.y, rect.w, band});
  st.restore();
}

void GlRenderer::draw_panel(const Panel& panel, const PixelRect& rect, int fb_w, int fb_h) {
  Impl& I = *impl_;
  SavedState st;
  st.save();
  I.begin(fb_w, fb_h);
  I.ensure_fonts({&panel}, {rect}, 0);
  I.draw_panels({&panel}, {rect}, "", {});
  st.restore();
}

unsigned GlRenderer::render_to_texture(const Figure& fig, int w, int h) {
  Impl& I = *impl_;
  SavedState outer;
  outer.save();
  if (!I.target_fbo || I.target_w != w || I.target_h != h) {
    if (!I.target_tex) glGenTextures(1, &I.target_tex);
    glBindTexture(GL_TEXTURE_2D, I.target_tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    if (!I.target_fbo) glGenFramebuffers(1, &I.target_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, I.target_fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, I.target_tex, 0);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      outer.restore();
      throw std::runtime_error("GlRenderer: offscreen framebuffer incomplete at " + std::to_string(w) + "x" +
                               std::to_string(h));
    }
    I.target_w = w;
    I.target_h = h;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, I.target_fbo);
  draw(fig, {0, 0, float(w), float(h)}, w, h);
  outer.restore();
  return I.target_tex;
}

PanelLayout GlRenderer::layout_panel_in(const Panel& panel, const PixelRect& rect) const {
  impl_->fonts.ensure({text_pixels_for(rect.w, rect.h).small, text_pixels_for(rect.w, rect.h).normal,
                       text_pixels_for(rect.w, rect.h).large});
  return layout_panel(panel, rect, impl_->fonts);
}

PanelLayout GlRenderer::layout(const Figure& fig, int index, int w, int h) const {
  const float band = sheet_title_height(fig, impl_->fonts, float(w));
  PixelRect r = panel_rect(fig, index, float(w), float(h) - band);
  r.y += band;
  return layout_panel_in(fig.panels.at(size_t(index)), r);
}

}  // namespace viz
