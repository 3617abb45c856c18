#include "app/studio/studio_actions.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "app/studio/annotation_bridge.h"
#include "model/analysis/failure_taxonomy.h"
#include "viz/bev_layers.h"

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
  if (!args.layers.empty())
    for (int i = 0; i < kNumLayerToggles; ++i)
      layer_flag(s.layers, i) = ("," + args.layers + ",").find("," + std::string(kLayerKeys[i]) + ",") != std::string::npos;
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
  s.live.compare = !args.traces[1].empty() || !args.checkpoint[1].empty();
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
      if (side > 0 && !s.sides[side].model.loaded()) break;
      run_live(s, side, question);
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

bool open_dataroot_action(AppState& s, const std::string& path) {
  try {
    open_dataroot(s.data, path);
    s.recent.touch(RecentKind::dataroot, path);
    save_recent(s);
    report(s, "opened " + path + ": " + std::to_string(s.data.dataset->keyframes.size()) + " keyframes");
    s.triage.dirty = true;
    s.fit_requested = true;
    return true;
  } catch (const std::exception& e) {
    report(s, e.what());
    return false;
  }
}

bool open_qa_action(AppState& s, const std::string& path) {
  try {
    open_qa(s.data, path);
    std::string restored;
    s.labels = AnnotationBridge::open(path, s.data.records, &restored);
    s.recent.touch(RecentKind::qa, path);
    save_recent(s);
    report(s, "opened " + path + ": " + std::to_string(s.data.records.size()) + " records" +
                  (restored.empty() ? "" : "; " + restored));
    s.selected = -1;
    s.triage.dirty = true;
    return true;
  } catch (const std::exception& e) {
    report(s, e.what());
    return false;
  }
}

bool open_traces_action(AppState& s, int side, const std::string& path) {
  try {
    open_traces(s.sides[side].traces, path);
    s.recent.touch(RecentKind::traces, path);
    save_recent(s);
    report(s, "opened " + path + ": " +
                  std::to_string(s.sides[side].traces.traces.size()) + " traces");
    if (side == 1) s.live.compare = true;
    s.triage.dirty = true;
    return true;
  } catch (const std::exception& e) {
    report(s, e.what());
    return false;
  }
}

bool open_checkpoint_action(AppState& s, int side, const std::string& path) {
  try {
    s.sides[side].model.load(path);
    s.recent.touch(RecentKind::checkpoint, path);
    save_recent(s);
    report(s, "loaded checkpoint " + path);
    if (side == 1) s.live.compare = true;
    return true;
  } catch (const std::exception& e) {
    s.sides[side].error = e.what();
    report(s, e.what());
    return false;
  }
}

const model::QaRecord* selected_record(const AppState& s) {
  if (s.selected < 0 || s.selected >= static_cast<int>(s.data.records.size())) return nullptr;
  return s.labels ? &s.labels->record(s.selected) : &s.data.records[s.selected];
}

const model::Trace* side_trace(const AppState& s, int side) {
  const model::QaRecord* r = selected_record(s);
  const Side& sd = s.sides[side];
  const auto& live = sd.live;
  const auto& live_for = sd.live_for;
  if (live && (r ? live_for == r->id : live_for.empty())) return &*live;
  if (live && live_for.empty()) return &*live;  // a typed question about the shown scan
  if (!r) return nullptr;
  return sd.traces.find(r->id);
}

void select_record(AppState& s, int record_index) {
  if (record_index < 0 || record_index >= static_cast<int>(s.data.records.size())) return;
  const bool same_scan = s.selected >= 0 && s.data.records[s.selected].sample_token ==
                                                 s.data.records[record_index].sample_token;
  s.selected = record_index;
  ensure_scene(s.data, s.data.records[record_index].sample_token);
  s.fit_requested = true;  // the view follows the record (its objects may lie anywhere in the scan)
  s.measure.clicks = 0;
  s.triage.scroll_to_selected = true;
  s.annotate.message.clear();
  // A typed question's answer belongs to the scan it was asked on.
  if (!same_scan) {
    for (Side& sd : s.sides)
      if (sd.live_for.empty()) sd.live.reset();
  }
}

void select_relative(AppState& s, int step) {
  const auto& view = s.triage.view;
  if (view.empty()) return;
  int pos = -1;
  for (size_t k = 0; k < view.size(); ++k)
    if (s.triage.rows()[view[k]].record == s.selected) pos = static_cast<int>(k);
  int next = pos < 0 ? (step > 0 ? 0 : static_cast<int>(view.size()) - 1) : pos + step;
  next = std::clamp(next, 0, static_cast<int>(view.size()) - 1);
  select_record(s, s.triage.rows()[view[next]].record);
}

void select_by_id(AppState& s, const std::string& id) {
  auto it = s.data.record_by_id.find(id);
  if (it != s.data.record_by_id.end()) select_record(s, static_cast<int>(it->second));
}

void fit_view(AppState& s) {
  // The record's objects and the ego, with a margin; without a record, the middle of the scan
  // (1st..99th percentile, so a few far returns do not shrink the street).
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  bool any = false;
  auto add = [&](double x, double y) {
    xmin = any ? std::min(xmin, x) : x;
    xmax = any ? std::max(xmax, x) : x;
    ymin = any ? std::min(ymin, y) : y;
    ymax = any ? std::max(ymax, y) : y;
    any = true;
  };
  if (const model::QaRecord* r = selected_record(s)) {
    add(0, 0);
    for (const auto* o : {&r->target, &r->reference, &r->intermediate})
      if (*o) add((*o)->xy[0], (*o)->xy[1]);
    if (r->query_xy) add((*r->query_xy)[0], (*r->query_xy)[1]);
    if (const model::Trace* t = side_trace(s, 0))
      if (t->pred_xy) add((*t->pred_xy)[0], (*t->pred_xy)[1]);
    if (r->maneuver) {
      add(-6, -10);
      add(6, 20);
    }
  }
  if (any) {
    const double pad = 8.0, cx = 0.5 * (xmin + xmax), cy = 0.5 * (ymin + ymax);
    const double half = std::max({12.0, 0.5 * (xmax - xmin) + pad, 0.5 * (ymax - ymin) + pad});
    fit_extent(s.view, cx - half, cx + half, cy - half, cy + half, 0.02);
    return;
  }
  const auto& pts = s.data.scene.points;
  if (pts.empty()) {
    fit_extent(s.view, -30, 30, -30, 30);
    return;
  }
  std::vector<float> xs, ys;
  xs.reserve(pts.size());
  ys.reserve(pts.size());
  for (const auto& p : pts) {
    xs.push_back(p.x);
    ys.push_back(p.y);
  }
  const viz::ScalarRange rx = viz::percentile_range(std::move(xs), 0.01f, 0.99f);
  const viz::ScalarRange ry = viz::percentile_range(std::move(ys), 0.01f, 0.99f);
  xmin = rx.lo;
  xmax = rx.hi;
  ymin = ry.lo;
  ymax = ry.hi;
  fit_extent(s.view, xmin, xmax, ymin, ymax);
}

void refresh_triage(AppState& s) {
  auto& t = s.triage;
  const size_t n = s.data.records.size();
  for (int side = 0; side < kNumSides; ++side) {
    t.side_rows[side].clear();
    t.analyses[side].clear();
    t.errors[side].clear();
  }
  t.side_rows[0].reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const model::QaRecord& rec = s.labels ? s.labels->record(static_cast<int>(i)) : s.data.records[i];
    const model::Box* box = nullptr;
    if (rec.target)
      if (const model::Scene* kf = find_keyframe(s.data, rec.sample_token))
        box = model::find_box(*kf, rec.target->annotation_token);
    const model::LabelStatus label = s.labels ? s.labels->status(static_cast<int>(i)) : model::LabelStatus::unreviewed;
    const std::string note = s.labels ? s.labels->note(static_cast<int>(i)) : std::string();
    for (int side = 0; side < kNumSides; ++side) {
      const Side& sd = s.sides[side];
      const model::Trace* trace = sd.live && sd.live_for == rec.id ? &*sd.live : sd.traces.find(rec.id);
      t.side_rows[side].push_back(model::make_triage_row(static_cast<int>(i), rec, trace, box, label, note));
      t.analyses[side].push_back(t.side_rows[side].back().failure);
      t.errors[side].push_back(t.side_rows[side].back().metrics.error_m);
    }
  }
  t.dirty = false;
  apply_triage_filter(s);
}

void apply_triage_filter(AppState& s) {
  auto& t = s.triage;
  t.view = model::triage_view(t.rows(), t.filter, t.sort);
  for (int side = 0; side < kNumSides; ++side) t.counts[side] = model::count_failures(t.analyses[side], t.view);
  // The histogram ignores its own bar filter so every bar stays visible and clickable.
  model::TriageFilter no_bar = t.filter;
  no_bar.error_range.reset();
  const std::vector<int> hist_rows = t.error_range_active() ? model::triage_view(t.rows(), no_bar, t.sort) : t.view;
  t.histogram = model::build_error_histogram(t.errors[0], hist_rows, 0.5, 10);
  t.view_dirty = false;
}

void run_live(AppState& s, int side, const std::string& question) {
  Side& sd = s.sides[side];
  LiveModel& m = sd.model;
  std::string& err = sd.error;
  auto& out = sd.live;
  auto& out_for = sd.live_for;
  auto& timing = sd.timing;
  err.clear();
  const model::QaRecord* r = selected_record(s);
  const std::string q = question.empty() ? (r ? r->question : std::string()) : question;
  if (q.empty()) {
    err = "select a record or type a question";
    return;
  }
  if (!m.loaded()) {
    err = "no checkpoint loaded on this side (Open... > checkpoint)";
    return;
  }
  try {
    LiveAnswer a = m.answer(s.data.scene, q, question.empty() && r ? r->id : std::string());
    out = std::move(a.trace);
    out_for = question.empty() && r ? r->id : std::string();
    timing = a;
    timing.trace = model::Trace{};
    s.triage.dirty = true;
  } catch (const LiveError& e) {
    err = e.what();
    s.live.unknown_words = e.unknown_words;
  } catch (const std::exception& e) {
    err = e.what();
  }
}

std::string live_summary(const AppState& s, int side) {
  const Side& sd = s.sides[side];
  const std::string who = std::string("live ") + side_name(side);
  const std::string& err = sd.error;
  if (!err.empty()) {
    std::string line = who + ": " + err;
    if (!s.live.unknown_words.empty()) {
      line += "; unknown words:";
      for (const auto& w : s.live.unknown_words) line += " '" + w + "'";
    }
    return line;
  }
  const auto& t = sd.live;
  if (!t) return who + ": no answer yet";
  const auto& for_id = sd.live_for;
  const LiveAnswer& timing = sd.timing;
  char buf[160];
  std::string line = who + " on " + (for_id.empty() ? std::string("the typed question") : for_id) + ": answer '" +
                     t->answer_text + "'";
  if (t->pred_class) line += ", class " + *t->pred_class;
  if (t->pred_xy) {
    std::snprintf(buf, sizeof buf, ", p^ = (%.2f, %.2f)", (*t->pred_xy)[0], (*t->pred_xy)[1]);
    line += buf;
  }
  float amax = 0;
  for (const auto& p : t->proposals) amax = std::max(amax, p.alpha);
  std::snprintf(buf, sizeof buf, "; %zu proposals (alpha max %.3f, j* = %d), |N_ref| = %zu (beta), %zu point tokens (a_i)",
                t->proposals.size(), amax, t->j_star, t->beta_index.size(), t->token_a.size());
  line += buf;
  std::snprintf(buf, sizeof buf, "; encode %s%.1f ms, answer %.1f ms", timing.encoding_cached ? "(cached) " : "",
                timing.encode_ms, timing.answer_ms);
  return line + buf;
}

void undo_action(AppState& s) {
  if (!s.labels || !s.labels->can_undo()) {
    s.status = "nothing to undo";
    return;
  }
  const int idx = s.labels->undo();
  s.triage.dirty = true;
  s.annotate.loaded_for.clear();
  s.status = "undone (record " + (idx >= 0 ? s.data.records[idx].id : std::string("?")) + ")";
}

void redo_action(AppState& s) {
  if (!s.labels || !s.labels->can_redo()) {
    s.status = "nothing to redo";
    return;
  }
  const int idx = s.labels->redo();
  s.triage.dirty = true;
  s.annotate.loaded_for.clear();
  s.status = "redone (record " + (idx >= 0 ? s.data.records[idx].id : std::string("?")) + ")";
}

}  // namespace app
