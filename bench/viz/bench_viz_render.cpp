// Steady-state cost of one 1024x1024 figure in a warm process (context, shaders and fonts
// already built): build the figure data, draw it, read the pixels, encode the PNG.
// A 35k-point, 21-box fixture scan; the trace figures use its constructed trace.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "synthetic.h"
#include "viz/figure_builders.h"
#include "viz/headless.h"

namespace {

const viz_test::Fixture& fixture() {
  static const viz_test::Fixture f = viz_test::make_fixture(35000);
  return f;
}

viz::HeadlessRenderer& renderer() {
  static viz::HeadlessRenderer r(1024, 1024);
  return r;
}

void BM_Figure(benchmark::State& st, viz::FigureKind kind, bool png) {
  const auto& fx = fixture();
  viz::FigureOptions opt;
  const std::string out = (std::filesystem::temp_directory_path() / "bench_viz.png").string();
  renderer().render(viz::build_figure(kind, fx.scene, &fx.qa, &fx.trace, opt));  // warm-up (JIT)
  for (auto _ : st) {
    const viz::Figure f = viz::build_figure(kind, fx.scene, &fx.qa, &fx.trace, opt);
    const viz::Image img = renderer().render(f);
    if (png) viz::write_png(out, img);
    benchmark::DoNotOptimize(img.rgba.data());
  }
  st.SetLabel(std::to_string(fx.scene.points.size()) + " points");
}

// PNG encoding alone of the 1024x1024 scene figure: time and file size per zlib level,
// strategy and row filter (what write_png's defaults were chosen from).
void BM_Png(benchmark::State& st, viz::PngOptions po) {
  const auto& fx = fixture();
  const viz::Image img = renderer().render(viz::build_figure(viz::FigureKind::scene, fx.scene, &fx.qa, &fx.trace, {}));
  const std::string out = (std::filesystem::temp_directory_path() / "bench_viz_png.png").string();
  for (auto _ : st) viz::write_png(out, img, po);
  st.counters["KiB"] = double(std::filesystem::file_size(out)) / 1024.0;
}

using F = viz::PngFilter;
using S = viz::PngStrategy;
BENCHMARK_CAPTURE(BM_Png, l1_none, viz::PngOptions{1, F::none, S::standard})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Png, l1_none_rle, viz::PngOptions{1, F::none, S::rle})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Png, l1_up, viz::PngOptions{1, F::up, S::standard})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Png, l1_up_rle, viz::PngOptions{1, F::up, S::rle})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Png, l1_sub_rle, viz::PngOptions{1, F::sub, S::rle})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Png, l1_paeth, viz::PngOptions{1, F::paeth, S::standard})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Png, l1_adaptive, viz::PngOptions{1, F::adaptive, S::standard})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Png, l1_none_huffman, viz::PngOptions{1, F::none, S::huffman_only})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Png, l0_none, viz::PngOptions{0, F::none, S::standard})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Png, l3_none, viz::PngOptions{3, F::none, S::standard})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Png, l6_none, viz::PngOptions{6, F::none, S::standard})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Png, l6_adaptive, viz::PngOptions{6, F::adaptive, S::standard})->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(BM_Figure, scene_render, viz::FigureKind::scene, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Figure, scene_render_png, viz::FigureKind::scene, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Figure, composite_render_png, viz::FigureKind::composite, true)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
