// The floor of a headless figure with this design: a program that only creates the OSMesa
// 3.3 core context the renderer uses (viz/headless_context.cpp's attributes), compiles one
// shader pair, draws one triangle into a 1024x1024 buffer and reads the pixels back. Nothing
// else is linked. bench_render.py times it beside `spatiallidar render` (their ratio, issue goal
// <= 1.5x). usage: osmesa_floor [SIZE]
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

template <class F>
F proc(const char* name) {
  F f = reinterpret_cast<F>(OSMesaGetProcAddress(name));
  if (!f) {
    std::fprintf(stderr, "osmesa_floor: no %s\n", name);
    std::exit(1);
  }
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  const int size = argc > 1 ? std::atoi(argv[1]) : 1024;
  setenv("MESA_GL_VERSION_OVERRIDE", "3.3", 0);
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                         OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx) return 1;
  std::vector<unsigned char> buf(size_t(size) * size * 4);
  if (!OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, size, size)) return 1;
  using CreateShader = GLuint (*)(GLenum);
  using ShaderSource = void (*)(GLuint, GLsizei, const char* const*, const GLint*);
  using Uint = void (*)(GLuint);
  using AttachShader = void (*)(GLuint, GLuint);
  using CreateProgram = GLuint (*)();
  using Gen = void (*)(GLsizei, GLuint*);
  using BindBuffer = void (*)(GLenum, GLuint);
  using BufferData = void (*)(GLenum, long, const void*, GLenum);
  using AttribPointer = void (*)(GLuint, GLint, GLenum, GLboolean, GLsizei, const void*);
  const char* vs = "#version 330 core\nlayout(location=0) in vec2 p; void main(){ gl_Position = vec4(p, 0, 1); }";
  const char* fs = "#version 330 core\nout vec4 c; void main(){ c = vec4(1, 0.5, 0, 1); }";
  auto create_shader = proc<CreateShader>("glCreateShader");
  auto source = proc<ShaderSource>("glShaderSource");
  auto compile = proc<Uint>("glCompileShader");
  const GLuint v = create_shader(0x8B31), f = create_shader(0x8B30);  // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER
  source(v, 1, &vs, nullptr);
  source(f, 1, &fs, nullptr);
  compile(v);
  compile(f);
  const GLuint prog = proc<CreateProgram>("glCreateProgram")();
  proc<AttachShader>("glAttachShader")(prog, v);
  proc<AttachShader>("glAttachShader")(prog, f);
  proc<Uint>("glLinkProgram")(prog);
  proc<Uint>("glUseProgram")(prog);
  GLuint vao = 0, vbo = 0;
  proc<Gen>("glGenVertexArrays")(1, &vao);
  proc<Uint>("glBindVertexArray")(vao);
  proc<Gen>("glGenBuffers")(1, &vbo);
  proc<BindBuffer>("glBindBuffer")(0x8892, vbo);  // GL_ARRAY_BUFFER
  const float tri[] = {-0.9f, -0.9f, 0.9f, -0.9f, 0.0f, 0.9f};
  proc<BufferData>("glBufferData")(0x8892, sizeof tri, tri, 0x88E4);  // GL_STATIC_DRAW
  proc<Uint>("glEnableVertexAttribArray")(0);
  proc<AttribPointer>("glVertexAttribPointer")(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  std::vector<unsigned char> out(buf.size());
  glReadPixels(0, 0, size, size, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  glFinish();
  const unsigned char* mid = &out[(size_t(size / 2) * size + size / 2) * 4];
  OSMesaDestroyContext(ctx);
  return mid[0] == 255 && mid[1] >= 126 && mid[1] <= 129 ? 0 : 2;  // the triangle's orange, or the draw failed
}
