// The canvas content and picking: which glyphs each layer adds, the box under a point, the
// hover readout of a_i / alpha_j / beta_i, and J/K over the filtered table.
#include <gtest/gtest.h>

#include "app/studio/app_state.h"
#include "app/studio/bev_panel.h"
#include "app/studio/panels.h"
#include "app/studio/studio_actions.h"

using namespace app;

namespace {

model::Scene scene_with_boxes() {
  model::Scene s;
  s.sample_token = "tok";
  for (int i = 0; i < 100; ++i) s.points.push_back({static_cast<float>(i) * 0.1f, 5.f, static_cast<float>(i) * 0.01f, 3.f, 0});
  model::Box car;
  car.cls = model::ObjectClass::car;
  car.category = "vehicle.car";
  car.x = 0;
  car.y = 10;
  car.l = 4;
  car.w = 2;
  car.yaw = 1.5707963267948966;  // length along +y
  car.token = "box_car";
  model::Box ped = car;
  ped.cls = model::ObjectClass::pedestrian;
  ped.category = "human.pedestrian.adult";
  ped.x = 6;
  ped.y = 10;
  ped.l = ped.w = 0.8;
  ped.token = "box_ped";
  s.boxes = {car, ped};
  return s;
}

model::QaRecord record() {
  model::QaRecord r;
  r.id = "tok/single_step/0";
  r.sample_token = "tok";
  r.task = model::Task::single_step;
  r.question = "What is to the right of the car at (0.00, 10.00)?";
  r.answer = "pedestrian <loc>";
  r.target = model::QaObject{"pedestrian", {6, 10}, "box_ped"};
  r.reference = model::QaObject{"car", {0, 10}, "box_car"};
  r.relations = {"right"};
  return r;
}

model::Trace trace() {
  model::Trace t;
  t.qa_id = "tok/single_step/0";
  t.token_c = {{6, 10}, {6.5f, 10}, {20, 20}};
  t.token_a = {2.0f, 1.0f, -0.5f};
  model::TraceProposal p;
  p.o = {6, 10};
  p.p = {6.1f, 10};
  p.alpha = 0.9f;
  p.s = 3;
  p.members = 4;
  t.proposals = {p};
  t.j_star = 0;
  t.p_coarse = model::Vec2f{6.1f, 10};
  t.beta_index = {0, 1};
  t.beta = {0.7f, 0.3f};
  t.pred_xy = model::Vec2f{6.2f, 10};
  t.pred_class = "pedestrian";
  return t;
}

}  // namespace

TEST(BevPanel, EachLayerAddsItsGlyphs) {
  const model::Scene sc = scene_with_boxes();
  const model::QaRecord r = record();
  const model::Trace t = trace();
  BevInputs in;
  in.scene = &sc;
  in.record = &r;
  in.trace = &t;
  Layers all;
  const viz::Panel p = build_bev_panel(in, all);
  ASSERT_FALSE(p.points.empty());
  EXPECT_EQ(p.points[0].xy.size(), sc.points.size());
  ASSERT_EQ(p.boxes.size(), 4u);  // two class boxes, then the reference and the target by role
  EXPECT_EQ(p.boxes[2].label, "reference: car");
  EXPECT_EQ(p.boxes[3].label, "target: pedestrian");
  EXPECT_EQ(p.arrows.size(), 1u);  // reference -> target
  EXPECT_EQ(p.arrows[0].label, "right");
  Layers none;
  for (int i = 0; i < kNumLayerToggles; ++i) layer_flag(none, i) = false;
  const viz::Panel q = build_bev_panel(in, none);
  EXPECT_TRUE(q.points.empty());
  EXPECT_TRUE(q.boxes.empty());
  EXPECT_TRUE(q.arrows.empty());
  EXPECT_LT(q.markers.size(), p.markers.size());  // proposals, j*, p~, truth, p^ gone; ego stays
  EXPECT_LT(q.circles.size(), p.circles.size());  // error rings and N_ref gone
  // a_i colouring adds the point tokens as their own layer.
  Layers ai;
  ai.colour = viz::PointColoring::a_i;
  const viz::Panel a = build_bev_panel(in, ai);
  ASSERT_EQ(a.points.size(), 2u);
  EXPECT_EQ(a.points[1].name, "a_i");
  EXPECT_EQ(a.points[1].xy.size(), t.token_c.size());
  EXPECT_NE(bev_panel_key(in, all), bev_panel_key(in, ai));
}

// The hops toggle (no number key) reaches the canvas: a hop marker on the proposal the hop
// retrieved when on, none when off, and the panel is rebuilt (its key changes).
TEST(BevPanel, HopsToggleDrawsWhereEachHopLanded) {
  const model::Scene sc = scene_with_boxes();
  const model::QaRecord r = record();
  model::Trace t = trace();
  model::TraceHop h;
  h.role = "reference";
  h.j_star = 0;
  t.hops = {h};
  BevInputs in;
  in.scene = &sc;
  in.record = &r;
  in.trace = &t;
  auto hop_markers = [](const viz::Panel& p) {
    int n = 0;
    for (const auto& m : p.markers) n += m.shape == viz::MarkerShape::triangle_up && m.label == "hop 1";
    return n;
  };
  Layers on;
  const viz::Panel p = build_bev_panel(in, on);
  EXPECT_EQ(hop_markers(p), 1);
  Layers off;
  off.hops = false;
  EXPECT_EQ(hop_markers(build_bev_panel(in, off)), 0);
  EXPECT_NE(bev_panel_key(in, on), bev_panel_key(in, off));
  for (const auto& m : p.markers)
    if (m.label == "hop 1") {
      EXPECT_EQ(m.xy, t.proposals[0].p);
    }
}

// The objectness toggle (off at start, no number key) reaches the canvas as its own point
// layer, and the panel is rebuilt when it changes; --layers names it.
TEST(BevPanel, ObjectnessToggleAddsTheObjectLikePoints) {
  const model::Scene sc = scene_with_boxes();
  BevInputs in;
  in.scene = &sc;
  auto has_layer = [](const viz::Panel& p) {
    for (const auto& l : p.points)
      if (l.name == "object-like") return true;
    return false;
  };
  Layers off;
  EXPECT_FALSE(off.objectness);
  EXPECT_FALSE(has_layer(build_bev_panel(in, off)));
  Layers on;
  on.objectness = true;
  EXPECT_TRUE(has_layer(build_bev_panel(in, on)));
  EXPECT_NE(bev_panel_key(in, on), bev_panel_key(in, off));
  StudioArgs a;
  a.layers = "points,objectness";
  AppState s;
  init_state(s, a);
  EXPECT_TRUE(s.layers.objectness);
  EXPECT_TRUE(s.layers.points);
  EXPECT_FALSE(s.layers.boxes);
}

TEST(BevPanel, RoleBoxesFallBackToTheBoxAtTheObjectsCentre) {
  // KITTI ids and hand-built records carry no annotation token: the box at the centre is used.
  const model::Scene sc = scene_with_boxes();
  model::QaRecord r = record();
  r.target->annotation_token.clear();
  r.reference->annotation_token = "not-a-box-token";
  BevInputs in;
  in.scene = &sc;
  in.record = &r;
  const viz::Panel p = build_bev_panel(in, Layers{});
  int roles = 0;
  for (const auto& b : p.boxes) roles += b.label == "target: pedestrian" || b.label == "reference: car";
  EXPECT_EQ(roles, 2);
}

TEST(CanvasTools, BoxUnderThePointHonoursYawAndPrefersTheSmallest) {
  const model::Scene sc = scene_with_boxes();
  ASSERT_NE(box_at(sc, 0.5, 11.8), nullptr);  // inside: length runs along +y
  EXPECT_EQ(box_at(sc, 0.5, 11.8)->token, "box_car");
  EXPECT_EQ(box_at(sc, 1.8, 10.0), nullptr);  // outside the 2 m width
  EXPECT_EQ(box_at(sc, 6.1, 10.1)->token, "box_ped");
  EXPECT_EQ(box_at(sc, 30, 30), nullptr);
}

TEST(CanvasTools, HoverReadsTokensProposalsAndBeta) {
  AppState s;
  s.data.records = {record()};
  s.data.scene = scene_with_boxes();
  s.sides[0].traces = traces_from({trace()}, "t.jsonl");
  s.selected = 0;
  const HoverInfo h = hover_at(s, 0, 6.02, 10.0, 20.0);
  EXPECT_NE(h.box_text.find("pedestrian"), std::string::npos);
  EXPECT_NE(h.box_text.find("box_ped"), std::string::npos);
  EXPECT_NE(h.token_text.find("a_i = 2.000"), std::string::npos);
  EXPECT_NE(h.beta_text.find("beta_i = 0.700"), std::string::npos);
  EXPECT_NE(h.proposal_text.find("alpha_j = 0.900"), std::string::npos);
  EXPECT_NE(h.proposal_text.find("(j*)"), std::string::npos);
  const HoverInfo far = hover_at(s, 0, -30, -30, 20.0);
  EXPECT_TRUE(far.token_text.empty());
  EXPECT_TRUE(far.proposal_text.empty());
}

TEST(StudioActions, JKWalkTheFilteredSortedTable) {
  AppState s;
  for (int k = 0; k < 4; ++k) {
    model::QaRecord r = record();
    r.id = "tok/single_step/" + std::to_string(k);
    r.task = k % 2 ? model::Task::localization : model::Task::single_step;
    s.data.records.push_back(r);
  }
  s.data.reindex();
  refresh_triage(s);
  ASSERT_EQ(s.triage.view.size(), 4u);
  s.triage.filter.task = model::Task::single_step;
  apply_triage_filter(s);
  ASSERT_EQ(s.triage.view.size(), 2u);
  select_relative(s, +1);
  EXPECT_EQ(s.selected, 0);
  select_relative(s, +1);
  EXPECT_EQ(s.selected, 2);  // record 1 is filtered out
  select_relative(s, +1);
  EXPECT_EQ(s.selected, 2);  // stays on the last row
  select_relative(s, -1);
  EXPECT_EQ(s.selected, 0);
  select_by_id(s, "tok/single_step/3");
  EXPECT_EQ(s.selected, 3);
}

TEST(StudioActions, TriageCoversBothSides) {
  AppState s;
  s.data.records = {record()};
  s.data.reindex();
  model::Trace far = trace();
  far.pred_xy = model::Vec2f{9.0f, 10.0f};  // 3 m off the target at (6, 10)
  s.sides[0].traces = traces_from({trace()}, "a.jsonl");
  s.sides[1].traces = traces_from({far}, "b.jsonl");
  refresh_triage(s);
  ASSERT_EQ(s.triage.side_rows[0].size(), 1u);
  ASSERT_EQ(s.triage.side_rows[1].size(), 1u);
  ASSERT_TRUE(s.triage.side_rows[0][0].metrics.error_m && s.triage.side_rows[1][0].metrics.error_m);
  EXPECT_NEAR(*s.triage.side_rows[0][0].metrics.error_m, 0.2, 1e-4);
  EXPECT_NEAR(*s.triage.side_rows[1][0].metrics.error_m, 3.0, 1e-4);
  EXPECT_EQ(s.triage.counts[0].total, 1);
  EXPECT_EQ(s.triage.counts[1].total, 1);
  // Side B's live answer replaces its file's trace, as side A's does.
  s.sides[1].live = trace();
  s.sides[1].live_for = record().id;
  refresh_triage(s);
  EXPECT_NEAR(*s.triage.side_rows[1][0].metrics.error_m, 0.2, 1e-4);
}
