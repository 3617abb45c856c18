// Start-up, opening files (dataroot, QA, traces and checkpoints per side) and undo / redo of
// the label journal.
#include "app/studio/studio_actions.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "app/studio/annotation/journal_file.h"
#include "app/studio/annotation_bridge.h"
#include "model/user_cache.h"
#include "viz/figure_builders.h"

namespace app {

namespace {

void report(AppState& s, const std::string& line) { s.status = line; }

void save_recent(AppState& s) {
  if (s.recent_path.empty() || s.headless) return;
  try {
    save_recent_files(s.recent_path, s.recent);
  } catch (const std::exception& e) {
    s.status = e.what();
  }
}

}  // namespace

const char* side_name(int side) { return side == 0 ? "A" : side == 1 ? "B" : "?"; }

AppState::AppState() = default;
AppState::~AppState() = default;

void init_state(AppState& s, const StudioArgs& args) {
  s.args = args;
  s.layout = args.layout;
  if (const auto c = viz::point_coloring_from_name(args.colour)) s.layers.colour = *c;
  s.data.aggregated_sweeps = std::max(1, args.bench_sweeps);
  s.data.cache_dir = args.no_cache ? "" : model::user_cache_dir();
  if (!args.layers.empty()) {
    auto named = [&](const char* key) { return ("," + args.layers + ",").find("," + std::string(key) + ",") != std::string::npos; };
    for (int i = 0; i < kNumLayerToggles; ++i) layer_flag(s.layers, i) = named(kLayerKeys[i]);
    s.layers.hops = named(kHopsLayerKey);
    s.layers.objectness = named(kObjectnessLayerKey);
  }
  s.recent_path = recent_files_path();
  std::string warning;
  s.recent = load_recent_files(s.recent_path, &warning);
  if (!warning.empty()) s.status = warning;
  // Each step's status line is printed at start-up (stderr), so scripts see what was opened.
  auto log = [&s](bool ok) {
    s.startup_log.push_back(s.status);
    if (!ok) s.startup_failed = true;
  };
  if (!args.dataroot.empty()) log(open_dataroot_action(s, args.dataroot));
  if (!args.qa.empty()) log(open_qa_action(s, args.qa));
  for (int side = 0; side < kNumSides; ++side)
    if (!args.traces[side].empty()) log(open_traces_action(s, side, args.traces[side]));
  for (int side = 0; side < kNumSides; ++side)
    if (!args.checkpoint[side].empty()) log(open_checkpoint_action(s, side, args.checkpoint[side]));
  // A backend says hello on its worker. The window does not wait for that; a screenshot and
  // --live / --ask do (bounded by the backend's time limit), and log how it went.
  const bool wait_backends = s.headless || args.live || !args.ask.empty();
  for (int side = 0; side < kNumSides; ++side) {
    if (args.backend[side].empty()) continue;
    open_backend_action(s, side, args.backend[side]);
    if (!wait_backends) continue;
    wait_live(s, side);  // logs the hello's outcome
    if (!s.sides[side].error.empty()) s.startup_failed = true;
  }
  s.live.compare = !args.traces[1].empty() || !args.checkpoint[1].empty() || !args.backend[1].empty();
  s.files.dataroot = args.dataroot;
  s.files.qa = args.qa;
  s.files.traces = args.traces;
  s.files.checkpoint = args.checkpoint;
  refresh_triage(s);
  if (!args.select.empty()) {
    select_by_id(s, args.select);
    if (s.selected < 0) {
      s.status = "--select: no record with id '" + args.select + "'";
      s.startup_log.push_back(s.status);
      s.startup_failed = true;
    }
  } else if (!s.triage.view.empty()) {
    select_record(s, s.triage.rows()[s.triage.view.front()].record);
  }
  // --live / --ask: what the Live panel's buttons do, with the outcome on the start-up log.
  // Words outside the vocabulary are an answer (named), not a failure; anything else fails.
  auto live = [&s](const std::string& question) {
    for (int side = 0; side < kNumSides; ++side) {
      if (side > 0 && !s.sides[side].worker) break;
      run_live(s, side, question);
      if (s.sides[side].worker) wait_live(s, side);
      s.startup_log.push_back(live_summary(s, side));
      if (!s.sides[side].error.empty() && s.live.unknown_words.empty()) s.startup_failed = true;
    }
  };
  if (args.live) live("");
  if (!args.ask.empty()) {
    s.live.question = args.ask;
    s.live.unknown_words.clear();
    live(args.ask);
  }
}

namespace {

// Runs `open` (which throws with the file and what is wrong), then remembers `path` among the
// recent files of `kind` and reports `done()`; an error becomes the status line instead.
template <class Open, class Done>
bool open_file(AppState& s, RecentKind kind, const std::string& path, Open open, Done done) {
  try {
    open();
    s.recent.touch(kind, path);
    save_recent(s);
    report(s, done());
    return true;
  } catch (const std::exception& e) {
    report(s, e.what());
    return false;
  }
}

}  // namespace

bool open_dataroot_action(AppState& s, const std::string& path) {
  return open_file(
      s, RecentKind::dataroot, path,
      [&] {
        open_dataroot(s.data, path);
        s.triage.dirty = true;
        s.fit_requested = true;
      },
      [&] { return "opened " + path + ": " + std::to_string(s.data.dataset->keyframes.size()) + " keyframes" +
                                 (s.data.dataset_from_cache ? " (tables from the cache)" : ""); });
}

bool open_qa_action(AppState& s, const std::string& path) {
  std::string restored;
  return open_file(
      s, RecentKind::qa, path,
      [&] {
        const model::QaFile file = model::read_qa_file(path);  // one read for the records and the labels
        open_qa(s.data, file);
        s.labels_readonly.clear();
        try {
          s.labels = AnnotationBridge::open(file, &restored);
        } catch (const JournalError& e) {  // browse without edits rather than not at all
          s.labels.reset();
          s.labels_readonly = e.what();
        }
        s.annotate.export_path.clear();  // the default follows the new file
        s.selected = -1;
        s.triage.dirty = true;
      },
      [&] {
        const std::string& mismatch = s.data.mismatch;
        return "opened " + path + ": " + std::to_string(s.data.records.size()) + " records" +
               (restored.empty() ? "" : "; " + restored) +
               (s.labels_readonly.empty() ? "" : "; labels read-only: " + s.labels_readonly) +
               (mismatch.empty() ? "" : "; " + mismatch);
      });
}

bool open_traces_action(AppState& s, int side, const std::string& path) {
  return open_file(
      s, RecentKind::traces, path,
      [&] {
        open_traces(s.sides[side].traces, path, s.data.cache_dir);
        if (side > 0) s.live.compare = true;
        s.triage.dirty = true;
      },
      [&] { return "opened " + path + ": " + std::to_string(s.sides[side].traces.size()) + " traces" +
                                 (s.sides[side].traces.from_cache() ? " (summaries from the cache)" : ""); });
}

bool open_checkpoint_action(AppState& s, int side, const std::string& path) {
  s.sides[side].error.clear();
  const bool ok = open_file(
      s, RecentKind::checkpoint, path,
      [&] {
        LiveModel m;
        m.load(path);
        s.sides[side].worker = std::make_unique<LiveWorker>(make_checkpoint_source(std::move(m)));
        if (side > 0) s.live.compare = true;
      },
      [&] { return "loaded checkpoint " + path; });
  if (!ok) s.sides[side].error = s.status;
  return ok;
}

namespace {

// Undo (step = -1) or redo (+1) of the label journal; the record it touched is named.
void step_journal(AppState& s, int step) {
  const bool undo = step < 0;
  if (!s.labels || !(undo ? s.labels->can_undo() : s.labels->can_redo())) {
    s.status = undo ? "nothing to undo" : "nothing to redo";
    return;
  }
  const int idx = undo ? s.labels->undo() : s.labels->redo();
  s.triage.dirty = true;
  s.annotate.loaded_for.clear();
  s.status = std::string(undo ? "undone" : "redone") + " (record " +
             (idx >= 0 ? s.data.records[idx].id : std::string("?")) + ")";
}

}  // namespace

void undo_action(AppState& s) { step_journal(s, -1); }
void redo_action(AppState& s) { step_journal(s, +1); }

}  // namespace app
