// The triage table at val size: one sort or filter change (apply_triage_filter, what the studio
// runs in the frame after a click) must fit in a frame (16 ms). Reads the QA and traces files
// named by SL_BENCH_QA and SL_BENCH_TRACES (and the dataroot SL_BENCH_DATAROOT, for the target
// boxes) when set, as bench/scale/run.sh does; else 19,263 synthetic records (the paper's val
// split) with 96 proposals per trace.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <random>

#include "app/studio/app_state.h"
#include "app/studio/studio_actions.h"

namespace {

app::AppState& state() {
  static app::AppState s;  // built once for every benchmark (setup, not timed)
  static bool ready = false;
  if (ready) return s;
  ready = true;
  const char* qa = std::getenv("SL_BENCH_QA");
  const char* traces = std::getenv("SL_BENCH_TRACES");
  if (qa && traces) {
    if (const char* d = std::getenv("SL_BENCH_DATAROOT")) app::open_dataroot(s.data, d);
    app::open_qa(s.data, model::read_qa_file(qa));
    app::open_traces(s.sides[0].traces, traces, "");
  } else {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> xy(-50, 50), unit(0, 1);
    const char* classes[] = {"car", "truck", "bus", "pedestrian", "bicycle"};
    const char* relations[] = {"front", "back", "left", "right"};
    std::vector<model::Trace> ts;
    for (int i = 0; i < 19263; ++i) {
      model::QaRecord r;
      r.sample_token = "scan" + std::to_string(i / 3);
      r.task = static_cast<model::Task>(i % model::kNumTasks);
      r.id = r.sample_token + "/" + model::task_name(r.task) + "/" + std::to_string(i % 3);
      r.question = "What is to the left of the car at (3.25, 10.50)?";
      r.answer = std::string(classes[i % 5]) + " <loc>";
      r.target = model::QaObject{classes[i % 5], {xy(rng), xy(rng)}, "ann" + std::to_string(i)};
      r.relations = {relations[i % 4]};
      s.data.records.push_back(r);
      model::Trace t;
      t.qa_id = r.id;
      t.answer_text = r.answer;
      t.pred_class = classes[(i / 5) % 5];
      t.pred_xy = model::Vec2f{xy(rng), xy(rng)};
      for (int j = 0; j < 96; ++j) t.proposals.push_back({{xy(rng), xy(rng)}, {xy(rng), xy(rng)}, 0, unit(rng), 4});
      t.j_star = i % 96;
      ts.push_back(std::move(t));
    }
    s.sides[0].traces = app::traces_from(std::move(ts), "synthetic");
  }
  app::refresh_triage(s);
  return s;
}

void BM_SortBy(benchmark::State& st) {
  auto& s = state();
  const auto column = static_cast<model::TriageColumn>(st.range(0));
  bool asc = true;
  for (auto _ : st) {
    s.triage.sort = {column, asc};
    asc = !asc;
    app::apply_triage_filter(s);
    benchmark::DoNotOptimize(s.triage.view.data());
  }
  st.SetLabel(std::string(model::triage_column_name(column)) + ", " + std::to_string(s.triage.rows().size()) + " rows");
}
BENCHMARK(BM_SortBy)
    ->Arg(static_cast<int>(model::TriageColumn::record))
    ->Arg(static_cast<int>(model::TriageColumn::id))
    ->Arg(static_cast<int>(model::TriageColumn::error))
    ->Arg(static_cast<int>(model::TriageColumn::failure))
    ->Unit(benchmark::kMillisecond);

void BM_FilterText(benchmark::State& st) {
  auto& s = state();
  bool on = true;
  for (auto _ : st) {
    s.triage.filter.text = on ? "left car" : "";
    on = !on;
    app::apply_triage_filter(s);
    benchmark::DoNotOptimize(s.triage.view.data());
  }
  s.triage.filter.text.clear();
}
BENCHMARK(BM_FilterText)->Unit(benchmark::kMillisecond);

void BM_FilterTaskAndError(benchmark::State& st) {
  auto& s = state();
  bool on = true;
  for (auto _ : st) {
    s.triage.filter.task = on ? std::optional<model::Task>(model::Task::single_step) : std::nullopt;
    s.triage.filter.error_above = on ? std::optional<double>(2.0) : std::nullopt;
    on = !on;
    app::apply_triage_filter(s);
    benchmark::DoNotOptimize(s.triage.view.data());
  }
  s.triage.filter = {};
}
BENCHMARK(BM_FilterTaskAndError)->Unit(benchmark::kMillisecond);

// Rebuilding every row (after opening a file, or a label edit that the rows show).
void BM_RefreshRows(benchmark::State& st) {
  auto& s = state();
  for (auto _ : st) app::refresh_triage(s);
}
BENCHMARK(BM_RefreshRows)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
