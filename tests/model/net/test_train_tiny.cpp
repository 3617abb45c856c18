// The --tiny config trains end to end on hand-built scenes within the CI budget: the loss
// falls and accuracy on its training scenes beats chance. Also checks traces and resuming.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "model/net/evaluator.h"
#include "model/net/inference.h"
#include "model/net/trainer.h"
#include "sanitized.h"
#include "synthetic.h"
#include "test_support/temp_dir.h"

namespace {

namespace fs = std::filesystem;

using model::testing::kSanitized;

double mean(const std::vector<double>& v, size_t b, size_t e) {
  double s = 0;
  for (size_t i = b; i < e; ++i) s += v[i];
  return s / static_cast<double>(e - b);
}

TEST(TrainTiny, LossFallsAndTrainAccuracyBeatsChance) {
  auto set = model::testing::make_synthetic_set(/*scenes=*/56, /*train=*/40, /*seed=*/21);
  const test_support::TempDir tmp("net_train");
  const fs::path& dir = tmp.path();
  auto cfg = model::tiny_config();
  model::TrainOptions opt;
  opt.out = (dir / "tiny.ckpt").string();
  opt.quiet = true;
  opt.threads = 1;  // OpenMP threads spinning on a loaded 2-core CI machine cost more than they give
  if (kSanitized) opt.max_steps = 60;
  model::TrainData data{set.scenes, set.records};
  auto sum = model::train_model(cfg, data, opt);
  ASSERT_EQ(sum.steps, sum.total_steps);
  const auto& L = sum.loss_per_step;
  ASSERT_GE(L.size(), 40u);
  const double first = mean(L, 0, 20), last = mean(L, L.size() - 20, L.size());
  if (!kSanitized) {
    EXPECT_LT(last, 0.6 * first) << "loss " << first << " -> " << last;
  }

  // Accuracy on the scenes it trained on: in the CI budget the tiny model learns the classes
  // (chance: 1 of 3) but does not yet generalise to held-out scenes (docs/model.md).
  auto session = model::InferenceSession::load(opt.out);
  model::EvalOptions eo;
  eo.split = "train";
  eo.quiet = true;
  eo.traces_path = (dir / "traces.jsonl").string();
  auto rep = model::evaluate(session, set.scenes, set.records, eo);
  const auto& oi = rep.tasks[static_cast<int>(model::Task::object_identification)];
  const auto& loc = rep.tasks[static_cast<int>(model::Task::localization)];
  ASSERT_GT(oi.n, 100);
  ASSERT_GT(loc.n, 50);
  const double oi_acc = static_cast<double>(oi.class_correct) / oi.n;
  if (!kSanitized) {
    EXPECT_GT(oi_acc, 0.5) << "object identification accuracy " << oi_acc << " (chance 0.33)";
  }
  EXPECT_EQ(loc.no_coordinate, 0) << "every localization answer carries a <loc> coordinate";
  auto traces = model::read_traces_jsonl(eo.traces_path);
  EXPECT_EQ(traces.size(), static_cast<size_t>(rep.queries));
  // The traces name their scan and the PRL parameters that made them, and the file holds each
  // scan's tokens once (one scan block per scan).
  ASSERT_FALSE(traces.empty());
  ASSERT_TRUE(traces[0].prl.has_value());
  EXPECT_EQ(traces[0].prl->r_agg, cfg.r_agg);
  EXPECT_EQ(traces[0].prl->r_nms, cfg.r_nms);
  EXPECT_EQ(traces[0].prl->M, cfg.M);
  EXPECT_FALSE(traces[0].sample_token.empty());
  {
    std::ifstream f(eo.traces_path);
    std::string line;
    int blocks = 0;
    while (std::getline(f, line)) blocks += line.find("\"kind\":\"scan\"") != std::string::npos;
    EXPECT_EQ(blocks, rep.scans);
  }
  int prl_ran = 0;
  for (const auto& t : traces)
    if (t.j_star >= 0) {
      ++prl_ran;
      EXPECT_FALSE(t.proposals.empty());
      EXPECT_TRUE(t.pred_xy.has_value());
    }
  EXPECT_GE(prl_ran, loc.n);
  // p^ is a convex combination of the N_ref token centres, so its error is never below the
  // hull distance (the ceiling given j*), and the best proposal's ceiling is at most that.
  std::map<std::string, const model::QaRecord*> by_id;
  for (const auto& r : set.records) by_id[r.id] = &r;
  int checked = 0;
  for (const auto& t : traces) {
    const model::QaRecord* r = by_id.at(t.qa_id);
    if (t.j_star < 0 || t.fallback || !t.pred_xy || !r->target) continue;
    const auto c = model::prl_ceiling(t, r->target->xy, cfg.r_agg);
    const double err = std::hypot((*t.pred_xy)[0] - r->target->xy[0], (*t.pred_xy)[1] - r->target->xy[1]);
    EXPECT_GE(err, c.given_j_star - 1e-3) << t.qa_id;
    EXPECT_LE(c.best_proposal, c.given_j_star + 1e-3) << t.qa_id;
    ++checked;
  }
  EXPECT_GT(checked, loc.n / 2);
  // Every coordinate answer where PRL ran falls in exactly one taxonomy bucket, and the
  // hits counted there are the acc@0.5 m hits.
  for (auto task : {model::Task::localization, model::Task::single_step, model::Task::multi_step}) {
    const auto& m = rep.tasks[static_cast<int>(task)];
    const auto& f = m.failures;
    EXPECT_EQ(f.total, m.n) << model::task_name(task);
    int sum = 0;
    for (int k = 0; k < model::kNumLocFailures; ++k) sum += f.by_loc[k];
    EXPECT_EQ(sum, f.total);
    EXPECT_EQ(f.count(model::LocFailure::none), m.within[0]) << model::task_name(task);
    EXPECT_EQ(m.best_positive_ranks.size(), static_cast<size_t>(f.count(model::LocFailure::retrieval_miss)));
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(m.ceiling_given_j_star[k], m.ceiling_best_proposal[k]) << model::task_name(task);
      EXPECT_EQ(m.prl_within[k], m.within[k]) << model::task_name(task);
    }
  }
  EXPECT_NE(model::report_tables(rep).find("retrieval miss"), std::string::npos);
  EXPECT_NE(model::report_tables(rep).find("PRL ceiling"), std::string::npos);
  // `score` on the traces eval wrote gives eval's tables, number for number.
  model::ScoreOptions so;
  so.split = "train";
  const auto scored = model::score_traces(traces, set.records, set.scenes, so, eo.traces_path);
  auto tasks_of = [](const model::EvalReport& r) { return nlohmann::json::parse(model::report_to_json(r))["tasks"]; };
  EXPECT_EQ(tasks_of(scored), tasks_of(rep));
  EXPECT_EQ(scored.queries, rep.queries);
  EXPECT_EQ(scored.scans, rep.scans);

  // Resume: continuing a finished run does no further steps and keeps the step count.
  model::TrainOptions again = opt;
  again.resume = opt.out;
  again.out = (dir / "resumed.ckpt").string();
  again.threads = 1;
  auto sum2 = model::train_model(cfg, data, again);
  EXPECT_EQ(sum2.steps, sum.steps);
}

}  // namespace
