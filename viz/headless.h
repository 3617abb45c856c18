// Headless rendering: an OSMesa (llvmpipe) OpenGL 3.3 core context drawing into a CPU
// RGBA buffer, a Figure rendered into it, and a fast PNG writer (libspng). No display is needed. Library target: sl_viz_headless.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "viz/figure.h"

namespace viz {

class GlRenderer;

// An RGBA8 image, rows top-down.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4
  const uint8_t* px(int x, int y) const { return &rgba[(size_t(y) * width + x) * 4]; }
};

// An OSMesa context with its own colour buffer, made current on the creating thread and
// with the thread's GL table (viz/gl_api.h) loaded from OSMesaGetProcAddress. One per
// thread; keep it on the thread that created it.
class HeadlessContext {
 public:
  // Throws std::runtime_error when OSMesa cannot create a 3.3 core context.
  HeadlessContext(int width, int height);
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  // Resizes the colour buffer (and makes the context current again).
  void resize(int width, int height);
  void make_current();
  int width() const;
  int height() const;
  // glFinish and copy out the buffer as a top-down RGBA image.
  Image read_pixels();
  // The same without the copy: the buffer itself is handed over and the context gets a
  // fresh one (cleared) before it is drawn into again, by make_current().
  Image take_pixels();
  // "4.5 (Core Profile) Mesa 22.3.6" etc.
  std::string gl_version() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Draws figures headless; owns a context and a renderer (fonts and shaders are built
// once, so a batch of figures pays the set-up only once).
class HeadlessRenderer {
 public:
  HeadlessRenderer(int width = 1024, int height = 1024);
  ~HeadlessRenderer();
  Image render(const Figure& fig);  // at fig.width x fig.height
  GlRenderer& renderer();
  HeadlessContext& context();

 private:
  std::unique_ptr<HeadlessContext> ctx_;
  std::unique_ptr<GlRenderer> renderer_;
};

// How write_png compresses: zlib level and strategy, PNG row filter. The defaults are the
// measured best time for figure images (bench_viz_render BM_Png: size and time of each).
enum class PngFilter { none, sub, up, paeth, adaptive };
enum class PngStrategy { standard, filtered, rle, huffman_only };
struct PngOptions {
  int level = 1;  // zlib 0..9
  PngFilter filter = PngFilter::none;
  PngStrategy strategy = PngStrategy::standard;
};

// PNG through libspng: RGB (alpha dropped when fully opaque) or RGBA. Writes to
// path + ".tmp" and renames. Throws naming the file.
void write_png(const std::string& path, const Image& img, const PngOptions& options = {});
// Reads an 8-bit RGB/RGBA PNG into RGBA (for golden tests). Throws naming the file.
Image read_png(const std::string& path);

}  // namespace viz
