// The two ways the studio runs: a GLFW window (interactive, or --bench-frames) and headless
// through OSMesa (--screenshot). Same UI code, same viz::GlRenderer; only the context differs.
#pragma once

#include "app/studio/app_state.h"
#include "app/studio/ui_composer.h"

namespace app {

// What the window shows where no panel draws (both runners clear to it).
constexpr float kClearColour[4] = {0.94f, 0.94f, 0.94f, 1.0f};

int run_window(AppState& s);
int run_headless(AppState& s);

// Benchmark set-up shared by both: every layer on, the view panned a little each frame.
void prepare_bench(AppState& s);
void step_bench(AppState& s, int frame);

// What the canvas' viz callback clears opaquely this frame (viz::GlRenderer::draw_panel clears
// its rectangle first), less a pixel on each side for the renderer's integer scissor; empty in
// the comparison view or without a renderer.
PixelBox repainted_canvas(const AppState& s);

}  // namespace app
