// Golden images: every figure kind rendered headless from the fixed fixture and compared
// per pixel to tests/viz/golden/<kind>.png. On failure the rendered image and a diff
// (differing pixels in red over a faded copy) are written next to the test binary.
// SL_UPDATE_GOLDEN=1 rewrites the goldens instead.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "synthetic.h"
#include "viz/figure_builders.h"
#include "viz/headless.h"

namespace {

namespace fs = std::filesystem;

std::string golden_dir() { return std::string(SL_SOURCE_DIR) + "/tests/viz/golden"; }

struct Diff {
  int differing = 0;
  int max_delta = 0;
};

// A pixel differs when a channel is off by more than `tol` (llvmpipe on another CPU may
// round anti-aliased edges differently; layout or colour changes move far more pixels).
Diff compare(const viz::Image& a, const viz::Image& b, int tol, viz::Image* diff) {
  Diff d;
  diff->width = a.width;
  diff->height = a.height;
  diff->rgba.assign(a.rgba.size(), 255);
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    int m = 0;
    for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])));
    d.max_delta = std::max(d.max_delta, m);
    const bool off = m > tol;
    d.differing += off;
    for (int c = 0; c < 3; ++c) diff->rgba[i + c] = off ? (c == 0 ? 255 : 0) : uint8_t(200 + a.rgba[i + c] / 5);
  }
  return d;
}

class Golden : public ::testing::TestWithParam<viz::FigureKind> {
 protected:
  static void SetUpTestSuite() {
    fixture_ = new viz_test::Fixture(viz_test::make_fixture());
    renderer_ = new viz::HeadlessRenderer(512, 512);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete fixture_;
  }
  static viz_test::Fixture* fixture_;
  static viz::HeadlessRenderer* renderer_;
};
viz_test::Fixture* Golden::fixture_ = nullptr;
viz::HeadlessRenderer* Golden::renderer_ = nullptr;

TEST_P(Golden, MatchesStoredImage) {
  const viz::FigureKind kind = GetParam();
  viz::FigureOptions opt;
  opt.width = opt.height = kind == viz::FigureKind::composite ? 1024 : 512;
  const viz::Figure fig = viz::build_figure(kind, fixture_->scene, &fixture_->qa, &fixture_->trace, opt);
  const viz::Image img = renderer_->render(fig);
  ASSERT_EQ(img.width, opt.width);
  ASSERT_EQ(img.height, opt.height);
  const std::string name = viz::figure_kind_name(kind);
  const std::string golden = golden_dir() + "/" + name + ".png";
  const char* update = std::getenv("SL_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    viz::write_png(golden, img);
    GTEST_SKIP() << "rewrote " << golden;
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing: run with SL_UPDATE_GOLDEN=1 and look at it";
  const viz::Image want = viz::read_png(golden);
  ASSERT_EQ(want.width, img.width);
  ASSERT_EQ(want.height, img.height);
  viz::Image diff;
  const Diff d = compare(img, want, 40, &diff);
  const int allowed = img.width * img.height / 500;  // 0.2% of the pixels
  if (d.differing > allowed) {
    const std::string out = fs::current_path().string() + "/viz_golden_" + name;
    viz::write_png(out + "_actual.png", img);
    viz::write_png(out + "_diff.png", diff);
    FAIL() << name << ": " << d.differing << " pixels differ (allowed " << allowed << ", max delta " << d.max_delta
           << "); wrote " << out << "_actual.png and " << out << "_diff.png";
  }
}

INSTANTIATE_TEST_SUITE_P(AllKinds, Golden,
                         ::testing::Values(viz::FigureKind::scene, viz::FigureKind::qa, viz::FigureKind::scores,
                                           viz::FigureKind::alpha, viz::FigureKind::beta,
                                           viz::FigureKind::composite),
                         [](const auto& info) { return std::string(viz::figure_kind_name(info.param)); });

TEST(GoldenCompare, ADifferentFigureFails) {
  // The comparison itself must catch a real change: a scene without boxes is not the scene.
  const auto fx = viz_test::make_fixture();
  viz::HeadlessRenderer r(512, 512);
  viz::FigureOptions opt;
  opt.width = opt.height = 512;
  const viz::Image a = r.render(viz::build_scene_figure(fx.scene, nullptr, nullptr, opt));
  opt.layers.boxes = false;
  const viz::Image b = r.render(viz::build_scene_figure(fx.scene, nullptr, nullptr, opt));
  viz::Image diff;
  EXPECT_GT(compare(a, b, 40, &diff).differing, 512 * 512 / 500);
}

}  // namespace
