// Vector figures: the SVG and PDF export of the same figure data as the PNG. The SVG is parsed
// (tests/viz/svg_check.py, python3 xml.etree): its drawing elements, and the title, legend and
// labels as <text>. The PDF is rendered back with pdftoppm and compared with the GL renderer's
// PNG of the same figure within a tolerance; a figure without its boxes must fall outside it.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "synthetic.h"
#include "viz/figure_builders.h"
#include "viz/headless.h"
#include "viz/vector_export.h"

namespace {

namespace fs = std::filesystem;

bool have(const char* tool) { return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0; }

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sl_vector_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

// Fraction of pixels whose channels differ by more than `tol` after a 3x3 box blur of both
// (antialiasing and glyph rasterisation differ between llvmpipe and poppler by a pixel).
double differing_fraction(const viz::Image& a, const viz::Image& b, int tol) {
  auto blurred = [](const viz::Image& im, int x, int y, int c) {
    int s = 0, n = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= im.width || yy >= im.height) continue;
        s += im.px(xx, yy)[c];
        ++n;
      }
    return s / n;
  };
  int bad = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      int m = 0;
      for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(blurred(a, x, y, c) - blurred(b, x, y, c)));
      bad += m > tol;
    }
  return double(bad) / double(a.width * a.height);
}

viz::Image pdf_to_image(const viz::Figure& fig, const std::string& name) {
  const fs::path pdf = scratch(name + ".pdf"), png = scratch(name);
  viz::write_vector_figure(pdf.string(), fig, viz::FigureFormat::pdf);
  // One PDF point per figure pixel: 72 dpi gives the PNG's size.
  const std::string cmd = "pdftoppm -r 72 -png -singlefile '" + pdf.string() + "' '" + png.string() + "'";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("pdftoppm failed: " + cmd);
  return viz::read_png(png.string() + ".png");
}

class Vector : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { fx_ = new viz_test::Fixture(viz_test::make_fixture()); }
  static void TearDownTestSuite() {
    delete fx_;
    fs::remove_all(scratch("").parent_path());
  }
  viz::Figure figure(viz::FigureKind kind, bool boxes = true) const {
    viz::FigureOptions opt;
    opt.width = opt.height = 512;
    opt.layers.boxes = boxes;
    return viz::build_figure(kind, fx_->scene, &fx_->qa, &fx_->trace, opt);
  }
  static viz_test::Fixture* fx_;
};
viz_test::Fixture* Vector::fx_ = nullptr;

TEST(VectorFormat, ByExtension) {
  EXPECT_EQ(viz::figure_format_for("a/fig.png"), viz::FigureFormat::png);
  EXPECT_EQ(viz::figure_format_for("fig.SVG"), viz::FigureFormat::svg);
  EXPECT_EQ(viz::figure_format_for("x.pdf"), viz::FigureFormat::pdf);
  EXPECT_FALSE(viz::figure_format_for("x.jpg"));
  EXPECT_FALSE(viz::figure_format_for("x"));
  EXPECT_FALSE(viz::figure_format_for("dir.png/x"));
}

TEST_F(Vector, SvgHoldsTheLayersAndTheTextAsText) {
  if (!have("python3")) GTEST_SKIP() << "python3 not found";
  const viz::Figure fig = figure(viz::FigureKind::qa);
  const fs::path svg = scratch("qa.svg");
  viz::write_vector_figure(svg.string(), fig, viz::FigureFormat::svg);
  const std::string check = "python3 '" + std::string(SL_SOURCE_DIR) + "/tests/viz/svg_check.py' '" + svg.string() +
                            "' --size 512 512 --min path=40 --min circle=3 --min rect=200 --min text=20 --min clipPath=2"
                            " --text 'Q: ' --text 'target: " + fx_->qa.target->cls + "' --text 'true centre'"
                            " --text 'prediction p^' --text 'x (m)'";
  EXPECT_EQ(std::system(check.c_str()), 0) << check;
}

TEST_F(Vector, SvgEscapesText) {
  viz::Figure fig = figure(viz::FigureKind::scene);
  fig.panels[0].title = "a < b & \"c\"";
  const std::string s = viz::figure_svg(fig);
  EXPECT_NE(s.find("a &lt; b &amp; &quot;c&quot;"), std::string::npos);
}

TEST_F(Vector, PdfRendersBackLikeThePng) {
  if (!have("pdftoppm")) GTEST_SKIP() << "pdftoppm (poppler-utils) not found";
  viz::HeadlessRenderer r(512, 512);
  for (viz::FigureKind kind : {viz::FigureKind::qa, viz::FigureKind::beta}) {
    const std::string name = viz::figure_kind_name(kind);
    const viz::Figure fig = figure(kind);
    const viz::Image png = r.render(fig);
    const viz::Image back = pdf_to_image(fig, name);
    ASSERT_EQ(back.width, png.width) << name;
    ASSERT_EQ(back.height, png.height) << name;
    const double same = differing_fraction(png, back, 48);
    EXPECT_LT(same, 0.02) << name << ": " << same * 100 << "% of the pixels differ";
    if (kind == viz::FigureKind::qa) {
      // The tolerance still sees a missing layer.
      const double other = differing_fraction(png, pdf_to_image(figure(kind, false), name + "_noboxes"), 48);
      EXPECT_GT(other, 2 * std::max(same, 0.005)) << "without boxes: " << other * 100 << "%";
    }
    std::printf("%s: %.2f%% of the pixels differ between the PDF and the PNG\n", name.c_str(), same * 100);
  }
}

TEST_F(Vector, PdfKeepsItsText) {
  if (!have("pdftotext")) GTEST_SKIP() << "pdftotext (poppler-utils) not found";
  const fs::path pdf = scratch("text.pdf"), txt = scratch("text.txt");
  viz::write_vector_figure(pdf.string(), figure(viz::FigureKind::qa), viz::FigureFormat::pdf);
  ASSERT_EQ(std::system(("pdftotext '" + pdf.string() + "' '" + txt.string() + "'").c_str()), 0);
  std::ifstream in(txt);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("true centre"), std::string::npos) << text;
  EXPECT_NE(text.find("reference"), std::string::npos) << text;
}

}  // namespace
