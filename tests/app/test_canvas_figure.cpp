// The studio canvas and the `render` figures draw one set of layers (viz/bev_layers.h): with the
// same layers on, the same record and the same view, the canvas and each figure kind give the
// same pixels. Also: the N_ref circle is centred on p_j*, where the beta tokens are.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "app/studio/app_state.h"
#include "app/studio/bev_panel.h"
#include "synthetic.h"
#include "viz/bev_layers.h"
#include "viz/figure_builders.h"
#include "viz/headless.h"

using namespace app;

namespace {

constexpr int kSize = 640;

Layers only(std::initializer_list<bool Layers::*> on) {
  Layers l;
  for (int i = 0; i < kNumLayerToggles; ++i) layer_flag(l, i) = false;
  l.range_rings = false;
  for (auto m : on) l.*m = true;
  return l;
}

// The same chrome and view on both sides, so only the layers can differ.
viz::Image render(viz::HeadlessRenderer& r, viz::Panel p, const BevView& view) {
  p.title.clear();
  p.subtitle.clear();
  p.legend.clear();
  p.colorbars.clear();
  p.axes = false;
  p.scale_bar = false;
  p.background = p.plot_background = viz::Rgba{250, 250, 250, 255};
  set_panel_view(p, view);
  viz::Figure f;
  f.width = f.height = kSize;
  f.panels.push_back(std::move(p));
  return r.render(f);
}

struct Compared {
  int differing = 0;  // pixels not exactly equal
  int drawn = 0;      // pixels off the background in the canvas image
};

Compared compare(const viz::Image& a, const viz::Image& b) {
  Compared c;
  for (size_t i = 0; i + 3 < a.rgba.size(); i += 4) {
    bool same = true, bg = true;
    for (int k = 0; k < 3; ++k) {
      same = same && a.rgba[i + k] == b.rgba[i + k];
      bg = bg && a.rgba[i + k] == 250;
    }
    c.differing += !same;
    c.drawn += !bg;
  }
  return c;
}

class CanvasFigure : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fx_ = new viz_test::Fixture(viz_test::make_fixture());
    renderer_ = new viz::HeadlessRenderer(kSize, kSize);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete fx_;
  }

  BevInputs inputs(viz::PointColoring c) const {
    BevInputs in;
    in.scene = &fx_->scene;
    in.record = &fx_->qa;
    in.trace = &fx_->trace;
    in.point_range = viz::scan_range(fx_->scene.points, c);
    in.score_range = viz::token_score_range(fx_->trace);
    return in;
  }
  // A view around the target, as the studio's fit would give.
  BevView view() const {
    BevView v;
    v.cx = fx_->qa.target->xy[0];
    v.cy = fx_->qa.target->xy[1];
    v.scale = 14;
    v.rect = {0, 0, float(kSize), float(kSize)};
    return v;
  }
  // The figure at 1024 pixels (glyph scale 1, the canvas' scale) with `layers`.
  viz::Panel figure(viz::FigureKind kind, viz::FigureLayers layers) const {
    viz::FigureOptions opt;
    opt.width = opt.height = 1024;
    layers.legend = layers.colorbar = false;
    opt.layers = layers;
    return viz::build_figure(kind, fx_->scene, &fx_->qa, &fx_->trace, opt).panels.at(0);
  }
  Compared canvas_vs_figure(const Layers& l, viz::FigureKind kind, const viz::FigureLayers& fl) const {
    BevInputs in = inputs(l.colour);
    const viz::Image a = render(*renderer_, build_bev_panel(in, l), view());
    const viz::Image b = render(*renderer_, figure(kind, fl), view());
    return compare(a, b);
  }

  static viz_test::Fixture* fx_;
  static viz::HeadlessRenderer* renderer_;
};
viz_test::Fixture* CanvasFigure::fx_ = nullptr;
viz::HeadlessRenderer* CanvasFigure::renderer_ = nullptr;

viz::FigureLayers figure_layers(std::initializer_list<bool viz::FigureLayers::*> off) {
  viz::FigureLayers l;
  for (auto m : off) l.*m = false;
  return l;
}

using FL = viz::FigureLayers;

// Each shared layer against the figure kind that draws it, everything else off on both sides.
struct SharedCase {
  const char* what;
  Layers canvas;
  viz::FigureKind kind;
  viz::FigureLayers figure;
  int min_drawn;  // pixels the layers must cover (the comparison is not of two empty plots)
};

std::vector<SharedCase> shared_cases() {
  Layers scan = only({&Layers::points});
  scan.range_rings = true;
  Layers beta = only({&Layers::points, &Layers::n_ref});
  beta.colour = viz::PointColoring::beta;
  Layers scores = only({&Layers::points});
  scores.colour = viz::PointColoring::a_i;
  return {
      {"boxes with roles, relations from the query point, truth, p^, hit rings",
       only({&Layers::boxes, &Layers::arrows, &Layers::pred_truth, &Layers::error_rings}), viz::FigureKind::qa,
       figure_layers({&FL::points}), 2000},
      {"the scan by height and the range rings", scan, viz::FigureKind::scene, figure_layers({&FL::boxes}), 2000},
      {"proposals by alpha_j, j*, r_NMS, p~", only({&Layers::proposals}), viz::FigureKind::alpha,
       figure_layers({&FL::points, &FL::boxes, &FL::prediction, &FL::hit_rings}), 500},
      {"beta on N_ref and the r_agg circle", beta, viz::FigureKind::beta,
       figure_layers({&FL::boxes, &FL::proposals, &FL::prediction, &FL::hit_rings}), 2000},
      {"a_i on the point tokens", scores, viz::FigureKind::scores, figure_layers({&FL::boxes}), 2000},
  };
}

TEST_F(CanvasFigure, SharedLayersMatchTheFigurePixelForPixel) {
  for (const SharedCase& c : shared_cases()) {
    SCOPED_TRACE(c.what);
    const Compared d = canvas_vs_figure(c.canvas, c.kind, c.figure);
    EXPECT_GT(d.drawn, c.min_drawn);
    EXPECT_EQ(d.differing, 0);
  }
}

TEST_F(CanvasFigure, ALayerOnOneSideOnlyIsSeen) {
  // The comparison catches a difference: the canvas with its proposals against the qa figure.
  const Layers l = only({&Layers::boxes, &Layers::arrows, &Layers::pred_truth, &Layers::error_rings, &Layers::proposals});
  const Compared c = canvas_vs_figure(l, viz::FigureKind::qa, figure_layers({&viz::FigureLayers::points}));
  EXPECT_GT(c.differing, 200);
}

TEST_F(CanvasFigure, NRefCircleIsCentredOnTheSelectedProposal) {
  // p~ 3.9 m away from p_j*: the circle must stay on p_j*, where N_ref's tokens are.
  model::Trace t = fx_->trace;
  ASSERT_GE(t.j_star, 0);
  const viz::Vec2 pj = t.proposals[size_t(t.j_star)].p;
  t.p_coarse = model::Vec2f{pj[0] + 3.0f, pj[1] + 2.5f};
  BevInputs in = inputs(viz::PointColoring::beta);
  in.trace = &t;
  const float r_agg = viz::trace_r_agg(t);
  auto n_ref_circle = [&](const viz::Panel& p) -> const viz::CircleGlyph* {
    for (const auto& c : p.circles)
      if (std::fabs(c.r - r_agg) < 1e-6f) return &c;
    return nullptr;
  };
  viz::FigureOptions opt;
  const viz::Panel canvas = build_bev_panel(in, only({&Layers::n_ref}));
  const viz::Panel fig = viz::build_beta_figure(fx_->scene, &fx_->qa, &t, opt).panels.at(0);
  for (const viz::Panel* p : {&canvas, &fig}) {
    const viz::CircleGlyph* c = n_ref_circle(*p);
    ASSERT_NE(c, nullptr);
    EXPECT_FLOAT_EQ(c->c[0], pj[0]);
    EXPECT_FLOAT_EQ(c->c[1], pj[1]);
    for (int i : t.beta_index)  // every N_ref token inside the circle drawn
      EXPECT_LE(std::hypot(t.token_c[size_t(i)][0] - c->c[0], t.token_c[size_t(i)][1] - c->c[1]), r_agg + 1e-4f);
  }
}

}  // namespace
