// The figures' text: a real TTF (DejaVu Sans from Debian's fonts-dejavu-core) baked by
// Dear ImGui's font atlas at the exact pixel sizes a figure uses, so text is crisp.
// No ImGui context is needed; the atlas is independent of the studio's own fonts.
#pragma once

#include <memory>
#include <string>
#include <vector>

struct ImFont;
struct ImFontAtlas;

namespace viz {

// Debian's path of DejaVu Sans; SL_FONT overrides it.
std::string default_font_path();

class FontSet {
 public:
  // Throws std::runtime_error naming the file when it cannot be read.
  explicit FontSet(std::string ttf_path = default_font_path());
  ~FontSet();
  FontSet(const FontSet&) = delete;
  FontSet& operator=(const FontSet&) = delete;

  // Makes sure every size in `px` (rounded to whole pixels) is baked; rebuilds the atlas
  // (and bumps generation()) when one is missing.
  void ensure(const std::vector<float>& px);
  // The baked font closest to `px` (ensure() it first for exact sizes).
  ImFont* font(float px) const;
  // Width and height of `text` at `px`, wrapped at `wrap_w` pixels when > 0.
  float text_width(const std::string& text, float px) const;
  float text_height(const std::string& text, float px, float wrap_w = 0) const;

  ImFontAtlas* atlas() const;  // built on first use
  // Changes whenever the atlas pixels change (the renderer re-uploads its texture).
  int generation() const { return generation_; }
  const std::string& path() const { return path_; }

 private:
  void rebuild() const;
  std::string path_;
  std::vector<unsigned char> ttf_;
  // Baked lazily, so the first ensure() builds the atlas once with every size it needs.
  mutable std::vector<int> sizes_;
  // The atlas reads the font from ttf_ without a copy of its own per size (ImGui copies data
  // it does not own, 740 KB each); the deleter hands that ownership back before ImGui frees.
  struct AtlasDeleter {
    void operator()(ImFontAtlas* atlas) const;
  };
  mutable std::unique_ptr<ImFontAtlas, AtlasDeleter> atlas_;
  mutable int generation_ = 0;
};

}  // namespace viz
