// libFuzzer: the figure builders and the GL renderer fed fuzzed trace values, drawn into a
// small OSMesa buffer. The input is read as a stream of raw values: float32 bit patterns (so
// NaN, infinities, 1e38 and denormals all occur), indices and option bytes. They overwrite
// fields of a valid trace of a fixed scan (tests/viz/synthetic.*), and pick a figure kind
// and view options inside the ranges that the CLI flags and recipes accept.
//
// The path is the one `render` takes: check_trace() either refuses the trace with
// std::invalid_argument, or every kind builds (or says with std::invalid_argument what it
// lacks) and draws without a crash, a hang or an unbounded allocation.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "synthetic.h"
#include "viz/figure_builders.h"
#include "viz/headless.h"

namespace {

// Reads the fuzzer's bytes as values; past the end it gives zeros.
class Bytes {
 public:
  Bytes(const uint8_t* d, size_t n) : d_(d), n_(n) {}
  bool more() const { return i_ < n_; }
  uint8_t u8() { return i_ < n_ ? d_[i_++] : 0; }
  uint32_t u32() {
    uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = (v << 8) | u8();
    return v;
  }
  float raw_float() {
    const uint32_t bits = u32();
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
  }
  // A value in [lo, hi] (a finite option value, as the flags and recipes allow).
  float in(float lo, float hi) { return lo + (hi - lo) * static_cast<float>(u8()) / 255.0f; }

 private:
  const uint8_t* d_;
  size_t n_, i_ = 0;
};

const viz_test::Fixture& fixture() {
  static const viz_test::Fixture f = viz_test::make_fixture(1200, 3);
  return f;
}

viz::HeadlessRenderer& renderer() {
  static viz::HeadlessRenderer r(64, 64);
  return r;
}

// One edit of the trace, chosen by the next byte.
void mutate(model::Trace& t, Bytes& b) {
  const size_t P = t.token_c.size(), M = t.proposals.size();
  const uint8_t op = b.u8();
  const uint32_t at = b.u32();
  switch (op % 14) {
    case 0: t.pred_xy = model::Vec2f{b.raw_float(), b.raw_float()}; break;
    case 1: t.pred_xy.reset(); break;
    case 2: t.p_coarse = model::Vec2f{b.raw_float(), b.raw_float()}; break;
    case 3: t.j_star = static_cast<int>(static_cast<int32_t>(at) % static_cast<int32_t>(M + 3)) - 1; break;
    case 4: if (P) t.token_c[at % P] = {b.raw_float(), b.raw_float()}; break;
    case 5: if (!t.token_a.empty()) t.token_a[at % t.token_a.size()] = b.raw_float(); break;
    case 6: if (M) t.proposals[at % M].p = {b.raw_float(), b.raw_float()}; break;
    case 7: if (M) t.proposals[at % M].o = {b.raw_float(), b.raw_float()}; break;
    case 8: if (M) { t.proposals[at % M].s = b.raw_float(); t.proposals[at % M].alpha = b.raw_float(); } break;
    case 9: if (M) t.proposals[at % M].members = static_cast<int>(b.u32()); break;
    case 10: if (!t.beta.empty()) t.beta[at % t.beta.size()] = b.raw_float(); break;
    case 11: if (!t.beta_index.empty()) t.beta_index[at % t.beta_index.size()] = static_cast<int>(b.u32()); break;
    case 12: {  // a hop with fuzzed retrievals
      model::TraceHop h;
      h.j_star = static_cast<int>(at % (M + 2)) - 1;
      h.p_hat = model::Vec2f{b.raw_float(), b.raw_float()};
      const int k = b.u8() % 6;
      for (int i = 0; i < k; ++i) {
        h.top_index.push_back(static_cast<int>(b.u32() % (M + 2)) - 1);
        h.top_alpha.push_back(b.raw_float());
      }
      t.hops.push_back(std::move(h));
      break;
    }
    case 13: t.token_a.resize(at % (P + 2)); break;  // a length that may not match
  }
}

viz::FigureOptions options(Bytes& b) {
  viz::FigureOptions o;
  o.width = 8 + b.u8() % 89;  // a small buffer: 8..96 px
  o.height = 8 + b.u8() % 89;
  o.extent_m = b.u8() % 4 == 0 ? 0.0f : b.in(0.01f, 500.0f);
  if (b.u8() & 1) o.center = viz::Vec2{b.in(-1000, 1000), b.in(-1000, 1000)};
  o.coloring = static_cast<viz::PointColoring>(b.u8() % viz::kNumPointColorings);
  o.label_top_k = b.u8() % 100;
  o.mask_top_k = b.u8() % 400;
  o.point_size_px = b.in(0, 40);
  const uint8_t ranges = b.u8();
  auto range = [&](bool on) -> std::optional<viz::ScalarRange> {
    if (!on) return std::nullopt;
    const float lo = b.in(-1000, 1000);
    return viz::ScalarRange{lo, lo + b.in(1e-3f, 1000)};
  };
  o.point_range = range(ranges & 1);
  o.score_range = range(ranges & 2);
  o.alpha_range = range(ranges & 4);
  o.beta_range = range(ranges & 8);
  const uint8_t off = b.u8();  // switch some layers off
  o.layers.legend = !(off & 1);
  o.layers.box_labels = off & 2;
  o.layers.proposals = !(off & 4);
  o.layers.n_ref = !(off & 8);
  return o;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const viz_test::Fixture& f = fixture();
  Bytes b(data, size);
  const viz::FigureKind kind = static_cast<viz::FigureKind>(b.u8() % 6);  // scene .. composite
  viz::FigureOptions opt = options(b);
  model::Trace t = f.trace;
  for (int edits = 0; b.more() && edits < 16; ++edits) mutate(t, b);
  try {
    viz::check_trace(t, f.scene, &f.qa);
  } catch (const std::invalid_argument&) {
    return 0;  // refused before any drawing, as `render` does
  }
  viz::Figure fig;
  try {
    fig = viz::build_figure(kind, f.scene, &f.qa, &t, opt);
  } catch (const std::invalid_argument&) {
    return 0;  // the kind needs what this trace lacks (e.g. beta without PRL output)
  }
  const viz::Image img = renderer().render(fig);
  if (img.width != fig.width || img.height != fig.height ||
      img.rgba.size() != static_cast<size_t>(img.width) * static_cast<size_t>(img.height) * 4)
    __builtin_trap();
  return 0;
}
