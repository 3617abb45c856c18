// Hop supervision: a tiny prl_keype_hops model learns to retrieve the reference object its
// questions name (the first hop readout) on its training scenes, far above the share of
// proposals that lie on the reference; its answers stay "{class} <loc>" and its traces carry
// the hop.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "model/net/evaluator.h"
#include "model/net/inference.h"
#include "model/net/trainer.h"
#include "sanitized.h"
#include "synthetic.h"
#include "test_support/temp_dir.h"

namespace {

namespace fs = std::filesystem;

using model::testing::kSanitized;

TEST(TrainHops, TinyModelLearnsToRetrieveTheReference) {
  auto set = model::testing::make_synthetic_set(/*scenes=*/40, /*train=*/40, /*seed=*/23);
  model::testing::add_reference_records(set);
  const test_support::TempDir tmp("net_hops");
  const fs::path& dir = tmp.path();
  auto cfg = model::tiny_config();
  cfg.variant = model::Variant::prl_keype_hops;
  model::TrainOptions opt;
  opt.out = (dir / "hops.ckpt").string();
  opt.quiet = true;
  opt.threads = 1;
  if (kSanitized) opt.max_steps = 40;
  model::TrainData data{set.scenes, set.records};
  model::train_model(cfg, data, opt);

  auto session = model::InferenceSession::load(opt.out);
  model::EvalOptions eo;
  eo.split = "train";
  eo.quiet = true;
  eo.traces_path = (dir / "traces.jsonl").string();
  model::evaluate(session, set.scenes, set.records, eo);
  const auto traces = model::read_traces_jsonl(eo.traces_path);
  std::map<std::string, const model::QaRecord*> by_id;
  for (const auto& r : set.records) by_id[r.id] = &r;
  std::map<std::string, const model::Scene*> scene_of;
  for (const auto& s : set.scenes) scene_of[s.sample_token] = &s;

  int relational = 0, with_hop = 0, hop_on_ref = 0;
  double proposals_on_ref = 0;
  for (const auto& t : traces) {
    const model::QaRecord* r = by_id.at(t.qa_id);
    if (r->task != model::Task::single_step) {
      EXPECT_TRUE(t.hops.empty()) << t.qa_id << ": only questions that name a reference are asked with hops";
      continue;
    }
    ++relational;
    const model::Scene* s = scene_of.at(r->sample_token);
    const model::Box* ref = nullptr;
    for (const auto& b : s->boxes)
      if (b.token == r->reference->annotation_token) ref = &b;
    ASSERT_NE(ref, nullptr);
    int on = 0;
    for (const auto& p : t.proposals) on += ref->contains_xy(p.p[0], p.p[1], 0.5);
    proposals_on_ref += t.proposals.empty() ? 0 : double(on) / double(t.proposals.size());
    // The answer is the QA rules': the hop's <loc> is internal.
    EXPECT_EQ(t.answer_text.find("<loc> <loc>"), std::string::npos) << t.qa_id << ": " << t.answer_text;
    if (t.hops.empty()) continue;
    ++with_hop;
    const auto& h = t.hops[0];
    EXPECT_EQ(h.role, "reference");
    ASSERT_GE(h.j_star, 0);
    ASSERT_LT(size_t(h.j_star), t.proposals.size());
    EXPECT_FALSE(h.top_index.empty());
    hop_on_ref += ref->contains_xy(t.proposals[size_t(h.j_star)].p[0], t.proposals[size_t(h.j_star)].p[1], 0.5);
  }
  ASSERT_GT(relational, 100);
  const double chance = proposals_on_ref / relational;
  const double hit = double(hop_on_ref) / relational;
  if (kSanitized) return;
  EXPECT_GT(double(with_hop) / relational, 0.9) << "the model writes its hop readout before the answer";
  EXPECT_GT(hit, 0.35) << "hop 1 on the reference for " << hop_on_ref << " of " << relational;
  EXPECT_GT(hit, 3 * chance) << "share of proposals on the reference: " << chance;
  std::printf("hop 1 on the reference: %d of %d (%.2f); proposals on the reference: %.3f\n", hop_on_ref, relational,
              hit, chance);
}

}  // namespace
