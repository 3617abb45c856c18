// place_labels: labels that would sit on one another, on a marker or past the plot's edge move
// to a free spot; labels with room keep theirs.
#include <gtest/gtest.h>

#include "viz/fonts.h"
#include "viz/label_placement.h"

namespace {

using namespace viz;

struct Placed {
  Panel panel;
  PanelLayout L;
  std::vector<PlacedLabel> labels;
};

TextLabel text_at(Vec2 xy, const std::string& s) {
  TextLabel t;
  t.xy = xy;
  t.text = s;
  return t;
}

Placed place(Panel p) {
  static FontSet fonts;
  const TextPixels tp = text_pixels_for(800, 800);
  fonts.ensure({tp.small, tp.normal, tp.large});
  Placed out{std::move(p), {}, {}};
  out.L = layout_panel(out.panel, {0, 0, 800, 800}, fonts);
  out.labels = place_labels(out.panel, out.L, tp, fonts);
  return out;
}

Panel base() {
  Panel p;
  p.view = {{0, 0}, 20, 20};
  return p;
}

bool inside(const PixelRect& r, const PixelRect& plot) {
  return r.x >= plot.x && r.y >= plot.y && r.x + r.w <= plot.x + plot.w && r.y + r.h <= plot.y + plot.h;
}

}  // namespace

TEST(LabelPlacement, LabelsWithRoomKeepTheirPlace) {
  Panel p = base();
  p.texts = {text_at({-10, 10}, "p~"), text_at({10, -10}, "N_ref")};
  Marker m;
  m.xy = {0, 0};
  m.label = "p^";
  p.markers = {m};
  const Placed r = place(p);
  ASSERT_EQ(r.labels.size(), 3u);
  for (const auto& l : r.labels) EXPECT_FALSE(l.moved);
  // Drawing order: markers' labels, then texts.
  EXPECT_EQ(r.labels[0].source, LabelSource::marker);
  EXPECT_EQ(r.labels[1].source, LabelSource::text);
}

TEST(LabelPlacement, LabelsAtOnePointDoNotOverlap) {
  Panel p = base();
  p.texts = {text_at({1, 1}, "p~"), text_at({1, 1}, "N_ref (12 points)"), text_at({1.2f, 1.1f}, "intermediate: car")};
  const Placed r = place(p);
  ASSERT_EQ(r.labels.size(), 3u);
  EXPECT_FALSE(r.labels[0].moved) << "the first keeps its place";
  EXPECT_TRUE(r.labels[1].moved);
  for (size_t i = 0; i < r.labels.size(); ++i)
    for (size_t k = i + 1; k < r.labels.size(); ++k)
      EXPECT_FALSE(rects_overlap(r.labels[i].rect, r.labels[k].rect)) << i << " and " << k;
}

TEST(LabelPlacement, ALabelLeavesAMarkerThatIsNotItsOwn) {
  Panel p = base();
  Marker ego;
  ego.xy = {0, 0};
  ego.shape = MarkerShape::ego;
  ego.size_px = 30;
  p.markers = {ego};
  TextLabel t = text_at({0, 0}, "p~");
  t.anchor = Anchor::center;
  t.offset_px = {0, 0};
  p.texts = {t};
  const Placed r = place(p);
  ASSERT_EQ(r.labels.size(), 1u);
  EXPECT_TRUE(r.labels[0].moved);
  const Vec2 c = r.L.to_px({0, 0});
  const PixelRect glyph{c[0] - 15, c[1] - 15, 30, 30};
  EXPECT_FALSE(rects_overlap(r.labels[0].rect, glyph));
}

TEST(LabelPlacement, ALabelAtThePlotEdgeStaysInside) {
  Panel p = base();
  BoxGlyph b;
  b.c = {18.8f, 19.2f};  // inside the plot, its label above the top edge at first
  b.l = 2;
  b.w = 1;
  b.label = "reference: pedestrian";
  p.boxes = {b};
  p.texts = {text_at({19.9f, 0}, "a long label at the right edge")};
  const Placed r = place(p);
  ASSERT_EQ(r.labels.size(), 2u);
  for (const auto& l : r.labels) EXPECT_TRUE(inside(l.rect, r.L.plot)) << int(l.source);
}
