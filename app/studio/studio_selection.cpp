// Which record is selected, the trace each side shows for it, J / K through the table, and
// fitting the view to the record or the scan.
#include <algorithm>
#include <vector>

#include "app/studio/annotation_bridge.h"
#include "app/studio/studio_actions.h"
#include "viz/bev_layers.h"

namespace app {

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
  if (const auto i = s.data.index.record_index(id)) select_record(s, static_cast<int>(*i));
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

}  // namespace app
