// studio_fixture --out DIR [--scenes N] [--frames K] [--seed S]: the studio tests' data.
// Writes DIR/data (a simulated nuScenes-layout dataroot), DIR/qa.jsonl (the QA generator on
// it) and DIR/traces.jsonl, DIR/traces_b.jsonl: SYNTHETIC traces (model "synthetic-fixture", not a network's)
// with a_i, proposals, alpha, N_ref and beta shaped like PRL's, and a deterministic spread of
// errors, so the triage table, the histogram and every canvas layer have something to show
// without a trained checkpoint.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/args.h"
#include "model/dataset.h"
#include "model/qa/generator.h"
#include "model/qa_record.h"
#include "model/sim/simulator.h"
#include "model/trace.h"

namespace fs = std::filesystem;

namespace {

uint64_t mix(uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  return h ^ (h >> 33);
}
uint64_t hash_str(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return mix(h);
}
double unit(uint64_t h) { return static_cast<double>(mix(h) >> 11) * (1.0 / 9007199254740992.0); }

// `run` 0 and 1 are two synthetic "models" (traces.jsonl, traces_b.jsonl) for the comparison view.
model::Trace synth_trace(const model::QaRecord& r, const model::Scene& scene, int run) {
  model::Trace t;
  t.qa_id = r.id;
  t.model = run == 0 ? "synthetic-fixture" : "synthetic-fixture-b";
  t.variant = run == 0 ? "prl_keype" : "prl";
  const uint64_t h = hash_str(r.id) + static_cast<uint64_t>(run) * 0x9e3779b97f4a7c15ull;
  if (r.task == model::Task::maneuver) {
    const bool right = unit(h) < 0.8;
    const std::string truth = r.answer;
    t.answer_text = right ? truth : (truth == "yes" ? "no" : "yes");
    return t;
  }
  // Point tokens: every k-th return inside +-54 m, at most 600 (c_i in BEV).
  const size_t step = std::max<size_t>(1, scene.points.size() / 600);
  for (size_t i = 0; i < scene.points.size(); i += step) {
    const auto& p = scene.points[i];
    if (std::abs(p.x) <= 54 && std::abs(p.y) <= 54) t.token_c.push_back({p.x, p.y});
  }
  const double tx = r.target ? r.target->xy[0] : 0, ty = r.target ? r.target->xy[1] : 0;
  // Error regime per record: most near the target, some one object off, some far off.
  const double u = unit(h + 1);
  const double err_scale = u < 0.55 ? 0.25 : u < 0.8 ? 1.2 : u < 0.92 ? 3.0 : 8.0;
  const double ang = 2 * M_PI * unit(h + 2);
  const double ex = tx + err_scale * std::cos(ang) * (0.5 + unit(h + 3)), ey = ty + err_scale * std::sin(ang) * (0.5 + unit(h + 3));
  for (size_t i = 0; i < t.token_c.size(); ++i) {
    const double d2 = std::pow(t.token_c[i][0] - ex, 2) + std::pow(t.token_c[i][1] - ey, 2);
    t.token_a.push_back(static_cast<float>(2.0 * std::exp(-d2 / 18.0) + 0.6 * unit(h + 100 + i) - 0.5));
  }
  if (r.task == model::Task::object_identification) {
    t.pred_class = unit(h + 4) < 0.75 ? r.answer : std::string("car");
    t.answer_text = *t.pred_class;
    return t;
  }
  // Proposals: M = 96 seeds by descending a_i with 2 m NMS; p_j pulled toward the seed's neighbours.
  std::vector<size_t> order(t.token_c.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return t.token_a[a] > t.token_a[b]; });
  std::vector<float> scores;
  for (size_t i : order) {
    if (t.proposals.size() >= 96) break;
    bool near = false;
    for (const auto& q : t.proposals) near |= std::hypot(q.o[0] - t.token_c[i][0], q.o[1] - t.token_c[i][1]) < 2.0;
    if (near) continue;
    model::TraceProposal q;
    q.o = t.token_c[i];
    q.p = {static_cast<float>(q.o[0] + 0.6 * (unit(h + 7 * i) - 0.5)), static_cast<float>(q.o[1] + 0.6 * (unit(h + 9 * i) - 0.5))};
    const double d = std::hypot(q.p[0] - ex, q.p[1] - ey);
    q.s = static_cast<float>(4.0 - d + 0.8 * unit(h + 11 * i));
    q.members = 3 + static_cast<int>(10 * unit(h + 13 * i));
    t.proposals.push_back(q);
  }
  if (t.proposals.empty()) return t;
  float smax = -1e9f;
  for (const auto& q : t.proposals) smax = std::max(smax, q.s);
  double z = 0;
  for (const auto& q : t.proposals) z += std::exp(q.s - smax);
  int best = 0;
  for (size_t j = 0; j < t.proposals.size(); ++j) {
    t.proposals[j].alpha = static_cast<float>(std::exp(t.proposals[j].s - smax) / z);
    if (t.proposals[j].s > t.proposals[best].s) best = static_cast<int>(j);
  }
  t.j_star = best;
  t.p_coarse = t.proposals[best].p;
  // N_ref: tokens within r_agg = 2.5 m of p~; beta = softmax over -distance to the error point.
  std::vector<double> logits;
  for (size_t i = 0; i < t.token_c.size(); ++i) {
    const double d = std::hypot(t.token_c[i][0] - (*t.p_coarse)[0], t.token_c[i][1] - (*t.p_coarse)[1]);
    if (d <= 2.5) {
      t.beta_index.push_back(static_cast<int>(i));
      logits.push_back(-std::hypot(t.token_c[i][0] - ex, t.token_c[i][1] - ey));
    }
  }
  double bz = 0, px = 0, py = 0;
  for (double l : logits) bz += std::exp(l);
  for (size_t k = 0; k < logits.size(); ++k) {
    const float b = static_cast<float>(std::exp(logits[k]) / bz);
    t.beta.push_back(b);
    px += b * t.token_c[t.beta_index[k]][0];
    py += b * t.token_c[t.beta_index[k]][1];
  }
  t.fallback = t.beta_index.size() < 3;  // too few neighbours: p~ is kept
  t.pred_xy = t.fallback ? *t.p_coarse : model::Vec2f{static_cast<float>(px), static_cast<float>(py)};
  if (r.task != model::Task::localization) {
    t.pred_class = unit(h + 5) < 0.8 && r.target ? r.target->cls : std::string("truck");
    t.answer_text = *t.pred_class + " <loc>";
  } else {
    t.answer_text = "<loc>";
  }
  t.encoder_ms = 120;
  t.lm_ms = 9;
  t.prl_ms = 1.5;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    app::Args args(argc - 1, argv + 1, "usage: studio_fixture --out DIR [--scenes N] [--frames K] [--seed S]\n",
                   {app::opt::out.with_help("the folder to write", "DIR"),
                    app::int_option("scenes", "N", "simulated scenes (default 2)", 1, 1000),
                    app::int_option("frames", "K", "keyframes per scene (default 2)", 1, 1000),
                    app::opt::seed.with_help("simulation and QA seed (default 7)")});
    if (args.answered_help()) return 0;
    const fs::path out = args.required("out");
    fs::create_directories(out);
    model::SimOptions sim;
    sim.out_dir = (out / "data").string();
    sim.scenes = static_cast<int>(args.get_int("scenes", 2));
    sim.frames = static_cast<int>(args.get_int("frames", 2));
    sim.seed = static_cast<uint64_t>(args.get_int("seed", 7));
    sim.force = true;
    model::simulate_dataset(sim);
    model::LoadOptions lo;
    lo.dataroot = sim.out_dir;
    model::Dataset ds = model::load_dataset(lo);
    model::QaRunOptions qo;
    qo.qa.seed = sim.seed;
    qo.qa.object_identification_prob = 1.0;
    model::QaResult qa = model::generate_qa(ds.keyframes, qo);
    model::write_qa_jsonl((out / "qa.jsonl").string(), qa.records);
    std::vector<model::Trace> traces, traces_b;
    for (auto& kf : ds.keyframes) {
      model::load_points(kf);
      for (const auto& r : qa.records)
        if (r.sample_token == kf.sample_token) {
          traces.push_back(synth_trace(r, kf, 0));
          traces_b.push_back(synth_trace(r, kf, 1));
        }
      kf.points.clear();
      kf.points.shrink_to_fit();
    }
    model::write_traces_jsonl((out / "traces.jsonl").string(), traces);
    model::write_traces_jsonl((out / "traces_b.jsonl").string(), traces_b);
    std::printf("%s: %zu keyframes, %zu QA records, %zu synthetic traces\n", out.c_str(), ds.keyframes.size(),
                qa.records.size(), traces.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "studio_fixture: %s\n", e.what());
    return 1;
  }
}
