#include "tests/model/core/trace_samples.h"

namespace test_traces {

model::Trace small_trace() {
  model::Trace t;
  t.qa_id = "tok/localization/0";
  t.model = "ckpt";
  t.variant = "prl_keype";
  t.answer_text = "<loc>";
  t.pred_xy = model::Vec2f{1.5f, 2.5f};
  t.token_c = {{0, 0}, {1, 1}, {2, 2}};
  t.token_a = {0.1f, 0.2f, 0.3f};
  t.proposals = {{{1, 1}, {1.2f, 1.1f}, 3.0f, 0.9f, 2}, {{2, 2}, {2, 2}, 1.0f, 0.1f, 1}};
  t.j_star = 0;
  t.p_coarse = model::Vec2f{1.3f, 1.2f};
  t.beta_index = {0, 1};
  t.beta = {0.25f, 0.75f};
  t.lm_ms = 3.5;
  return t;
}

std::vector<model::Trace> scan_traces(const std::string& token, int n, std::mt19937& rng) {
  std::uniform_real_distribution<float> xy(-54, 54), unit(0, 1), score(-20, 20);
  model::Trace base;
  base.model = "m.ckpt";
  base.variant = "prl_keype";
  base.sample_token = token;
  base.prl = model::PrlParams{2.5f, 2.0f, 8};
  for (int i = 0; i < 40; ++i) {
    base.token_c.push_back({xy(rng), xy(rng)});
    base.token_a.push_back(score(rng));
  }
  std::vector<model::TraceProposal> geometry;
  for (int j = 0; j < 8; ++j) geometry.push_back({{xy(rng), xy(rng)}, {xy(rng), xy(rng)}, 0, 0, 1 + j});
  std::vector<model::Trace> out;
  for (int q = 0; q < n; ++q) {
    model::Trace t = base;
    t.qa_id = token + "/q" + std::to_string(q);
    t.encoder_ms = 90.125;
    t.lm_ms = unit(rng) * 3;
    if (q == 0) {
      t.answer_text = "car";
      t.pred_class = "car";
      out.push_back(t);
      continue;
    }
    t.answer_text = "car <loc>";
    t.pred_class = "car";
    t.proposals = geometry;
    for (auto& p : t.proposals) {
      p.s = score(rng);
      p.alpha = unit(rng) * 1e-3f;
    }
    t.j_star = q % 8;
    t.p_coarse = model::Vec2f{xy(rng), xy(rng)};
    t.pred_xy = model::Vec2f{xy(rng), xy(rng)};
    t.beta_index = {1, 5, 7};
    t.beta = {0.2f, 0.3f, 0.5f};
    t.prl_ms = 0.25;
    if (q == 2) {
      t.hops.push_back({"reference", {3, 1}, {0.6f, 0.3f}, 3, model::Vec2f{xy(rng), xy(rng)}});
      t.hops.push_back({"target", {2}, {0.9f}, 2, std::nullopt});
    }
    if (q == 1) t.offset = model::Vec2f{0.75f, -1.5f};  // prl_keype_offset's learned offset
    out.push_back(t);
  }
  return out;
}

std::vector<model::Trace> mixed_set() {
  std::mt19937 rng(7);
  auto a = scan_traces("scanA", 4, rng);
  auto b = scan_traces("scanB", 3, rng);
  a.insert(a.end(), b.begin(), b.end());
  a.push_back(small_trace());  // no sample token: written self-contained
  return a;
}

}  // namespace test_traces
