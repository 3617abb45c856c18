// The SVG backend: one element per drawing call, clips as nested groups, text as <text>.
#include <cstdio>
#include <sstream>

#include "viz/vector_canvas.h"

namespace viz {

namespace {

std::string num(float v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", double(v));
  std::string s = b;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string rgb(Rgba c) {
  char b[32];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", c.r, c.g, c.b);
  return b;
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default:
        // Control characters are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t') o += c;
    }
  }
  return o;
}

std::string paint_attrs(Rgba fill, const Stroke& s) {
  std::string a;
  a += fill.a > 0 ? " fill=\"" + rgb(fill) + "\"" : std::string(" fill=\"none\"");
  if (fill.a > 0 && fill.a < 255) a += " fill-opacity=\"" + num(fill.a / 255.0f) + "\"";
  if (s.width > 0 && s.color.a > 0) {
    a += " stroke=\"" + rgb(s.color) + "\" stroke-width=\"" + num(s.width) + "\"";
    if (s.color.a < 255) a += " stroke-opacity=\"" + num(s.color.a / 255.0f) + "\"";
    if (s.dash > 0) a += " stroke-dasharray=\"" + num(s.dash) + "\"";
    a += " stroke-linejoin=\"round\"";
  }
  return a;
}

class SvgCanvas : public VectorCanvas {
 public:
  SvgCanvas(float w, float h) {
    out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(w) << "\" height=\"" << num(h)
         << "\" viewBox=\"0 0 " << num(w) << " " << num(h) << "\" font-family=\"DejaVu Sans, sans-serif\">\n";
  }
  void push_clip(const PixelRect& r) override {
    const int id = next_clip_++;
    out_ << "<clipPath id=\"c" << id << "\"><rect x=\"" << num(r.x) << "\" y=\"" << num(r.y) << "\" width=\"" << num(r.w)
         << "\" height=\"" << num(r.h) << "\"/></clipPath>\n<g clip-path=\"url(#c" << id << ")\">\n";
  }
  void pop_clip() override { out_ << "</g>\n"; }
  void path(const std::vector<Vec2>& pts, bool closed, Rgba fill, const Stroke& s) override {
    if (pts.size() < 2) return;
    out_ << "<path d=\"M";
    for (size_t i = 0; i < pts.size(); ++i) out_ << (i ? " L" : "") << num(pts[i][0]) << " " << num(pts[i][1]);
    out_ << (closed ? " Z" : "") << "\"" << paint_attrs(closed ? fill : Rgba{0, 0, 0, 0}, s) << "/>\n";
  }
  void circle(Vec2 c, float r, Rgba fill, const Stroke& s) override {
    out_ << "<circle cx=\"" << num(c[0]) << "\" cy=\"" << num(c[1]) << "\" r=\"" << num(r) << "\"" << paint_attrs(fill, s)
         << "/>\n";
  }
  void rect(const PixelRect& r, Rgba fill, const Stroke& s, float rounding) override {
    out_ << "<rect x=\"" << num(r.x) << "\" y=\"" << num(r.y) << "\" width=\"" << num(r.w) << "\" height=\"" << num(r.h)
         << "\"";
    if (rounding > 0) out_ << " rx=\"" << num(rounding) << "\"";
    out_ << paint_attrs(fill, s) << "/>\n";
  }
  void text(Vec2 baseline, const std::string& s, float px, Rgba color) override {
    out_ << "<text x=\"" << num(baseline[0]) << "\" y=\"" << num(baseline[1]) << "\" font-size=\"" << num(px)
         << "\" fill=\"" << rgb(color) << "\"";
    if (color.a < 255) out_ << " fill-opacity=\"" << num(color.a / 255.0f) << "\"";
    out_ << " xml:space=\"preserve\">" << xml_escape(s) << "</text>\n";
  }
  std::string finish() override {
    out_ << "</svg>\n";
    return out_.str();
  }

 private:
  std::ostringstream out_;
  int next_clip_ = 0;
};

}  // namespace

std::unique_ptr<VectorCanvas> make_svg_canvas(float w, float h) { return std::make_unique<SvgCanvas>(w, h); }

}  // namespace viz
