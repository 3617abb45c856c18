// PNG through libspng. Figures are written at zlib level 1 without row filters: of the
// choices measured on the 1024x1024 scene figure (bench_viz_render BM_Png, CPU time) it is
// the fastest that compresses: 11.6 ms / 188 KiB, against level 0 9.8 ms / 3 MiB, RLE
// 13.0 ms / 277 KiB, up filter 16.5 ms / 195 KiB, adaptive filters 62 ms / 199 KiB,
// level 6 31 ms / 146 KiB (stb_image_write, for comparison: ~90 ms).
#include <spng.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "model/output_file.h"
#include "viz/headless.h"

namespace viz {
namespace {

struct CtxDeleter {
  void operator()(spng_ctx* c) const { spng_ctx_free(c); }
};
struct FileCloser {
  void operator()(FILE* f) const {
    if (f) std::fclose(f);
  }
};

void check(int rc, const std::string& path, const char* what) {
  if (rc != 0) throw std::runtime_error(path + ": " + what + ": " + spng_strerror(rc));
}

// spng's write callback: the encoded bytes gather in memory (a figure's PNG is at most a few
// MiB) and go to the OutputFile in one write, not one system call per chunk.
int append_to_string(spng_ctx*, void* user, void* data, size_t n) {
  static_cast<std::string*>(user)->append(static_cast<const char*>(data), n);
  return 0;
}

int spng_filter(PngFilter f) {
  switch (f) {
    case PngFilter::none: return SPNG_DISABLE_FILTERING;
    case PngFilter::sub: return SPNG_FILTER_CHOICE_SUB;
    case PngFilter::up: return SPNG_FILTER_CHOICE_UP;
    case PngFilter::paeth: return SPNG_FILTER_CHOICE_PAETH;
    case PngFilter::adaptive: return SPNG_FILTER_CHOICE_ALL;
  }
  return SPNG_DISABLE_FILTERING;
}

int zlib_strategy(PngStrategy s) {
  switch (s) {
    case PngStrategy::standard: return 0;      // Z_DEFAULT_STRATEGY
    case PngStrategy::filtered: return 1;      // Z_FILTERED
    case PngStrategy::huffman_only: return 2;  // Z_HUFFMAN_ONLY
    case PngStrategy::rle: return 3;           // Z_RLE
  }
  return 0;
}

}  // namespace

void write_png(const std::string& path, const Image& img, const PngOptions& options) {
  if (img.width <= 0 || img.height <= 0 || img.rgba.size() != size_t(img.width) * img.height * 4)
    throw std::runtime_error(path + ": image to write has an inconsistent size");
  bool opaque = true;
  for (size_t i = 3; i < img.rgba.size() && opaque; i += 4) opaque = img.rgba[i] == 255;
  model::OutputFile file(path);  // refuses a bad destination before encoding
  std::string png;
  {
    std::unique_ptr<spng_ctx, CtxDeleter> ctx(spng_ctx_new(SPNG_CTX_ENCODER));
    if (!ctx) throw std::runtime_error(path + ": spng_ctx_new failed");
    check(spng_set_png_stream(ctx.get(), &append_to_string, &png), path, "spng_set_png_stream");
    spng_ihdr ihdr{};
    ihdr.width = uint32_t(img.width);
    ihdr.height = uint32_t(img.height);
    ihdr.bit_depth = 8;
    ihdr.color_type = opaque ? SPNG_COLOR_TYPE_TRUECOLOR : SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
    check(spng_set_ihdr(ctx.get(), &ihdr), path, "spng_set_ihdr");
    if (options.level < 0 || options.level > 9) throw std::runtime_error(path + ": PNG compression level must be 0..9");
    check(spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, options.level), path, "compression level");
    check(spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_STRATEGY, zlib_strategy(options.strategy)), path,
          "compression strategy");
    check(spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, spng_filter(options.filter)), path, "filter choice");
    if (!opaque) {
      check(spng_encode_image(ctx.get(), img.rgba.data(), img.rgba.size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE), path,
            "encode");
    } else {
      // Opaque: RGB (25% less to compress), converted one row at a time.
      check(spng_encode_image(ctx.get(), nullptr, 0, SPNG_FMT_PNG, SPNG_ENCODE_PROGRESSIVE | SPNG_ENCODE_FINALIZE),
            path, "encode");
      std::vector<uint8_t> row(size_t(img.width) * 3);
      for (int y = 0; y < img.height; ++y) {
        const uint8_t* src = img.px(0, y);
        for (int x = 0; x < img.width; ++x) {
          row[size_t(x) * 3] = src[x * 4];
          row[size_t(x) * 3 + 1] = src[x * 4 + 1];
          row[size_t(x) * 3 + 2] = src[x * 4 + 2];
        }
        const int rc = spng_encode_row(ctx.get(), row.data(), row.size());
        if (rc != 0 && !(rc == SPNG_EOI && y == img.height - 1)) check(rc, path, "encode row");
      }
    }
  }
  file.write(png);
  file.commit();
}

Image read_png(const std::string& path) {
  std::unique_ptr<FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) throw std::runtime_error(path + ": cannot open PNG");
  std::unique_ptr<spng_ctx, CtxDeleter> ctx(spng_ctx_new(0));
  check(spng_set_png_file(ctx.get(), f.get()), path, "spng_set_png_file");
  spng_ihdr ihdr{};
  check(spng_get_ihdr(ctx.get(), &ihdr), path, "not a PNG (header)");
  size_t size = 0;
  check(spng_decoded_image_size(ctx.get(), SPNG_FMT_RGBA8, &size), path, "decoded size");
  Image img;
  img.width = int(ihdr.width);
  img.height = int(ihdr.height);
  img.rgba.resize(size);
  check(spng_decode_image(ctx.get(), img.rgba.data(), size, SPNG_FMT_RGBA8, 0), path, "decode");
  return img;
}

}  // namespace viz
