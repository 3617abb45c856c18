// Triage: filters, the table of QA records (sortable by any column, clipped for speed),
// failure-taxonomy counts over the filtered set, and the error histogram whose bars filter
// the table when clicked. The numbers come from model/analysis; this file only draws them.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app/studio/panels.h"
#include "app/studio/studio_actions.h"

namespace app {

namespace {

const char* kTaskItems[] = {"any task", "localization", "object_identification", "single_step", "multi_step",
                            "maneuver"};
const char* kRelationItems[] = {"any relation", "front", "back", "left", "right"};
const char* kCorrectItems[] = {"correct or not", "correct", "incorrect"};
const char* kLabelItems[] = {"any label", "unreviewed", "verified", "wrong", "ambiguous", "corrected"};

bool class_getter(void*, int idx, const char** out) {
  static_assert(model::kNumClasses == 8, "class list");
  *out = idx == 0 ? "any class" : model::kClassNames[idx - 1].data();
  return true;
}

void draw_filters(AppState& s) {
  auto& t = s.triage;
  bool changed = false;
  ImGui::PushItemWidth(150);
  changed |= ImGui::Combo("##task", &t.task_combo, kTaskItems, IM_ARRAYSIZE(kTaskItems));
  ImGui::SameLine();
  changed |= ImGui::Combo("##class", &t.class_combo, class_getter, nullptr, model::kNumClasses + 1);
  ImGui::SameLine();
  changed |= ImGui::Combo("##rel", &t.relation_combo, kRelationItems, IM_ARRAYSIZE(kRelationItems));
  changed |= ImGui::Combo("##correct", &t.correct_combo, kCorrectItems, IM_ARRAYSIZE(kCorrectItems));
  ImGui::SameLine();
  changed |= ImGui::Combo("##label", &t.label_combo, kLabelItems, IM_ARRAYSIZE(kLabelItems));
  ImGui::SameLine();
  changed |= ImGui::Checkbox("error >", &t.error_above_on);
  ImGui::SameLine();
  ImGui::PushItemWidth(60);
  changed |= ImGui::DragFloat("m##errabove", &t.error_above, 0.05f, 0.0f, 100.0f, "%.2f");
  ImGui::PopItemWidth();
  if (s.live.compare) {  // the two models on the same records
    char items[3][48];
    std::snprintf(items[0], sizeof items[0], "A and B: any");
    std::snprintf(items[1], sizeof items[1], "A right, B wrong (%d)", t.a_right_b_wrong);
    std::snprintf(items[2], sizeof items[2], "A wrong, B right (%d)", t.a_wrong_b_right);
    const char* shown[3] = {items[0], items[1], items[2]};
    ImGui::PushItemWidth(190);
    changed |= ImGui::Combo("##compare", &t.compare_combo, shown, 3);
    ImGui::PopItemWidth();
    s.ui_map.note_last_item("compare_filter", shown[t.compare_combo]);
  }
  ImGui::PopItemWidth();
  ImGui::PushItemWidth(-90);
  changed |= ImGui::InputTextWithHint("##search", "search id, question, class, note...", &t.text);
  ImGui::PopItemWidth();
  ImGui::SameLine();
  if (ImGui::Button("Clear")) {
    t.task_combo = t.class_combo = t.relation_combo = t.correct_combo = t.label_combo = 0;
    t.error_above_on = false;
    t.text.clear();
    t.compare_combo = 0;
    t.filter.error_range.reset();
    t.filter.difference_range.reset();
    t.selected_bar = t.selected_difference_bar = -1;
    changed = true;
  }
  if (!changed) return;
  t.filter.task = t.task_combo > 0 ? std::optional<model::Task>(static_cast<model::Task>(t.task_combo - 1)) : std::nullopt;
  t.filter.cls = t.class_combo > 0 ? std::optional<std::string>(std::string(model::kClassNames[t.class_combo - 1]))
                                   : std::nullopt;
  t.filter.relation = t.relation_combo > 0 ? std::optional<std::string>(kRelationItems[t.relation_combo]) : std::nullopt;
  t.filter.correctness = static_cast<model::Correctness>(t.correct_combo);
  t.filter.label = t.label_combo > 0
                       ? std::optional<model::LabelStatus>(static_cast<model::LabelStatus>(t.label_combo - 1))
                       : std::nullopt;
  t.filter.error_above = t.error_above_on ? std::optional<double>(t.error_above) : std::nullopt;
  t.filter.comparison = static_cast<model::Comparison>(t.compare_combo);
  t.filter.text = t.text;
  t.view_dirty = true;
}

// The error in metres (red past the largest hit radius), else right / wrong for class and
// yes/no answers.
void error_cell(const model::TriageRow& row) {
  char buf[32];
  if (row.metrics.error_m) {
    std::snprintf(buf, sizeof buf, "%.2f", *row.metrics.error_m);
    const bool bad = *row.metrics.error_m > model::kHitRadii[2];
    if (bad) ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(200, 40, 0, 255));
    ImGui::TextUnformatted(buf);
    if (bad) ImGui::PopStyleColor();
  } else if (row.metrics.answer_correct) {
    ImGui::TextUnformatted(*row.metrics.answer_correct ? "right" : "wrong");
  } else if (row.metrics.class_correct) {
    ImGui::TextUnformatted(*row.metrics.class_correct ? "right" : "wrong");
  }
}

const char* hit_mark(const model::TriageRow& r, int k) {
  if (!r.metrics.error_m) return "";
  return r.metrics.hit[k] ? "yes" : "-";
}

void draw_table(AppState& s, float height) {
  auto& t = s.triage;
  const ImGuiTableFlags flags = ImGuiTableFlags_Sortable | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_ScrollX | ImGuiTableFlags_Resizable |
                                ImGuiTableFlags_SizingFixedFit;
  // Comparing: side B's error (or right / wrong) and B - A right after A's error.
  const bool both = s.live.compare;
  using C = model::TriageColumn;
  std::vector<C> cols = {C::id, C::task, C::relations, C::cls, C::distance, C::error};
  if (both) cols.insert(cols.end(), {C::error_b, C::error_diff});
  cols.insert(cols.end(), {C::hit_05, C::hit_1, C::hit_2, C::label});
  if (!ImGui::BeginTable("triage", static_cast<int>(cols.size()), flags, {0, height})) return;
  ImGui::TableSetupScrollFreeze(1, 1);
  char hit_headers[3][16];
  for (int h = 0; h < 3; ++h) std::snprintf(hit_headers[h], sizeof hit_headers[h], "@%g", model::kHitRadii[h]);
  auto header = [&](C c) -> const char* {
    switch (c) {
      case C::id: return "id";
      case C::task: return "task";
      case C::relations: return "relations";
      case C::cls: return "class";
      case C::distance: return "dist m";
      case C::error: return both ? "error A" : "error m";
      case C::error_b: return "error B";
      case C::error_diff: return "B - A";
      case C::hit_05: return hit_headers[0];
      case C::hit_1: return hit_headers[1];
      case C::hit_2: return hit_headers[2];
      default: return "label";
    }
  };
  auto min_width = [](C c) -> float {
    switch (c) {
      case C::id: return 84;
      case C::task: return 128;
      case C::relations: return 74;
      case C::cls: return 76;
      case C::distance: return 52;
      case C::error: case C::error_b: return 58;
      case C::error_diff: return 52;
      case C::hit_05: return 32;
      case C::hit_1: case C::hit_2: return 26;
      default: return 70;
    }
  };
  for (size_t c = 0; c < cols.size(); ++c) {
    // Wide enough for the header and its sort arrow, so no header is cut at any font size.
    const float w = std::max(min_width(cols[c]), ImGui::CalcTextSize(header(cols[c])).x + ImGui::GetFontSize() +
                                                     2 * ImGui::GetStyle().CellPadding.x);
    ImGui::TableSetupColumn(header(cols[c]), (c == 0 ? ImGuiTableColumnFlags_DefaultSort : 0) | ImGuiTableColumnFlags_WidthFixed,
                            w, static_cast<ImGuiID>(cols[c]));
  }
  ImGui::TableHeadersRow();
  if (ImGuiTableSortSpecs* spec = ImGui::TableGetSortSpecs()) {
    if (spec->SpecsDirty && spec->SpecsCount > 0) {
      t.sort.column = static_cast<model::TriageColumn>(spec->Specs[0].ColumnUserID);
      t.sort.ascending = spec->Specs[0].SortDirection != ImGuiSortDirection_Descending;
      spec->SpecsDirty = false;
      apply_triage_filter(s);
    }
  }
  ImGuiListClipper clip;
  clip.Begin(static_cast<int>(t.view.size()));
  int selected_pos = -1;
  if (t.scroll_to_selected) {
    for (size_t k = 0; k < t.view.size(); ++k)
      if (t.rows()[t.view[k]].record == s.selected) selected_pos = static_cast<int>(k);
    if (selected_pos >= 0) clip.ForceDisplayRangeByIndices(selected_pos, selected_pos + 1);
  }
  char buf[32];
  while (clip.Step()) {
    for (int k = clip.DisplayStart; k < clip.DisplayEnd; ++k) {
      const model::TriageRow& row = t.rows()[t.view[k]];
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      const bool sel = row.record == s.selected;
      // "<sample_token>/<task>/<k>": the token's first 8 characters and k identify a row here;
      // the whole id is in the record panel and the search matches it.
      const size_t slash = row.id.find('/'), last = row.id.rfind('/');
      const std::string shown = slash == std::string::npos ? row.id
                                                           : row.id.substr(0, std::min<size_t>(8, slash)) + ".." +
                                                                 row.id.substr(last);
      ImGui::PushID(row.record);
      if (ImGui::Selectable(shown.c_str(), sel, ImGuiSelectableFlags_SpanAllColumns)) select_record(s, row.record);
      ImGui::PopID();
      s.ui_map.note_last_item("row" + std::to_string(k), row.id);
      if (sel && t.scroll_to_selected && k == selected_pos) {
        ImGui::SetScrollHereY(0.5f);
        t.scroll_to_selected = false;
      }
      for (size_t c = 1; c < cols.size(); ++c) {
        ImGui::TableSetColumnIndex(static_cast<int>(c));
        switch (cols[c]) {
          case C::task: ImGui::TextUnformatted(model::task_name(row.task)); break;
          case C::relations: ImGui::TextUnformatted(row.relations_text.c_str()); break;
          case C::cls: ImGui::TextUnformatted(row.cls.c_str()); break;
          case C::distance:
            if (row.metrics.distance_from_ego) {
              std::snprintf(buf, sizeof buf, "%.1f", *row.metrics.distance_from_ego);
              ImGui::TextUnformatted(buf);
            }
            break;
          case C::error: error_cell(row); break;
          case C::error_b: error_cell(t.side_rows[1][size_t(t.view[k])]); break;
          case C::error_diff:
            if (const auto& d = t.differences[size_t(t.view[k])]) {  // green: B is closer
              std::snprintf(buf, sizeof buf, "%+.2f", *d);
              ImGui::PushStyleColor(ImGuiCol_Text, *d < 0   ? IM_COL32(0, 140, 70, 255)
                                                   : *d > 0 ? IM_COL32(200, 40, 0, 255)
                                                            : IM_COL32(60, 60, 60, 255));
              ImGui::TextUnformatted(buf);
              ImGui::PopStyleColor();
            }
            break;
          case C::hit_05: ImGui::TextUnformatted(hit_mark(row, 0)); break;
          case C::hit_1: ImGui::TextUnformatted(hit_mark(row, 1)); break;
          case C::hit_2: ImGui::TextUnformatted(hit_mark(row, 2)); break;
          case C::label: ImGui::TextUnformatted(model::label_status_name(row.label)); break;
          default: break;
        }
      }
    }
  }
  if (t.scroll_to_selected && selected_pos < 0) t.scroll_to_selected = false;
  ImGui::EndTable();
}

void draw_taxonomy(AppState& s) {
  const auto& c = s.triage.counts[0];
  ImGui::Text("Failure taxonomy over %d shown rows:", c.total);
  const model::LocFailure kinds[] = {model::LocFailure::proposal_miss, model::LocFailure::retrieval_miss,
                                     model::LocFailure::refinement_miss, model::LocFailure::no_prediction,
                                     model::LocFailure::none};
  const char* names[] = {"proposal miss", "retrieval miss", "refinement miss", "no p^", "ok"};
  const char* help[] = {
      "No proposal centre lies on the target (its box + 0.5 m): the seeds missed it. Click to filter.",
      "A proposal lies on the target, but alpha's argmax j* is another one. Click to filter.",
      "j* lies on the target, but beta's p^ lands more than 0.5 m from its centre. Click to filter.",
      "PRL ran but the answer holds no coordinate. Click to filter.",
      "p^ within 0.5 m of the target centre. Click to filter."};
  for (int k = 0; k < 5; ++k) {
    if (k) ImGui::SameLine();
    char label[64];
    std::snprintf(label, sizeof label, "%s %d##tax%d", names[k], c.count(kinds[k]), k);
    const bool active = s.triage.filter.failure && *s.triage.filter.failure == kinds[k];
    if (active) ImGui::PushStyleColor(ImGuiCol_Button, IM_COL32(230, 159, 0, 255));
    if (ImGui::SmallButton(label)) {
      s.triage.filter.failure = active ? std::nullopt : std::optional<model::LocFailure>(kinds[k]);
      s.triage.view_dirty = true;
    }
    s.ui_map.note_last_item("failure_chip" + std::to_string(k), names[k]);
    s.ui_map.tooltip_for_last_item(help[k]);
    if (active) ImGui::PopStyleColor();
  }
  char label[64];
  std::snprintf(label, sizeof label, "class miss %d##taxc", c.class_miss);
  const bool active = s.triage.filter.class_miss_only;
  if (active) ImGui::PushStyleColor(ImGuiCol_Button, IM_COL32(230, 159, 0, 255));
  if (ImGui::SmallButton(label)) {
    s.triage.filter.class_miss_only = !active;
    s.triage.view_dirty = true;
  }
  s.ui_map.note_last_item("failure_chip_class", "class miss");
  s.ui_map.tooltip_for_last_item("The answer's class word is not the target's class. Click to filter.");
  if (active) ImGui::PopStyleColor();
  for (int side = 1; side < kNumSides && s.live.compare; ++side) {
    const auto& b = s.triage.counts[side];
    std::string line = std::string(side_name(side)) + " on the same rows:";
    for (int k = 0; k < 5; ++k) line += std::string(k ? ", " : " ") + names[k] + " " + std::to_string(b.count(kinds[k]));
    line += ", class miss " + std::to_string(b.class_miss);
    ImGui::TextWrapped("%s", line.c_str());
  }
}

// Bars of `h` in a w x height box; a click on a bar sets `range` to its [lo, hi) (a second
// click clears it). `signed_bars`: the first and last bars are open ("< X", "> X").
void draw_bars(AppState& s, const model::ErrorHistogram& h, std::optional<std::pair<double, double>>& range,
               int& selected_bar, const char* id, float w, float height, bool signed_bars) {
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const float hh = height - 36;
  ImGui::InvisibleButton(id, {w, hh + 16});
  const bool clicked = ImGui::IsItemClicked();
  const ImVec2 m = ImGui::GetIO().MousePos;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, {p0.x + w, p0.y + hh}, IM_COL32(245, 245, 245, 255));
  int maxc = 1;
  for (int c : h.counts) maxc = std::max(maxc, c);
  const int nb = std::max(1, h.num_bins());
  const float bw = w / nb;
  for (int b = 0; b < h.num_bins(); ++b) {
    const float x0 = p0.x + b * bw + 1, x1 = p0.x + (b + 1) * bw - 1;
    const float y1 = p0.y + hh, y0 = y1 - (hh - 14) * h.counts[b] / maxc;
    const bool sel = b == selected_bar && range.has_value();
    const bool over = m.x >= x0 && m.x < x1 && m.y >= p0.y && m.y < p0.y + hh;
    dl->AddRectFilled({x0, y0}, {x1, y1}, sel ? IM_COL32(213, 94, 0, 255) : over ? IM_COL32(86, 180, 233, 255)
                                                                                 : IM_COL32(0, 114, 178, 255));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%d", h.counts[b]);
    dl->AddText({x0 + 2, y0 - 14}, IM_COL32(40, 40, 40, 255), buf);
    // The open bars always say where they start; signed bars label 0 and the ends only.
    const bool last = b == nb - 1, first_open = signed_bars && b == 0;
    const bool label = signed_bars ? (first_open || last || h.lo(b) == 0) : (b % 2 == 0 || nb <= 6 || last);
    if (label) {
      if (first_open) std::snprintf(buf, sizeof buf, "< %g", h.hi(b));
      else std::snprintf(buf, sizeof buf, last ? "> %g m" : "%g", h.lo(b));
      // Kept inside the box: the last label ends at its right edge, not in the next panel.
      const float tx = std::min(x0, p0.x + w - ImGui::CalcTextSize(buf).x);
      dl->AddText({std::max(p0.x, tx), y1 + 1}, IM_COL32(40, 40, 40, 255), buf);
    }
    if (clicked && over) {
      if (sel) {
        range.reset();
        selected_bar = -1;
      } else {
        range = std::make_pair(h.lo(b), h.hi(b));
        selected_bar = b;
      }
      s.triage.view_dirty = true;
    }
  }
}

void draw_histogram(AppState& s, float height) {
  auto& t = s.triage;
  if (!s.live.compare) {
    ImGui::Text("Error histogram (m), %d without an error; click a bar to filter", t.histogram.missing);
    draw_bars(s, t.histogram, t.filter.error_range, t.selected_bar, "hist", ImGui::GetContentRegionAvail().x, height,
              false);
    return;
  }
  // Comparing: A's errors on the left, B - A on the right (negative: B is closer).
  const float half = ImGui::GetContentRegionAvail().x * 0.5f - 4;
  ImGui::BeginGroup();
  ImGui::Text("Error A (m), %d without", t.histogram.missing);
  draw_bars(s, t.histogram, t.filter.error_range, t.selected_bar, "hist", half, height, false);
  ImGui::EndGroup();
  ImGui::SameLine();
  ImGui::BeginGroup();
  ImGui::Text("Error B - A (m), %d without both", t.difference.missing);
  draw_bars(s, t.difference, t.filter.difference_range, t.selected_difference_bar, "hist_diff", half, height, true);
  ImGui::EndGroup();
}

}  // namespace

void draw_triage_panel(AppState& s, const ScreenRect& r) {
  if (!begin_fixed_window("Triage", r)) {
    ImGui::End();
    return;
  }
  if (s.triage.dirty) refresh_triage(s);
  draw_filters(s);
  if (s.triage.view_dirty) apply_triage_filter(s);
  if (const std::string& mismatch = s.data.mismatch; !mismatch.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(200, 80, 0, 255));
    ImGui::TextWrapped("%s", mismatch.c_str());
    ImGui::PopStyleColor();
    s.ui_map.note_last_item("dataroot_banner", mismatch);
  }
  draw_readonly_banner(s);
  ImGui::Text("%zu of %zu records", s.triage.view.size(), s.triage.rows().size());
  if (s.triage.error_range_active()) {
    ImGui::SameLine();
    ImGui::TextColored({0.84f, 0.37f, 0.0f, 1.0f}, "error in [%.1f, %.1f) m", s.triage.filter.error_range->first,
                       s.triage.filter.error_range->second);
  }
  if (s.live.compare && s.triage.filter.difference_range) {
    ImGui::SameLine();
    ImGui::TextColored({0.84f, 0.37f, 0.0f, 1.0f}, "B - A in [%.1f, %.1f) m", s.triage.filter.difference_range->first,
                       s.triage.filter.difference_range->second);
  }
  const float bottom = 190;
  draw_table(s, std::max(120.0f, ImGui::GetContentRegionAvail().y - bottom));
  draw_taxonomy(s);
  draw_histogram(s, ImGui::GetContentRegionAvail().y);
  if (s.triage.view_dirty) apply_triage_filter(s);
  ImGui::End();
}

}  // namespace app
