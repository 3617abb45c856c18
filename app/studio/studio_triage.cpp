// The triage table: one row per record and side (metrics and failure analysis of each side's
// trace), the filtered and sorted view, failure counts and the error histogram.
#include "app/studio/annotation_bridge.h"
#include "app/studio/studio_actions.h"
#include "model/analysis/failure_taxonomy.h"

namespace app {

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
    // The status the record would be exported with: an edited record reads "corrected".
    const model::LabelStatus label =
        s.labels ? model::exported_status(s.labels->status(static_cast<int>(i)), s.labels->edited(static_cast<int>(i)))
                 : model::LabelStatus::unreviewed;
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
  constexpr int kBars = 10;
  t.histogram =
      model::build_error_histogram(t.errors[0], hist_rows, model::adaptive_bin_width(t.errors[0], hist_rows, kBars), kBars);
  t.view_dirty = false;
}

}  // namespace app
