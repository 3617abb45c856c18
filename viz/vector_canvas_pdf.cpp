// The PDF backend: cairo's PDF surface, one point per figure pixel, DejaVu Sans through
// fontconfig (embedded as a font subset, so the text stays text).
#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <stdexcept>

#include "viz/vector_canvas.h"

namespace viz {

namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

class PdfCanvas : public VectorCanvas {
 public:
  PdfCanvas(float w, float h) {
    surface_ = cairo_pdf_surface_create_for_stream(append, &bytes_, w, h);
    cr_ = cairo_create(surface_);
    if (cairo_status(cr_) != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error(std::string("cairo: cannot start a PDF: ") + cairo_status_to_string(cairo_status(cr_)));
    cairo_select_font_face(cr_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  }
  ~PdfCanvas() override {
    if (cr_) cairo_destroy(cr_);
    if (surface_) cairo_surface_destroy(surface_);
  }
  void push_clip(const PixelRect& r) override {
    cairo_save(cr_);
    cairo_rectangle(cr_, r.x, r.y, r.w, r.h);
    cairo_clip(cr_);
  }
  void pop_clip() override { cairo_restore(cr_); }
  void path(const std::vector<Vec2>& pts, bool closed, Rgba fill, const Stroke& s) override {
    if (pts.size() < 2) return;
    cairo_move_to(cr_, pts[0][0], pts[0][1]);
    for (size_t i = 1; i < pts.size(); ++i) cairo_line_to(cr_, pts[i][0], pts[i][1]);
    if (closed) cairo_close_path(cr_);
    paint(closed ? fill : Rgba{0, 0, 0, 0}, s);
  }
  void circle(Vec2 c, float r, Rgba fill, const Stroke& s) override {
    cairo_new_sub_path(cr_);
    cairo_arc(cr_, c[0], c[1], r, 0, 6.283185307179586);
    cairo_close_path(cr_);
    paint(fill, s);
  }
  void rect(const PixelRect& r, Rgba fill, const Stroke& s, float rounding) override {
    if (rounding > 0) {
      const double x = r.x, y = r.y, w = r.w, h = r.h, q = std::min<double>(rounding, 0.5 * std::min(w, h));
      cairo_new_sub_path(cr_);
      cairo_arc(cr_, x + w - q, y + q, q, -1.5707963, 0);
      cairo_arc(cr_, x + w - q, y + h - q, q, 0, 1.5707963);
      cairo_arc(cr_, x + q, y + h - q, q, 1.5707963, 3.1415927);
      cairo_arc(cr_, x + q, y + q, q, 3.1415927, 4.712389);
      cairo_close_path(cr_);
    } else {
      cairo_rectangle(cr_, r.x, r.y, r.w, r.h);
    }
    paint(fill, s);
  }
  void text(Vec2 baseline, const std::string& s, float px, Rgba color) override {
    cairo_set_font_size(cr_, px);
    cairo_set_source_rgba(cr_, color.r / 255.0, color.g / 255.0, color.b / 255.0, color.a / 255.0);
    cairo_move_to(cr_, baseline[0], baseline[1]);
    cairo_show_text(cr_, s.c_str());
    cairo_new_path(cr_);
  }
  std::string finish() override {
    cairo_destroy(cr_);
    cr_ = nullptr;
    cairo_surface_finish(surface_);
    const cairo_status_t st = cairo_surface_status(surface_);
    cairo_surface_destroy(surface_);
    surface_ = nullptr;
    if (st != CAIRO_STATUS_SUCCESS) throw std::runtime_error(std::string("cairo: PDF not written: ") + cairo_status_to_string(st));
    return std::move(bytes_);
  }

 private:
  void paint(Rgba fill, const Stroke& s) {
    const bool stroke = s.width > 0 && s.color.a > 0;
    if (fill.a > 0) {
      cairo_set_source_rgba(cr_, fill.r / 255.0, fill.g / 255.0, fill.b / 255.0, fill.a / 255.0);
      if (stroke) cairo_fill_preserve(cr_);
      else cairo_fill(cr_);
    }
    if (stroke) {
      cairo_set_source_rgba(cr_, s.color.r / 255.0, s.color.g / 255.0, s.color.b / 255.0, s.color.a / 255.0);
      cairo_set_line_width(cr_, s.width);
      const double d = s.dash;
      cairo_set_dash(cr_, &d, s.dash > 0 ? 1 : 0, 0);
      cairo_stroke(cr_);
    }
    cairo_new_path(cr_);
  }

  std::string bytes_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

}  // namespace

std::unique_ptr<VectorCanvas> make_pdf_canvas(float w, float h) { return std::make_unique<PdfCanvas>(w, h); }

}  // namespace viz
