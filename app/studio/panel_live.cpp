// Live model: run side A's checkpoint or backend (and B's, for the comparison) on the selected
// record or on a typed question; show the answer, the time taken, the words the vocabulary
// does not know, a job in progress, and for a backend its errors and a Restart button.
// The canvas draws the returned trace's a_i, alpha and beta layers.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/studio/panels.h"
#include "app/studio/studio_actions.h"

namespace app {

void draw_record_summary(AppState& s, bool with_trace);

namespace {

// ui-map names of side B's items end in "_b".
std::string item_name(const char* base, int side) { return side == 0 ? base : std::string(base) + "_b"; }

void side_result(AppState& s, int side) {
  const Side& sd = s.sides[side];
  const auto& trace = sd.live;
  const auto& err = sd.error;
  const LiveAnswer& timing = sd.timing;
  const TraceSet& file = sd.traces;
  const std::string source = sd.worker ? sd.worker->description() : file.path.empty() ? "nothing open" : file.path;
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.0f, 0.45f, 0.70f, 1.0f));
  ImGui::TextWrapped("%s: %s", side_name(side), source.c_str());  // a backend's command can be long
  ImGui::PopStyleColor();
  s.ui_map.note_last_item(item_name("live_source", side), source);
  if (sd.worker) {
    const std::string busy = sd.worker->busy_text();
    if (!busy.empty()) {
      text_wrapped_disabled("%s...", busy.c_str());
      s.ui_map.note_last_item(item_name("live_busy", side), busy);
    }
    if (sd.worker->restartable()) {
      ImGui::PushID(side);
      if (ImGui::Button("Restart backend")) restart_backend_action(s, side);
      ImGui::PopID();
      s.ui_map.note_last_item(item_name("restart_backend", side));
    }
  }
  if (!err.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.8f, 0.2f, 0.0f, 1.0f));
    ImGui::TextWrapped("%s", err.c_str());
    ImGui::PopStyleColor();
    s.ui_map.note_last_item(item_name("live_error", side), err);
  }
  if (trace) {
    ImGui::TextWrapped("answer: %s", trace->answer_text.c_str());
    s.ui_map.note_last_item(item_name("live_answer", side), trace->answer_text);
    if (trace->pred_class) ImGui::TextWrapped("class: %s", trace->pred_class->c_str());
    if (trace->pred_xy) ImGui::TextWrapped("p^ = (%.2f, %.2f)%s", (*trace->pred_xy)[0], (*trace->pred_xy)[1],
                                    trace->fallback ? " (p~ kept)" : "");
    ImGui::TextWrapped("time: encode %s%.1f ms, answer %.1f ms", timing.encoding_cached ? "(cached) " : "", timing.encode_ms,
                timing.answer_ms);
    if (!timing.snapped.empty()) {
      std::string note = "snapped to the model's 0.25 m grid:";
      for (const auto& c : timing.snapped) note += " " + c;
      ImGui::TextWrapped("%s", note.c_str());
      s.ui_map.note_last_item(item_name("live_snapped", side), note);
    }
  } else if (const model::Trace* t = side_trace(s, side)) {
    ImGui::TextWrapped("trace file: %s", t->answer_text.c_str());
  }
}

}  // namespace

void draw_live_panel(AppState& s, const ScreenRect& r) {
  if (!begin_fixed_window("Live model", r)) {
    ImGui::End();
    return;
  }
  if (!LiveModel::built_with_network())
    text_wrapped_colored({0.8f, 0.2f, 0.0f, 1.0f}, "Built without the network: traces files and --backend only.");
  draw_record_summary(s, false);
  ImGui::Separator();
  const bool run = ImGui::Button("Run on selected record");
  s.ui_map.note_last_item("run_live");
  if (run) {
    for (int side = 0; side < kNumSides; ++side)
      if (side == 0 || (s.live.compare && s.sides[side].worker)) run_live(s, side, "");
  }
  ImGui::TextUnformatted("Ask about this scan:");
  ImGui::PushItemWidth(-1);
  const bool enter = ImGui::InputTextWithHint("##question", "What is in front of the car at (3.25, 10.00)?",
                                              &s.live.question, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::PopItemWidth();
  s.ui_map.note_last_item("question");
  const bool ask = ImGui::Button("Ask");
  s.ui_map.note_last_item("ask");
  if ((ask || enter) && !s.live.question.empty()) {
    s.live.unknown_words.clear();
    for (int side = 0; side < kNumSides; ++side)
      if (side == 0 || (s.live.compare && s.sides[side].worker)) run_live(s, side, s.live.question);
  }
  if (!s.live.unknown_words.empty()) {
    std::string words;
    for (const auto& w : s.live.unknown_words) words += (words.empty() ? "'" : ", '") + w + "'";
    text_wrapped_colored({0.8f, 0.2f, 0.0f, 1.0f}, "Unknown words: %s", words.c_str());
  }
  if (ImGui::Checkbox("Compare side by side (A | B, one view)", &s.live.compare))
    s.triage.view_dirty = true;  // the comparison filters and columns come and go with it
  ImGui::Separator();
  side_result(s, 0);
  if (s.live.compare) {
    ImGui::Separator();
    side_result(s, 1);
  }
  ImGui::End();
}

}  // namespace app
