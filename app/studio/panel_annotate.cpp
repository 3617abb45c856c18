// Annotation: mark the selected record verified / wrong / ambiguous with a note, correct its
// target by clicking a box, change the class, flip a maneuver label, edit the question; the
// corrected record is re-checked against the docs/qa_rules.md rules and what it breaks is listed.
// Every change goes through AnnotationBridge, which journals it before it is shown as saved.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/studio/annotation_bridge.h"
#include "app/studio/panels.h"
#include "app/studio/studio_actions.h"

namespace app {

void draw_record_summary(AppState& s, bool with_trace);

namespace {

void load_inputs(AppState& s) {
  const model::QaRecord* r = selected_record(s);
  auto& in = s.annotate;
  if (!r || in.loaded_for == r->id + "#" + std::to_string(s.labels->revision())) return;
  in.loaded_for = r->id + "#" + std::to_string(s.labels->revision());
  in.note = s.labels->note(s.selected);
  in.status_combo = static_cast<int>(s.labels->status(s.selected));
  in.question = r->question;
  in.class_combo = 0;
  if (r->target)
    for (int c = 0; c < model::kNumClasses; ++c)
      if (r->target->cls == model::kClassNames[c]) in.class_combo = c;
  in.rule_violations = s.labels->check_rules(s.selected, s.data.scene);
}

void after_change(AppState& s, bool ok, const std::string& what, const std::string& err) {
  s.annotate.message = ok ? what + " (journaled)" : what + " refused: " + err;
  s.status = s.annotate.message;
  if (ok) {
    s.triage.dirty = true;
    s.annotate.loaded_for.clear();
  }
}

}  // namespace

void draw_readonly_banner(AppState& s) {
  if (s.labels_readonly.empty()) return;
  const std::string text = "Labels are read-only: " + s.labels_readonly +
                           ". The records are shown as the QA file holds them, without the journal's changes; "
                           "nothing is written. Close the other studio, or open a copy of the QA file in a "
                           "writable folder, to edit.";
  ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(200, 80, 0, 255));
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
  s.ui_map.note_last_item("labels_readonly", text);
}

void draw_annotate_panel(AppState& s, const ScreenRect& r) {
  if (!begin_fixed_window("Annotate", r)) {
    ImGui::End();
    return;
  }
  if (!s.labels) draw_readonly_banner(s);
  if (!s.labels || s.selected < 0) {
    ImGui::TextWrapped(s.labels_readonly.empty() ? "Open a QA file and select a record to annotate it."
                                                 : "Nothing can be edited while the labels are read-only.");
    ImGui::End();
    return;
  }
  load_inputs(s);
  auto& in = s.annotate;
  draw_record_summary(s, false);
  ImGui::Separator();
  const char* statuses[] = {"unreviewed", "verified", "wrong", "ambiguous"};
  std::string err;
  for (int k = 1; k < 4; ++k) {
    if (k > 1) ImGui::SameLine();
    if (ImGui::Button(statuses[k], {90, 0})) {
      const bool ok = s.labels->set_label(s.selected, static_cast<model::LabelStatus>(k), in.note, &err);
      after_change(s, ok, std::string("marked ") + statuses[k], err);
    }
    s.ui_map.note_last_item(statuses[k]);
  }
  ImGui::PushItemWidth(-1);
  ImGui::InputTextWithHint("##note", "note (saved with the next label)", &in.note);
  ImGui::PopItemWidth();
  ImGui::Separator();
  const model::QaRecord* rec = selected_record(s);
  const bool picking = s.tool == Tool::pick_target;
  if (picking) ImGui::PushStyleColor(ImGuiCol_Button, IM_COL32(230, 159, 0, 255));
  if (ImGui::Button(picking ? "Click a box on the canvas..." : "Correct target: pick a box")) {
    s.tool = picking ? Tool::inspect : Tool::pick_target;
  }
  s.ui_map.note_last_item("pick_target");
  if (picking) ImGui::PopStyleColor();
  if (rec->target) {
    ImGui::PushItemWidth(170);
    auto getter = [](void*, int i, const char** out) {
      *out = model::kClassNames[i].data();
      return true;
    };
    ImGui::Combo("##cls", &in.class_combo, getter, nullptr, model::kNumClasses);
    ImGui::PopItemWidth();
    ImGui::SameLine();
    if (ImGui::Button("Set class")) {
      const bool ok = s.labels->set_class(s.selected, std::string(model::kClassNames[in.class_combo]), &err);
      after_change(s, ok, "class set", err);
    }
  }
  if (rec->maneuver) {
    if (ImGui::Button(rec->feasible && *rec->feasible ? "Flip maneuver: yes -> no" : "Flip maneuver: no -> yes")) {
      const bool ok = s.labels->flip_maneuver(s.selected, &err);
      after_change(s, ok, "maneuver flipped", err);
    }
  }
  ImGui::TextUnformatted("Question:");
  ImGui::PushItemWidth(-1);
  ImGui::InputText("##qedit", &in.question);
  ImGui::PopItemWidth();
  if (ImGui::Button("Apply question") && in.question != rec->question) {
    const bool ok = s.labels->set_question(s.selected, in.question, &err);
    after_change(s, ok, "question edited", err);
  }
  ImGui::Separator();
  if (in.rule_violations.empty()) {
    text_wrapped_colored({0.0f, 0.55f, 0.35f, 1.0f}, "Passes the docs/qa_rules.md rules on this scan.");
  } else {
    text_wrapped_colored({0.8f, 0.2f, 0.0f, 1.0f}, "Breaks %zu docs/qa_rules.md rule(s):", in.rule_violations.size());
    for (const auto& v : in.rule_violations) {
      ImGui::Bullet();
      ImGui::TextWrapped("%s", v.c_str());
    }
  }
  ImGui::Separator();
  if (!in.message.empty()) ImGui::TextWrapped("%s", in.message.c_str());
  text_wrapped_disabled("journal: %s", s.labels->journal_path().c_str());
  // The export goes where the user says; the source QA file is never the target (the output
  // helper refuses an output that is one of the command's inputs).
  if (in.export_path.empty()) in.export_path = s.data.qa_path + ".corrected.jsonl";
  ImGui::PushItemWidth(-ImGui::CalcTextSize("Export corrected QA").x - 3 * ImGui::GetStyle().FramePadding.x -
                       ImGui::GetStyle().ItemSpacing.x);
  ImGui::InputText("##export_path", &in.export_path);
  s.ui_map.note_last_item("export_path", in.export_path);
  ImGui::PopItemWidth();
  ImGui::SameLine();
  if (ImGui::Button("Export corrected QA")) {
    const std::string out = in.export_path;
    try {
      s.labels->export_qa(out);
      s.status = "exported " + out;
    } catch (const std::exception& e) {
      s.status = e.what();
    }
  }
  s.ui_map.note_last_item("export", s.status);
  ImGui::End();
}

}  // namespace app
