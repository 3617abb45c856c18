// A context plus a renderer: shaders and fonts are built once per HeadlessRenderer, so a
// batch of figures pays the set-up once.
#include "viz/gl_renderer.h"
#include "viz/headless.h"

namespace viz {

namespace {
// Figures are drawn by short processes, often one figure each: no blit shader to compile.
RendererOptions headless_options() {
  RendererOptions o;
  o.splat_copy = SplatCopy::quad;
  return o;
}
}  // namespace

HeadlessRenderer::HeadlessRenderer(int width, int height)
    : ctx_(new HeadlessContext(width, height)), renderer_(new GlRenderer(headless_options())) {}

HeadlessRenderer::~HeadlessRenderer() {
  renderer_.reset();  // GL objects go while the context is still current
  ctx_.reset();
}

Image HeadlessRenderer::render(const Figure& fig) {
  if (fig.width != ctx_->width() || fig.height != ctx_->height()) ctx_->resize(fig.width, fig.height);
  else ctx_->make_current();  // (re)binds a buffer after take_pixels()
  renderer_->draw(fig, {0, 0, float(fig.width), float(fig.height)}, fig.width, fig.height);
  return ctx_->take_pixels();
}

GlRenderer& HeadlessRenderer::renderer() { return *renderer_; }
HeadlessContext& HeadlessRenderer::context() { return *ctx_; }

}  // namespace viz
