// The selected record in words: question, answer, prediction, per-query metrics and the
// failure analysis (which stage of PRL went wrong), beside the triage table.
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>

#include "app/studio/annotation_bridge.h"
#include "app/studio/panels.h"
#include "app/studio/studio_actions.h"
#include "model/analysis/object_shares.h"
#include "model/analysis/failure_taxonomy.h"
#include "model/analysis/prl_ceiling.h"
#include "model/analysis/query_metrics.h"
#include "model/analysis/triage_table.h"
#include "model/record_index.h"
#include "viz/bev_layers.h"

namespace app {

namespace {

void object_line(const char* role, const std::optional<model::QaObject>& o) {
  if (!o) return;
  ImGui::TextWrapped("%-12s %s at (%.2f, %.2f)", role, o->cls.c_str(), o->xy[0], o->xy[1]);
}

// What a model answered: its name, the answer text, the class and p^; `side` is "" for A
// alone, "B " for the comparison's second model.
void answer_lines(const model::Trace& t, const char* side) {
  ImGui::TextWrapped("%smodel: %s (%s)", side, t.model.c_str(), t.variant.c_str());
  ImGui::TextWrapped("%sanswer: %s", side, t.answer_text.c_str());
  if (t.pred_class) ImGui::TextWrapped("%spredicted class: %s", side, t.pred_class->c_str());
  if (t.pred_xy) ImGui::TextWrapped("%sp^ = (%.2f, %.2f)", side, (*t.pred_xy)[0], (*t.pred_xy)[1]);
}

// A side's trace for the selected record below a separator, with its answer lines; null (and
// `none` said) when the side has no trace for it.
const model::Trace* side_answer(AppState& s, int side, const char* none) {
  ImGui::Separator();
  const model::Trace* t = side_trace(s, side);
  const model::QaRecord* r = selected_record(s);
  const std::string error = r ? s.sides[side].traces.load_error(r->id) : "";
  if (!error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.8f, 0.2f, 0.0f, 1.0f));
    ImGui::TextWrapped("%s", error.c_str());  // the trace file changed or broke after it was opened
    ImGui::PopStyleColor();
    s.ui_map.note_last_item(side == 0 ? "trace_error" : "trace_error_b", error);
  } else if (!t) {
    ImGui::TextWrapped("%s", none);
  } else {
    answer_lines(*t, side == 0 ? "" : "B ");
  }
  return t;
}

}  // namespace

void draw_record_summary(AppState& s, bool with_trace) {
  const model::QaRecord* r = selected_record(s);
  if (!r) {
    ImGui::TextWrapped("No record selected. Open a QA file (Open...) and click a row, or press J / K.");
    return;
  }
  ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(0, 114, 178, 255));
  ImGui::TextWrapped("%s", r->id.c_str());
  ImGui::PopStyleColor();
  ImGui::TextWrapped("Q: %s", r->question.c_str());
  ImGui::TextWrapped("A: %s", r->answer.c_str());
  object_line("target", r->target);
  object_line("reference", r->reference);
  object_line("intermediate", r->intermediate);
  if (r->maneuver) ImGui::TextWrapped("maneuver %s: feasible = %s", r->maneuver->c_str(), r->feasible && *r->feasible ? "yes" : "no");
  if (s.labels) {
    const auto st = s.labels->status(s.selected);
    ImGui::TextWrapped("label: %s%s", model::label_status_name(st), s.labels->edited(s.selected) ? " (corrected)" : "");
    const std::string note = s.labels->note(s.selected);
    if (!note.empty()) ImGui::TextWrapped("note: %s", note.c_str());
  }
  if (!with_trace) return;
  const model::Trace* t = side_answer(s, 0, "No trace for this record (open a traces file or run the model in Live model).");
  if (!t) return;
  if (t->p_coarse) ImGui::TextWrapped("p~ = (%.2f, %.2f)%s", (*t->p_coarse)[0], (*t->p_coarse)[1], t->fallback ? " (fallback)" : "");
  ImGui::TextWrapped("j* = %d of M = %zu, |N_ref| = %zu", t->j_star, t->proposals.size(), t->beta_index.size());
  if (!t->proposals.empty() && s.data.scene_token == r->sample_token) {  // zero-shot readout, as `eval` prints it
    model::ObjectShares z;
    model::add_scan_proposals(s.data.scene, *t, z);
    const model::Box* target_box = r->target ? model::find_box(s.data.scene, *r->target) : nullptr;
    model::add_question_argmax(s.data.scene, *r, target_box, *t, z);
    ImGui::TextWrapped("proposals on objects (box + 0.5 m): %d of %d (%.0f %%)", z.proposals_on_object, z.proposals,
                       100.0 * z.proposal_share());
    const int j = model::argmax_alpha(*t);
    // Where it landed (target, a named hop, another object ...), as the report's table says it;
    // without a target only whether it is on an annotated object.
    const char* where = z.argmax_on_object ? "on an annotated object" : "on no annotated object";
    if (j >= 0 && r->target)
      where = model::argmax_landing_words(model::argmax_landing(s.data.scene, *r, target_box, t->proposals[j].p));
    ImGui::TextWrapped("argmax-alpha proposal j=%d: %s", j, where);
    if (z.tokens > 0)
      ImGui::TextWrapped("point tokens on objects: %d of %d (%.0f %%)", z.tokens_on_object, z.tokens,
                         100.0 * z.token_share());
  }
  // Where each hop of a multi-hop model landed, against the object the question names for it.
  for (size_t k = 0; k < t->hops.size(); ++k) {
    const model::TraceHop& h = t->hops[k];
    const auto at = viz::hop_position(*t, k);
    const std::optional<model::QaObject>* named =
        h.role == "reference" ? &r->reference : h.role == "intermediate" ? &r->intermediate : nullptr;
    std::string line = "hop " + std::to_string(k + 1) + (h.role.empty() ? "" : " (" + h.role + ")") + ": j* = " +
                       std::to_string(h.j_star);
    char buf[96];
    if (at) {
      std::snprintf(buf, sizeof buf, ", at (%.2f, %.2f)", (*at)[0], (*at)[1]);
      line += buf;
    }
    if (at && named && *named) {
      std::snprintf(buf, sizeof buf, ", %.2f m from the %s", std::hypot((*at)[0] - (**named).xy[0], (*at)[1] - (**named).xy[1]),
                    h.role.c_str());
      line += buf;
    }
    ImGui::TextWrapped("%s", line.c_str());
    s.ui_map.note_last_item("record_hop" + std::to_string(k + 1), line);
  }
  if (t->offset) ImGui::TextWrapped("learned offset (%.2f, %.2f) m, included in p^", (*t->offset)[0], (*t->offset)[1]);
  ImGui::TextWrapped("time: encoder %.1f, LM %.1f, PRL %.1f ms", t->encoder_ms, t->lm_ms, t->prl_ms);
  for (const auto& row : s.triage.rows()) {
    if (row.record != s.selected) continue;
    const auto& m = row.metrics;
    if (m.error_m)
      ImGui::TextWrapped("error %.2f m   hit @%g %s  @%g %s  @%g %s", *m.error_m, model::kHitRadii[0], m.hit[0] ? "yes" : "no",
                  model::kHitRadii[1], m.hit[1] ? "yes" : "no", model::kHitRadii[2], m.hit[2] ? "yes" : "no");
    if (m.class_correct) ImGui::TextWrapped("class %s", *m.class_correct ? "right" : "wrong");
    if (m.answer_correct) ImGui::TextWrapped("yes/no %s", *m.answer_correct ? "right" : "wrong");
    const auto& f = row.failure;
    ImGui::TextWrapped("failure: %s%s", model::loc_failure_name(f.loc), f.class_miss ? " + class miss" : "");
    if (f.loc == model::LocFailure::retrieval_miss)
      ImGui::TextWrapped("best positive proposal j=%d has alpha rank %d", f.best_positive, f.best_positive_rank);
    if (f.loc != model::LocFailure::not_applicable) {
      if (f.box_known) ImGui::TextWrapped("|P+| = %d (target box + %g m)", f.num_positive, model::kPositiveBoxMargin);
      else ImGui::TextWrapped("|P+| = %d (%g m radius, no box)", f.num_positive, model::kPositiveRadius);
      // How near any beta could bring p^: tells a face-only view (geometry) from a model error.
      const auto c = model::prl_ceiling(*t, r->target->xy, viz::trace_r_agg(*t));
      if (c.given_j_star != model::kNoHull)
        ImGui::TextWrapped("ceiling: best beta for this j* is %.2f m off", c.given_j_star);
      if (c.best_proposal_j >= 0)
        ImGui::TextWrapped("ceiling: best proposal j=%d, best beta: %.2f m off", c.best_proposal_j, c.best_proposal);
    }
  }
}

// Comparing: side B's whole answer for the same record, and how its error differs from A's.
void draw_side_b_answer(AppState& s) {
  const model::QaRecord* r = selected_record(s);
  if (!r || !s.live.compare) return;
  if (!side_answer(s, 1, "B: no trace for this record.")) return;
  const auto& rows = s.triage.side_rows;
  for (size_t i = 0; i < rows[1].size() && i < rows[0].size(); ++i) {
    if (rows[1][i].record != s.selected) continue;
    const auto& m = rows[1][i].metrics;
    char line[160] = "";
    if (m.error_m) {
      const auto d = model::error_difference(rows[0][i], rows[1][i]);
      if (d) std::snprintf(line, sizeof line, "B error %.2f m (B - A = %+.2f m)", *m.error_m, *d);
      else std::snprintf(line, sizeof line, "B error %.2f m", *m.error_m);
    } else if (m.answer_correct) {
      std::snprintf(line, sizeof line, "B yes/no %s", *m.answer_correct ? "right" : "wrong");
    }
    if (m.class_correct)
      std::snprintf(line + std::strlen(line), sizeof line - std::strlen(line), "%sB class %s", line[0] ? ", " : "",
                    *m.class_correct ? "right" : "wrong");
    if (line[0]) {
      ImGui::TextWrapped("%s", line);
      s.ui_map.note_last_item("record_b_error", line);
    }
  }
}

void draw_record_panel(AppState& s, const ScreenRect& r) {
  if (!begin_fixed_window("Record", r)) {
    ImGui::End();
    return;
  }
  draw_record_summary(s, true);
  draw_side_b_answer(s);
  ImGui::Separator();
  ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(110, 110, 110, 255));
  ImGui::TextWrapped("Keys: J/K next/previous record, F fit, 1-7 layers, 8 colouring, M measure, "
                     "Ctrl+Z undo, Ctrl+Shift+Z redo. Drag to pan, wheel to zoom.");
  ImGui::PopStyleColor();
  ImGui::End();
}

}  // namespace app
