// The interactive studio: a fixed-size GLFW window with a GL 3.3 core context, the GL table
// filled from glfwGetProcAddress (viz/gl_api.h), ImGui's GLFW platform backend and the
// opengl3 renderer backend compiled against that table (sl_imgui_gl).
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "viz/gl_api.h"  // before GLFW: keeps GL headers out
#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "app/studio/frame_timer.h"
#include "app/studio/runners.h"
#include "app/studio/studio_ui.h"
#include "app/studio/ui_composer.h"
#include "viz/gl_renderer.h"

namespace app {

namespace {
void glfw_error(int code, const char* text) { std::fprintf(stderr, "GLFW error %d: %s\n", code, text); }

// Installed before ImGui's backend, which chains to it: every press is queued for handle_keys.
void key_callback(GLFWwindow* win, int key, int, int action, int mods) {
  if (action == GLFW_RELEASE) return;
  auto* s = static_cast<AppState*>(glfwGetWindowUserPointer(win));
  s->key_presses.push_back({key, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0});
}
}  // namespace

int run_window(AppState& s) {
  glfwSetErrorCallback(glfw_error);
  if (!glfwInit()) throw std::runtime_error("cannot initialise GLFW (is DISPLAY set? use --screenshot without one)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);  // fixed layout: scripted clicks land where expected
  GLFWwindow* win = glfwCreateWindow(s.args.width, s.args.height, "SpatialLiDAR Studio", nullptr, nullptr);
  if (!win) {
    glfwTerminate();
    throw std::runtime_error("cannot create a 3.3 core GL window");
  }
  glfwSetWindowPos(win, 0, 0);
  glfwMakeContextCurrent(win);
  const bool bench = s.args.bench_frames > 0;
  glfwSwapInterval(bench ? 0 : 1);
  std::vector<std::string> missing;
  if (!viz::gl_load(reinterpret_cast<viz::GlLoaderFn>(glfwGetProcAddress), &missing)) {
    std::string names;
    for (const auto& m : missing) names += " " + m;
    throw std::runtime_error("GL entry points missing:" + names);
  }
  glfwSetWindowUserPointer(win, &s);
  glfwSetKeyCallback(win, key_callback);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  setup_imgui_style();
  ImGui_ImplGlfw_InitForOpenGL(win, true);
  ImGui_ImplOpenGL3_Init("#version 330");
  int rc = 0;
  {
    viz::GlRenderer renderer;
    Redraw mode = Redraw::full;
    if (s.args.redraw == "auto")
      mode = back_buffer_preserved([win] { glfwSwapBuffers(win); }) ? Redraw::preserved : Redraw::offscreen;
    else if (s.args.redraw == "preserved")
      mode = Redraw::preserved;
    else if (s.args.redraw == "offscreen")
      mode = Redraw::offscreen;
    UiComposer composer(mode);
    s.renderer = &renderer;
    if (bench) prepare_bench(s);
    std::vector<double> times, ui_times, cpu_times;
    using clock = std::chrono::steady_clock;
    for (int frame = 0; !glfwWindowShouldClose(win); ++frame) {
      const auto t0 = clock::now();
      const double c0 = process_cpu_ms();
      glfwPollEvents();
      if (bench) step_bench(s, frame);
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      draw_frame(s, static_cast<float>(s.args.width), static_cast<float>(s.args.height));
      ImGui::Render();
      const auto t_ui = clock::now();
      int fb_w = 0, fb_h = 0;
      glfwGetFramebufferSize(win, &fb_w, &fb_h);
      composer.render(ImGui::GetDrawData(), s.canvas_draw_list, fb_w, fb_h, kClearColour, repainted_canvas(s));
      if (bench) glFinish();  // count the rasterisation, not just the command submission
      glfwSwapBuffers(win);
      const double ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
      if (bench && frame >= 5) {  // the first frames compile shaders
        times.push_back(ms);
        ui_times.push_back(std::chrono::duration<double, std::milli>(t_ui - t0).count());
        cpu_times.push_back(process_cpu_ms() - c0);
      }
      if (bench && static_cast<int>(times.size()) >= s.args.bench_frames) break;
      if (s.args.frames > 0 && frame + 1 >= s.args.frames) break;
      if (s.quit_requested) break;
    }
    if (bench) {
      std::printf("window %dx%d, %zu points, %d sweep(s): %s\n", s.args.width, s.args.height,
                  s.data.scene.points.size(), s.data.aggregated_sweeps,
                  format_frame_times(summarize_frame_times(times)).c_str());
      std::printf("  of which building the UI (CPU, before GL): median %.2f ms\n", summarize_frame_times(ui_times).median);
      std::printf("  process CPU time per frame: %s\n", format_frame_times(summarize_frame_times(cpu_times)).c_str());
      std::printf("  redraw %s: canvas-only (rest of the UI unchanged) in %d of %d frames\n", redraw_name(composer.mode()),
                  composer.stats().partial, composer.stats().frames);
      std::printf("GL: %s\n", reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
    }
    release_gpu_resources(s);
    s.renderer = nullptr;
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  viz::gl_unload();
  glfwDestroyWindow(win);
  glfwTerminate();
  return rc;
}

}  // namespace app
