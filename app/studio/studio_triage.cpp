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
  t.differences.clear();
  t.side_rows[0].reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const model::QaRecord& rec = s.labels ? s.labels->record(static_cast<int>(i)) : s.data.records[i];
    const model::Box* box = s.data.index.target_box(rec);
    // The status the record would be exported with: an edited record reads "corrected".
    const model::LabelStatus label =
        s.labels ? model::exported_status(s.labels->status(static_cast<int>(i)), s.labels->edited(static_cast<int>(i)))
                 : model::LabelStatus::unreviewed;
    const std::string note = s.labels ? s.labels->note(static_cast<int>(i)) : std::string();
    for (int side = 0; side < kNumSides; ++side) {
      const Side& sd = s.sides[side];
      const model::Trace* trace = sd.live && sd.live_for == rec.id ? &*sd.live : sd.traces.summary(rec.id);
      t.side_rows[side].push_back(model::make_triage_row(static_cast<int>(i), rec, trace, box, label, note));
      t.analyses[side].push_back(t.side_rows[side].back().failure);
      t.errors[side].push_back(t.side_rows[side].back().metrics.error_m);
    }
  }
  for (size_t i = 0; i < n; ++i) t.differences.push_back(model::error_difference(t.side_rows[0][i], t.side_rows[1][i]));
  t.dirty = false;
  apply_triage_filter(s);
}

void apply_triage_filter(AppState& s) {
  auto& t = s.triage;
  // Comparing: side B's rows take part in the comparison filters and the B columns.
  const bool compare = s.live.compare && t.side_rows[1].size() == t.rows().size();
  const std::vector<model::TriageRow>* rows_b = compare ? &t.side_rows[1] : nullptr;
  model::TriageFilter f = t.filter;
  if (!compare) {
    f.comparison = model::Comparison::any;
    f.difference_range.reset();
  }
  t.view = model::triage_view(t.rows(), f, t.sort, rows_b);
  for (int side = 0; side < kNumSides; ++side) t.counts[side] = model::count_failures(t.analyses[side], t.view);
  // Each histogram ignores its own bar filter so every bar stays visible and clickable.
  model::TriageFilter no_bar = f;
  no_bar.error_range.reset();
  const std::vector<int> hist_rows = f.error_range ? model::triage_view(t.rows(), no_bar, t.sort, rows_b) : t.view;
  constexpr int kBars = 10;
  t.histogram =
      model::build_error_histogram(t.errors[0], hist_rows, model::adaptive_bin_width(t.errors[0], hist_rows, kBars), kBars);
  t.a_right_b_wrong = t.a_wrong_b_right = 0;
  if (compare) {
    model::TriageFilter no_diff_bar = f;
    no_diff_bar.difference_range.reset();
    const std::vector<int> diff_rows =
        f.difference_range ? model::triage_view(t.rows(), no_diff_bar, t.sort, rows_b) : t.view;
    t.difference = model::build_difference_histogram(t.differences, diff_rows, kBars);
    // The counts the comparison filter would show, over the rows the other filters keep (a
    // count needs no sorted view: row_matches per row).
    model::TriageFilter no_cmp = f;
    no_cmp.comparison = model::Comparison::any;
    for (size_t i = 0; i < t.rows().size(); ++i) {
      if (!model::row_matches(t.rows()[i], no_cmp, &t.side_rows[1][i])) continue;
      const auto &a = t.rows()[i].metrics.correct, &b = t.side_rows[1][i].metrics.correct;
      if (a && b && *a && !*b) ++t.a_right_b_wrong;
      if (a && b && !*a && *b) ++t.a_wrong_b_right;
    }
  }
  t.view_dirty = false;
}

}  // namespace app
