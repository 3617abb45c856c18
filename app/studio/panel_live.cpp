// Live model: run checkpoint A (and B, for the comparison) on the selected record or on a
// typed question; show the answer, the time taken and the words the vocabulary does not know.
// The canvas draws the returned trace's a_i, alpha and beta layers.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/studio/panels.h"
#include "app/studio/studio_actions.h"

namespace app {

void draw_record_summary(AppState& s, bool with_trace);

namespace {

void side_result(AppState& s, int side) {
  const Side& sd = s.sides[side];
  const LiveModel& m = sd.model;
  const auto& trace = sd.live;
  const auto& err = sd.error;
  const LiveAnswer& timing = sd.timing;
  const TraceSet& file = sd.traces;
  ImGui::TextColored({0.0f, 0.45f, 0.70f, 1.0f}, "%s: %s", side_name(side),
                     m.loaded() ? m.description().c_str() : (file.path.empty() ? "nothing open" : file.path.c_str()));
  if (!err.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.8f, 0.2f, 0.0f, 1.0f));
    ImGui::TextWrapped("%s", err.c_str());
    ImGui::PopStyleColor();
  }
  if (trace) {
    ImGui::TextWrapped("answer: %s", trace->answer_text.c_str());
    if (trace->pred_class) ImGui::Text("class: %s", trace->pred_class->c_str());
    if (trace->pred_xy) ImGui::Text("p^ = (%.2f, %.2f)%s", (*trace->pred_xy)[0], (*trace->pred_xy)[1],
                                    trace->fallback ? " (p~ kept)" : "");
    ImGui::Text("time: encode %s%.1f ms, answer %.1f ms", timing.encoding_cached ? "(cached) " : "", timing.encode_ms,
                timing.answer_ms);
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
    ImGui::TextColored({0.8f, 0.2f, 0.0f, 1.0f}, "Built without the network: traces files only.");
  draw_record_summary(s, false);
  ImGui::Separator();
  if (ImGui::Button("Run on selected record")) {
    for (int side = 0; side < kNumSides; ++side)
      if (side == 0 || (s.live.compare && s.sides[side].model.loaded())) run_live(s, side, "");
  }
  ImGui::TextUnformatted("Ask about this scan:");
  ImGui::PushItemWidth(-1);
  const bool enter = ImGui::InputTextWithHint("##question", "What is in front of the car at (3.25, 10.00)?",
                                              &s.live.question, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::PopItemWidth();
  if ((ImGui::Button("Ask") || enter) && !s.live.question.empty()) {
    s.live.unknown_words.clear();
    for (int side = 0; side < kNumSides; ++side)
      if (side == 0 || (s.live.compare && s.sides[side].model.loaded())) run_live(s, side, s.live.question);
  }
  if (!s.live.unknown_words.empty()) {
    std::string words;
    for (const auto& w : s.live.unknown_words) words += (words.empty() ? "'" : ", '") + w + "'";
    ImGui::TextColored({0.8f, 0.2f, 0.0f, 1.0f}, "Unknown words: %s", words.c_str());
  }
  ImGui::Checkbox("Compare side by side (A | B, one view)", &s.live.compare);
  ImGui::Separator();
  side_result(s, 0);
  if (s.live.compare) {
    ImGui::Separator();
    side_result(s, 1);
  }
  ImGui::End();
}

}  // namespace app
