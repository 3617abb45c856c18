// --screenshot: the whole UI rendered once through an OSMesa context (viz::HeadlessContext,
// no display), ImGui's opengl3 backend drawing through the same GL table, PNG via libspng.
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "viz/gl_api.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "app/studio/frame_timer.h"
#include "app/studio/runners.h"
#include "app/studio/studio_actions.h"
#include "app/studio/studio_ui.h"
#include "app/studio/ui_composer.h"
#include "model/process_memory.h"
#include "viz/gl_renderer.h"
#include "viz/headless.h"

namespace app {

void prepare_bench(AppState& s) {
  s.layers = Layers{};
  s.layers.colour = viz::PointColoring::height;
  s.live.compare = false;
}

void step_bench(AppState& s, int frame) {
  // A slow pan keeps every frame a real redraw of a moving view.
  s.view.pan_pixels(frame % 40 < 20 ? 1.0f : -1.0f, 0.0f);
}

PixelBox repainted_canvas(const AppState& s) {
  if (!s.renderer || !s.canvas_draw_list || s.live.compare) return {};
  const viz::PixelRect& r = s.canvas[0].rect;
  return {static_cast<int>(std::ceil(r.x)) + 1, static_cast<int>(std::ceil(r.y)) + 1,
          static_cast<int>(std::floor(r.x + r.w)) - 1, static_cast<int>(std::floor(r.y + r.h)) - 1};
}

int run_headless(AppState& s) {
  const int w = s.args.width, h = s.args.height;
  viz::HeadlessContext ctx(w, h);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  setup_imgui_style();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = {static_cast<float>(w), static_cast<float>(h)};
  io.DisplayFramebufferScale = {1, 1};
  io.DeltaTime = 1.0f / 60.0f;
  ImGui_ImplOpenGL3_Init("#version 330");
  {
    viz::GlRenderer renderer;
    // OSMesa draws into one buffer that nothing else touches: the previous frame stays there.
    UiComposer composer(s.args.redraw == "full"        ? Redraw::full
                        : s.args.redraw == "offscreen" ? Redraw::offscreen
                                                       : Redraw::preserved);
    s.renderer = &renderer;
    const bool bench = s.args.bench_frames > 0;
    if (bench) prepare_bench(s);
    // ImGui sizes tables and windows from the previous frame: draw a few before capturing.
    const int frames = bench ? s.args.bench_frames + 5 : 3;
    std::vector<double> times, ui_times, cpu_times;
    using clock = std::chrono::steady_clock;
    for (int f = 0; f < frames; ++f) {
      const auto t0 = clock::now();
      const double c0 = process_cpu_ms();
      if (bench) step_bench(s, f);
      ImGui_ImplOpenGL3_NewFrame();
      ImGui::NewFrame();
      draw_frame(s, static_cast<float>(w), static_cast<float>(h));
      ImGui::Render();
      const auto t_ui = clock::now();
      composer.render(ImGui::GetDrawData(), s.canvas_draw_list, w, h, kClearColour, repainted_canvas(s));
      glFinish();
      if (f >= 5) {
        times.push_back(std::chrono::duration<double, std::milli>(clock::now() - t0).count());
        ui_times.push_back(std::chrono::duration<double, std::milli>(t_ui - t0).count());
        cpu_times.push_back(process_cpu_ms() - c0);
      }
    }
    if (bench)
      std::printf("headless %dx%d, %zu points, %d sweep(s): %s\n", w, h, s.data.scene.points.size(),
                  s.data.aggregated_sweeps, format_frame_times(summarize_frame_times(times)).c_str());
    if (bench) {
      std::printf("  of which building the UI (CPU, before GL): median %.2f ms\n", summarize_frame_times(ui_times).median);
      std::printf("  process CPU time per frame: %s\n", format_frame_times(summarize_frame_times(cpu_times)).c_str());
      std::printf("  redraw %s: canvas-only (rest of the UI unchanged) in %d of %d frames\n", redraw_name(composer.mode()),
                  composer.stats().partial, composer.stats().frames);
    }
    if (!s.args.screenshot.empty()) {
      viz::write_png(s.args.screenshot, ctx.read_pixels());
      std::printf("wrote %s (%dx%d, layout %s, redraw %s: canvas only in %d of %d frames)\n", s.args.screenshot.c_str(), w,
                  h, layout_name(s.layout), redraw_name(composer.mode()), composer.stats().partial, composer.stats().frames);
      // draw_frame wrote the --ui-map of this, the last, frame.
      // For bench/scale: what the first frames cost in memory.
      if (std::getenv("SL_REPORT_MEMORY")) {
        const model::ResidentMemory m = model::resident_memory();
        std::printf("memory after the first frames: VmRSS %.0f MB, VmHWM %.0f MB\n", m.rss_mb, m.peak_mb);
      }
    }
    release_gpu_resources(s);
    s.renderer = nullptr;
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
  return 0;
}

}  // namespace app
