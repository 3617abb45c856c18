// DejaVu Sans baked at whole-pixel sizes without oversampling (crisp at 1:1), with the
// Latin, Greek, arrow and maths glyphs the figure labels use (alpha, beta, <=, ~).
#include "viz/fonts.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace viz {
namespace {

// Only what figure text uses: every glyph baked costs rasterisation time per size, and
// a headless figure is a whole process (bench/viz).
const ImWchar kGlyphRanges[] = {
    0x0020, 0x007E,  // Basic Latin
    0x00B0, 0x00B7,  // degree, plus-minus, superscripts, middle dot
    0x03B1, 0x03B2,  // alpha, beta
    0x2013, 0x2014,  // dashes
    0x2264, 0x2265,  // <=, >=
    0,
};

}  // namespace

std::string default_font_path() {
  if (const char* env = std::getenv("SL_FONT"); env && *env) return env;
  return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

FontSet::FontSet(std::string ttf_path) : path_(std::move(ttf_path)) {
  std::ifstream in(path_, std::ios::binary | std::ios::ate);
  if (!in)
    throw std::runtime_error(path_ + ": cannot read the figure font (install fonts-dejavu-core or set SL_FONT)");
  // One read of the whole file: a character iterator costs ~5 ms for DejaVu's 740 KB, a
  // noticeable part of a one-figure run.
  const std::streamoff size = in.tellg();
  if (size < 0 || size > (std::streamoff(64) << 20))  // a folder, or not a font file
    throw std::runtime_error(path_ + ": not a TrueType font (expected a .ttf file of at most 64 MB)");
  in.seekg(0);
  ttf_.resize(size_t(size));
  if (!in.read(reinterpret_cast<char*>(ttf_.data()), std::streamsize(ttf_.size())))
    throw std::runtime_error(path_ + ": cannot read the figure font (install fonts-dejavu-core or set SL_FONT)");
  if (ttf_.size() < 12) throw std::runtime_error(path_ + ": not a TrueType font (file too small)");
}

FontSet::~FontSet() = default;

void FontSet::ensure(const std::vector<float>& px) {
  bool missing = false;
  for (float p : px) {
    const int s = std::clamp(int(std::lround(p)), 6, 200);
    if (std::find(sizes_.begin(), sizes_.end(), s) == sizes_.end()) {
      sizes_.push_back(s);
      missing = true;
    }
  }
  if (missing || !atlas_) rebuild();
}

void FontSet::AtlasDeleter::operator()(ImFontAtlas* atlas) const {
  for (ImFontConfig& cfg : atlas->ConfigData) cfg.FontDataOwnedByAtlas = false;  // ttf_ is ours
  delete atlas;
}

void FontSet::rebuild() const {
  std::sort(sizes_.begin(), sizes_.end());
  std::unique_ptr<ImFontAtlas, AtlasDeleter> atlas(new ImFontAtlas());
  for (int s : sizes_) {
    ImFontConfig cfg;
    // "Owned" only so that ImGui reads ttf_ in place; AtlasDeleter takes it back. ttf_
    // outlives the atlas.
    cfg.FontDataOwnedByAtlas = true;
    cfg.OversampleH = 1;
    cfg.OversampleV = 1;
    cfg.PixelSnapH = true;
    if (!atlas->AddFontFromMemoryTTF(const_cast<unsigned char*>(ttf_.data()), int(ttf_.size()), float(s), &cfg, kGlyphRanges))
      throw std::runtime_error(path_ + ": ImGui could not load the font at " + std::to_string(s) + " px");
  }
  if (!atlas->Build()) throw std::runtime_error(path_ + ": could not build the font atlas");
  atlas_ = std::move(atlas);
  ++generation_;
}

ImFontAtlas* FontSet::atlas() const {
  if (!atlas_) {  // nothing asked for yet: bake the default size
    if (sizes_.empty()) sizes_ = {16};
    rebuild();
  }
  return atlas_.get();
}

ImFont* FontSet::font(float px) const {
  atlas();
  ImFont* best = nullptr;
  float best_d = FLT_MAX;
  for (ImFont* f : atlas_->Fonts) {
    const float d = std::fabs(f->FontSize - px);
    if (d < best_d) {
      best_d = d;
      best = f;
    }
  }
  return best;
}

float FontSet::text_width(const std::string& text, float px) const {
  ImFont* f = font(px);
  return f->CalcTextSizeA(px, FLT_MAX, 0.0f, text.c_str(), text.c_str() + text.size()).x;
}

float FontSet::text_height(const std::string& text, float px, float wrap_w) const {
  if (text.empty()) return 0;
  ImFont* f = font(px);
  return f->CalcTextSizeA(px, FLT_MAX, wrap_w > 0 ? wrap_w : 0.0f, text.c_str(), text.c_str() + text.size()).y;
}

}  // namespace viz
