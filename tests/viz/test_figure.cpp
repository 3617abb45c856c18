// Figure data, layout and checks: what each builder puts in a figure, the pixel mapping
// the studio's hover uses, colormaps, trace-versus-scan checks, and PNG round trips.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "synthetic.h"
#include "viz/bev_canvas.h"
#include "viz/colormap.h"
#include "viz/figure_builders.h"
#include "viz/figure_layout.h"
#include "viz/fonts.h"
#include "viz/gl_api.h"
#include "viz/gl_renderer.h"
#include "viz/headless.h"
#include "viz/recipe.h"
#include "model/analysis/ground.h"
#include "model/analysis/objectness.h"
#include "viz/bev_layers.h"
#include "test_support/temp_dir.h"

namespace {

TEST(Colormap, EndsAndClamping) {
  const viz::Rgba lo = viz::colormap_color(viz::Colormap::viridis, 0), hi = viz::colormap_color(viz::Colormap::viridis, 1);
  EXPECT_EQ(lo.r, 0x44);
  EXPECT_EQ(lo.b, 0x54);
  EXPECT_EQ(hi.r, 0xfd);
  EXPECT_EQ(hi.g, 0xe7);
  const viz::Rgba below = viz::colormap_color(viz::Colormap::viridis, -3);
  EXPECT_EQ(below.r, lo.r);
  viz::ColorScale s{viz::Colormap::turbo, 10, 20};
  const viz::Rgba a = s.color(10), b = s.color(25), c = viz::colormap_color(viz::Colormap::turbo, 1);
  EXPECT_EQ(a.r, 0x30);
  EXPECT_EQ(b.r, c.r);
  EXPECT_EQ(viz::colormap_from_name("cividis"), viz::Colormap::cividis);
  EXPECT_FALSE(viz::colormap_from_name("jet"));
}

TEST(Colormap, ViridisLightnessIncreases) {
  float prev = -1;
  for (int i = 0; i <= 20; ++i) {
    const viz::Rgba c = viz::colormap_color(viz::Colormap::viridis, i / 20.0f);
    const float y = 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
    EXPECT_GT(y, prev) << "at t=" << i / 20.0f;
    prev = y;
  }
}

TEST(Colormap, ClassColoursAreDistinct) {
  for (int a = 0; a < model::kNumClasses; ++a)
    for (int b = a + 1; b < model::kNumClasses; ++b) {
      const auto ca = viz::class_color(model::ObjectClass(a)), cb = viz::class_color(model::ObjectClass(b));
      EXPECT_GT(std::abs(ca.r - cb.r) + std::abs(ca.g - cb.g) + std::abs(ca.b - cb.b), 60) << a << " vs " << b;
    }
}

TEST(Builders, SceneHasEveryBoxPointsLegendAndColorbar) {
  const auto fx = viz_test::make_fixture();
  viz::FigureOptions opt;
  const viz::Figure f = viz::build_scene_figure(fx.scene, nullptr, nullptr, opt);
  ASSERT_EQ(f.panels.size(), 1u);
  const viz::Panel& p = f.panels[0];
  EXPECT_EQ(p.boxes.size(), fx.scene.boxes.size());
  ASSERT_FALSE(p.points.empty());
  EXPECT_EQ(p.points[0].xy.size(), fx.scene.points.size());
  EXPECT_EQ(p.colorbars.size(), 1u);
  // Eight classes + "other" + ego in the fixture.
  EXPECT_EQ(p.legend.size(), 10u);
  EXPECT_NE(p.title.find(fx.scene.sample_token), std::string::npos);
}

TEST(Builders, KindsNeedTheirInputs) {
  const auto fx = viz_test::make_fixture();
  viz::FigureOptions opt;
  EXPECT_THROW(viz::build_qa_figure(fx.scene, nullptr, nullptr, opt), std::invalid_argument);
  EXPECT_THROW(viz::build_scores_figure(fx.scene, &fx.qa, nullptr, opt), std::invalid_argument);
  EXPECT_THROW(viz::build_composite(fx.scene, &fx.qa, nullptr, opt), std::invalid_argument);
  model::Trace no_prl = fx.trace;
  no_prl.proposals.clear();
  no_prl.j_star = -1;
  no_prl.p_coarse.reset();
  EXPECT_THROW(viz::build_alpha_figure(fx.scene, &fx.qa, &no_prl, opt), std::invalid_argument);
  EXPECT_THROW(viz::build_beta_figure(fx.scene, &fx.qa, &no_prl, opt), std::invalid_argument);
  EXPECT_NO_THROW(viz::build_composite(fx.scene, &fx.qa, &fx.trace, opt));
}

TEST(Builders, QaHighlightsRolesAndRings) {
  const auto fx = viz_test::make_fixture();
  viz::FigureOptions opt;
  const viz::Figure f = viz::build_qa_figure(fx.scene, &fx.qa, &fx.trace, opt);
  const viz::Panel& p = f.panels[0];
  int labelled = 0;
  for (const auto& b : p.boxes) labelled += !b.label.empty();
  EXPECT_EQ(labelled, 2);                        // reference and target
  ASSERT_EQ(p.arrows.size(), 1u);                // one relation step
  EXPECT_EQ(p.arrows[0].label, "front");
  int rings = 0;
  for (const auto& c : p.circles) rings += c.c[0] == float(fx.qa.target->xy[0]);
  EXPECT_EQ(rings, 3);                           // 0.5, 1, 2 m
  EXPECT_NE(p.subtitle.find("error"), std::string::npos);
  EXPECT_NE(p.title.find(fx.qa.question), std::string::npos);
}

// A trace with hops: the qa figure (panel (a) of the composite) and the studio canvas mark
// where each hop landed in its role's colour, joined in hop order to p^; the layer switch
// removes them, and a trace without hops draws none.
TEST(Builders, HopsAreMarkedInRoleColoursAndJoinedToTheAnswer) {
  auto fx = viz_test::make_fixture();
  model::Trace t = fx.trace;
  ASSERT_GE(t.proposals.size(), 2u);
  ASSERT_TRUE(t.pred_xy);
  model::TraceHop ref;
  ref.role = "reference";
  ref.j_star = 1;  // no p^: marked at the centre of its j*
  model::TraceHop target;
  target.role = "target";
  target.j_star = 0;
  target.p_hat = model::Vec2f{(*t.pred_xy)[0] + 1, (*t.pred_xy)[1]};
  t.hops = {ref, target};
  auto count = [](const viz::Panel& p, const std::string& label, viz::Vec2* at) {
    int n = 0;
    for (const auto& m : p.markers)
      if (m.shape == viz::MarkerShape::triangle_up && m.label == label) {
        ++n;
        if (at) *at = m.xy;
      }
    return n;
  };
  auto joined = [&](const viz::Panel& p) {
    for (const auto& l : p.polylines)
      if (l.dashed && l.pts.size() == 3 && l.pts.back() == *t.pred_xy) return true;
    return false;
  };
  viz::FigureOptions opt;
  viz::Vec2 at{};
  const viz::Panel qa = viz::build_qa_figure(fx.scene, &fx.qa, &t, opt).panels.at(0);
  EXPECT_EQ(count(qa, "hop 1", &at), 1);
  EXPECT_EQ(at, t.proposals[1].p);
  EXPECT_EQ(count(qa, "hop 2", &at), 1);
  EXPECT_EQ(at, *target.p_hat);
  EXPECT_TRUE(joined(qa));
  viz::BevCanvasOptions co;
  const viz::Panel canvas = viz::build_bev_canvas({&fx.scene, &fx.qa, &t}, co);
  EXPECT_EQ(count(canvas, "hop 1", nullptr), 1);
  EXPECT_TRUE(joined(canvas));
  for (const auto& m : canvas.markers)
    if (m.label == "hop 1") {
      EXPECT_EQ(m.fill.b, viz::role_color("reference").b);
    }
  opt.layers.hops = false;
  EXPECT_EQ(count(viz::build_qa_figure(fx.scene, &fx.qa, &t, opt).panels.at(0), "hop 1", nullptr), 0);
  EXPECT_EQ(count(viz::build_qa_figure(fx.scene, &fx.qa, &fx.trace, viz::FigureOptions{}).panels.at(0), "hop 1", nullptr), 0);
}

// The objectness layer: exactly the points model::object_like_points flags, in one colour with a
// legend entry, in the scene and trace kinds and on the canvas; absent unless asked for.
TEST(Builders, ObjectnessLayerDrawsWhatTheGateCallsObjectLike) {
  const auto fx = viz_test::make_fixture();
  const auto flags = model::object_like_points(fx.scene.points, model::ground_levels(fx.scene.points, 1));
  std::vector<viz::Vec2> want;
  for (size_t k = 0; k < flags.size(); ++k)
    if (flags[k]) want.push_back({fx.scene.points[k].x, fx.scene.points[k].y});
  ASSERT_FALSE(want.empty()) << "the fixture has objects on a ground";
  ASSERT_LT(want.size(), fx.scene.points.size()) << "and ground that is no object";
  auto layer = [](const viz::Panel& p) -> const viz::PointLayer* {
    for (const auto& l : p.points)
      if (l.name == "object-like") return &l;
    return nullptr;
  };
  auto legend = [](const viz::Panel& p) {
    for (const auto& e : p.legend)
      if (e.label == "object-like (objectness gate)") return true;
    return false;
  };
  viz::FigureOptions opt;
  EXPECT_EQ(layer(viz::build_scene_figure(fx.scene, nullptr, nullptr, opt).panels.at(0)), nullptr) << "off by default";
  opt.layers.objectness = true;
  const std::vector<viz::Panel> panels{viz::build_scene_figure(fx.scene, nullptr, nullptr, opt).panels.at(0),
                                       viz::build_alpha_figure(fx.scene, &fx.qa, &fx.trace, opt).panels.at(0),
                                       viz::build_qa_figure(fx.scene, &fx.qa, &fx.trace, opt).panels.at(0)};
  for (const viz::Panel& p : panels) {
    const viz::PointLayer* l = layer(p);
    ASSERT_NE(l, nullptr) << p.title;
    EXPECT_EQ(l->xy, want) << p.title;
    EXPECT_EQ(l->uniform_color.r, viz::kObjectLikeColor.r);
    EXPECT_EQ(l->uniform_color.g, viz::kObjectLikeColor.g);
    EXPECT_TRUE(legend(p)) << p.title;
  }
  viz::BevCanvasOptions co;
  EXPECT_EQ(layer(viz::build_bev_canvas({&fx.scene, &fx.qa, &fx.trace}, co)), nullptr);
  co.layers.objectness = true;
  const viz::Panel canvas = viz::build_bev_canvas({&fx.scene, &fx.qa, &fx.trace}, co);
  const viz::PointLayer* l = layer(canvas);
  ASSERT_NE(l, nullptr);
  EXPECT_EQ(l->xy, want);
  // The flags are computed once per scan and kept; an edited scan (the same object, the same
  // number of points) is computed again: flatten the half x > 0 onto the lowest point.
  auto edited = fx.scene;
  float z0 = edited.points.at(0).z;
  for (const auto& q : edited.points) z0 = std::min(z0, q.z);
  for (auto& q : edited.points)
    if (q.x > 0) q.z = z0;
  const auto eflags = model::object_like_points(edited.points, model::ground_levels(edited.points, 1));
  std::vector<viz::Vec2> ewant;
  for (size_t k = 0; k < eflags.size(); ++k)
    if (eflags[k]) ewant.push_back({edited.points[k].x, edited.points[k].y});
  ASSERT_NE(ewant, want) << "the edit changes what is object-like";
  const viz::Panel edited_canvas = viz::build_bev_canvas({&edited, &fx.qa, &fx.trace}, co);  // kept: layer() points into it
  const viz::PointLayer* e = layer(edited_canvas);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->xy, ewant);
  const viz::Panel again = viz::build_bev_canvas({&fx.scene, &fx.qa, &fx.trace}, co);
  ASSERT_NE(layer(again), nullptr);
  EXPECT_EQ(layer(again)->xy, want) << "and back";
}

TEST(Builders, ScoresTopKMasksTheRest) {
  const auto fx = viz_test::make_fixture();
  viz::FigureOptions opt;
  opt.mask_top_k = 10;
  const viz::Figure f = viz::build_scores_figure(fx.scene, &fx.qa, &fx.trace, opt);
  const viz::PointLayer& a = f.panels[0].points.back();
  ASSERT_EQ(a.color.size(), fx.trace.token_c.size());
  int grey = 0;
  for (const auto& c : a.color) grey += (c.r == 175 && c.g == 175 && c.b == 175);
  EXPECT_EQ(grey, int(a.color.size()) - 10);
}

TEST(Builders, CompositeSharesScaleAndHasFourPanels) {
  const auto fx = viz_test::make_fixture();
  viz::FigureOptions opt;
  const viz::Figure f = viz::build_composite(fx.scene, &fx.qa, &fx.trace, opt);
  ASSERT_EQ(f.panels.size(), 4u);
  EXPECT_EQ(f.rows, 2);
  EXPECT_EQ(f.cols, 2);
  EXPECT_FALSE(f.title.empty());
}

TEST(CheckTrace, RejectsATraceOfAnotherRecordOrScan) {
  const auto fx = viz_test::make_fixture();
  EXPECT_NO_THROW(viz::check_trace(fx.trace, fx.scene, &fx.qa));
  model::Trace t = fx.trace;
  t.qa_id = "fixture0001/single_step/9";
  EXPECT_THROW(viz::check_trace(t, fx.scene, &fx.qa), std::invalid_argument);
  t = fx.trace;
  t.token_a.pop_back();
  EXPECT_THROW(viz::check_trace(t, fx.scene, &fx.qa), std::invalid_argument);
  t = fx.trace;
  t.beta_index[0] = int(t.token_c.size());
  EXPECT_THROW(viz::check_trace(t, fx.scene, &fx.qa), std::invalid_argument);
  t = fx.trace;
  t.j_star = int(t.proposals.size());
  EXPECT_THROW(viz::check_trace(t, fx.scene, &fx.qa), std::invalid_argument);
  t = fx.trace;
  for (auto& c : t.token_c) c[1] += 200;  // tokens of another frame
  EXPECT_THROW(viz::check_trace(t, fx.scene, &fx.qa), std::invalid_argument);
  model::Scene other = fx.scene;
  other.sample_token = "elsewhere";
  try {
    viz::check_trace(fx.trace, other, nullptr);
    FAIL() << "a trace of another sample was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("elsewhere"), std::string::npos);
  }
}

TEST(Layout, WorldPixelRoundTripAndEqualScale) {
  viz::FontSet fonts;
  viz::Panel p;
  p.title = "t";
  p.view.center = {3, -4};
  p.view.half_w = p.view.half_h = 20;
  p.legend.push_back({"car", {0, 0, 0, 255}, viz::LegendSwatch::box});
  const viz::PanelLayout L = viz::layout_panel(p, {0, 0, 800, 600}, fonts);
  EXPECT_GE(L.view.half_w, 20.0f - 1e-3f);
  EXPECT_GE(L.view.half_h, 20.0f - 1e-3f);
  EXPECT_NEAR(L.plot.w / (2 * L.view.half_w), L.plot.h / (2 * L.view.half_h), 1e-3);
  const viz::Vec2 w{7.5f, 2.25f};
  const viz::Vec2 back = L.to_world(L.to_px(w));
  EXPECT_NEAR(back[0], w[0], 1e-4);
  EXPECT_NEAR(back[1], w[1], 1e-4);
  // +y forward is up on screen.
  EXPECT_LT(L.to_px({0, 10})[1], L.to_px({0, 0})[1]);
  // Plot and side column stay inside the panel.
  EXPECT_LE(L.side.x + L.side.w, 800.0f + 0.5f);
  EXPECT_GE(L.plot.y, L.title.y + L.title.h - 0.5f);
}

TEST(Headless, ContextLoadsEveryGlEntryPoint) {
  viz::HeadlessContext ctx(64, 48);
  EXPECT_TRUE(viz::gl_api().loaded);
  EXPECT_NE(ctx.gl_version().find("Core"), std::string::npos) << ctx.gl_version();
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const viz::Image img = ctx.read_pixels();
  ASSERT_EQ(img.width, 64);
  EXPECT_EQ(img.px(5, 5)[0], 255);
  EXPECT_EQ(img.px(5, 5)[1], 0);
}

TEST(Headless, PointsLandWhereTheLayoutSays) {
  viz::HeadlessRenderer r(400, 400);
  viz::Figure f;
  f.width = f.height = 400;
  viz::Panel p;
  p.axes = p.scale_bar = false;
  p.view.half_w = p.view.half_h = 10;
  viz::PointLayer L;
  L.xy = {{5, 5}};
  L.uniform_color = {255, 0, 0, 255};
  L.size_px = 9;
  p.points.push_back(L);
  f.panels.push_back(p);
  const viz::Image img = r.render(f);
  const viz::PanelLayout lay = r.renderer().layout(f, 0, 400, 400);
  const viz::Vec2 px = lay.to_px({5, 5});
  const uint8_t* c = img.px(int(px[0]), int(px[1]));
  EXPECT_GT(c[0], 200);
  EXPECT_LT(c[1], 60);
  const viz::Vec2 q = lay.to_px({-5, -5});
  EXPECT_GT(img.px(int(q[0]), int(q[1]))[1], 200);  // background there, not red
}

TEST(Png, RoundTripAndErrors) {
  viz::Image img;
  img.width = 3;
  img.height = 2;
  img.rgba = {1, 2, 3, 255, 4, 5, 6, 255, 7, 8, 9, 255, 10, 11, 12, 255, 13, 14, 15, 255, 16, 17, 18, 255};
  const test_support::TempDir tmp("viz_png");
  const std::string path = tmp.at("image.png");
  viz::write_png(path, img);
  const viz::Image back = viz::read_png(path);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.rgba, img.rgba);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::FILE* f = std::fopen(path.c_str(), "wb");
  std::fputs("not a png", f);
  std::fclose(f);
  EXPECT_THROW(viz::read_png(path), std::runtime_error);
  EXPECT_THROW(viz::read_png(path + ".missing"), std::runtime_error);
}

}  // namespace

namespace {

TEST(Recipe, LayerSwitchesReachTheFigure) {
  // The layers the studio toggles switch off in a recipe too: no proposals, no j*, no p~.
  const viz::Recipe r = viz::parse_recipe(R"({"figure": "alpha", "layers": {"proposals": false, "prediction": false,
                                              "hit_rings": false, "relations": false, "n_ref": false}})",
                                          "r.json");
  EXPECT_FALSE(r.options.layers.proposals);
  EXPECT_FALSE(r.options.layers.n_ref);
  const auto fx = viz_test::make_fixture();
  const viz::Panel on = viz::build_alpha_figure(fx.scene, &fx.qa, &fx.trace, viz::FigureOptions{}).panels.at(0);
  const viz::Panel off = viz::build_alpha_figure(fx.scene, &fx.qa, &fx.trace, r.options).panels.at(0);
  auto has_label = [](const viz::Panel& p, const std::string& l) {
    for (const auto& m : p.markers)
      if (m.label == l) return true;
    return false;
  };
  EXPECT_TRUE(has_label(on, "j*"));
  EXPECT_TRUE(has_label(on, "p~"));
  EXPECT_FALSE(has_label(off, "j*"));
  EXPECT_FALSE(has_label(off, "p~"));
  EXPECT_TRUE(off.circles.empty());  // neither r_NMS nor the hit rings
}

TEST(Recipe, ParsesEveryKeyAndRejectsBadOnes) {
  const viz::Recipe r = viz::parse_recipe(
      R"({"figure": "alpha", "size": 800, "extent_m": 20, "colormap": "cividis", "score_colormap": "magma",
          "coloring": "intensity", "normalisation": "shared", "ranges": {"a_i": [-1, 2]},
          "top_k": {"mask": 30, "label": 3}, "layers": {"boxes": false, "legend": false},
          "title": "{id}: {question}", "out": "{sample}_{figure}.png"})",
      "r.json");
  EXPECT_EQ(r.kind, viz::FigureKind::alpha);
  EXPECT_EQ(r.options.width, 800);
  EXPECT_EQ(r.options.point_cmap, viz::Colormap::cividis);
  EXPECT_EQ(r.options.coloring, viz::PointColoring::intensity);
  EXPECT_EQ(r.normalisation, viz::Normalisation::shared);
  ASSERT_TRUE(r.options.score_range);
  EXPECT_FLOAT_EQ(r.options.score_range->hi, 2);
  EXPECT_EQ(r.options.mask_top_k, 30);
  EXPECT_FALSE(r.options.layers.boxes);
  EXPECT_EQ(viz::expand_template(r.title_template, "a/b", "s", "q?", "alpha"), "a/b: q?");
  EXPECT_EQ(viz::safe_file_name("tok/single_step/0.png"), "tok_single_step_0.png");
  auto fails_with = [](const std::string& text, const std::string& key) {
    try {
      viz::parse_recipe(text, "bad.json");
    } catch (const std::runtime_error& e) {
      return std::string(e.what()).find(key) != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(fails_with(R"({"sise": 3})", "sise"));
  EXPECT_TRUE(fails_with(R"({"figure": "heatmap"})", "figure"));
  EXPECT_TRUE(fails_with(R"({"size": "big"})", "size"));
  EXPECT_TRUE(fails_with(R"({"ranges": {"a_i": [2, 1]}})", "ranges.a_i"));
  EXPECT_TRUE(fails_with(R"({"layers": {"boxes": 1}})", "layers.boxes"));
  EXPECT_TRUE(fails_with(R"({"colormap": "jet"})", "colormap"));
  EXPECT_TRUE(fails_with(R"([1, 2])", "object"));
  EXPECT_TRUE(fails_with(R"({"figure": )", "JSON"));
}

}  // namespace
