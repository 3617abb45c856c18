// The BEV canvas: viz::GlRenderer draws the panel inside the ImGui frame (a draw callback);
// ImGui draws the interactive overlay on top: hover readout, measuring tool, colour bar.
// Left drag / right drag pans, the wheel zooms about the cursor; two canvases in the
// comparison view share one centre and scale, so they pan and zoom together.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/studio/annotation_bridge.h"
#include "app/studio/bev_panel.h"
#include "app/studio/panels.h"
#include "app/studio/studio_actions.h"
#include "model/qa/geometry.h"
#include "viz/bev_layers.h"
#include "viz/colormap.h"
#include "viz/gl_renderer.h"

namespace app {

namespace {

ImU32 col(viz::Rgba c) { return IM_COL32(c.r, c.g, c.b, c.a); }

void render_callback(const ImDrawList*, const ImDrawCmd* cmd) {
  auto* c = static_cast<CanvasRender*>(cmd->UserCallbackData);
  if (c->renderer) c->renderer->draw_panel(c->panel, c->rect, c->fb_w, c->fb_h);
}

viz::ScalarRange point_range_for(const AppState& s) {
  if (s.layers.shared_scale) return shared_range(s.layers.colour);
  return s.layers.colour == viz::PointColoring::intensity ? s.data.intensity_range : s.data.height_range;
}

viz::ScalarRange score_range_for(const AppState& s, const model::Trace* t) {
  if (s.layers.shared_scale) {
    // Shared: one range over every trace of the open files (and the live answer).
    viz::ScalarRange r = s.sides[0].traces.a_range;
    for (int side = 1; side < kNumSides; ++side) {
      if (s.sides[side].traces.empty()) continue;
      r.lo = std::min(r.lo, s.sides[side].traces.a_range.lo);
      r.hi = std::max(r.hi, s.sides[side].traces.a_range.hi);
    }
    if (t && !t->token_a.empty()) {
      const viz::ScalarRange own = viz::token_score_range(*t);
      r.lo = std::min(r.lo, own.lo);
      r.hi = std::max(r.hi, own.hi);
    }
    return r;
  }
  return t ? viz::token_score_range(*t) : viz::ScalarRange{0, 1};
}

void draw_colorbar(ImDrawList* dl, const ScreenRect& r, const viz::Colorbar& bar, const std::string& label_text) {
  const char* label = label_text.c_str();
  const viz::ScalarRange range{bar.scale.lo, bar.scale.hi};
  // As wide as the label needs, so it is never cut.
  const float w = std::max(160.0f, ImGui::CalcTextSize(label).x), h = 10, x0 = r.x + r.w - w - 12;
  // The figure's scale bar sits at the bottom-left, over at most ~45 % of the width: a narrow
  // canvas puts the colour bar above it instead of on it.
  const float y0 = r.y + r.h - (x0 - 6 < r.x + r.w * 0.45f + 24 ? 78 : 34);
  dl->AddRectFilled({x0 - 6, y0 - 20}, {x0 + w + 6, y0 + h + 16}, IM_COL32(255, 255, 255, 225), 4.0f);
  const int steps = 32;
  for (int i = 0; i < steps; ++i) {
    const viz::Rgba c = viz::colormap_color(bar.scale.cmap, (i + 0.5f) / steps);
    dl->AddRectFilled({x0 + w * i / steps, y0}, {x0 + w * (i + 1) / steps + 0.5f, y0 + h}, col(c));
  }
  char buf[64];
  dl->AddText({x0, y0 - 17}, IM_COL32(30, 30, 30, 255), label);
  std::snprintf(buf, sizeof buf, "%.2f", range.lo);
  dl->AddText({x0, y0 + h + 1}, IM_COL32(30, 30, 30, 255), buf);
  std::snprintf(buf, sizeof buf, "%.2f", range.hi);
  dl->AddText({x0 + w - ImGui::CalcTextSize(buf).x, y0 + h + 1}, IM_COL32(30, 30, 30, 255), buf);
}

void draw_readout(ImDrawList* dl, const ScreenRect& r, const std::vector<std::string>& lines) {
  if (lines.empty()) return;
  float w = 0;
  for (const auto& l : lines) w = std::max(w, ImGui::CalcTextSize(l.c_str()).x);
  const float lh = ImGui::GetTextLineHeight();
  const float x0 = r.x + 8, y0 = r.y + 8;
  dl->AddRectFilled({x0 - 4, y0 - 3}, {x0 + w + 6, y0 + lh * lines.size() + 4}, IM_COL32(255, 255, 255, 230), 4.0f);
  for (size_t i = 0; i < lines.size(); ++i) dl->AddText({x0, y0 + lh * i}, IM_COL32(20, 20, 20, 255), lines[i].c_str());
}

std::string measure_text(const MeasureState& m) {
  const double dx = m.b[0] - m.a[0], dy = m.b[1] - m.a[1], d = model::bev_dist(m.a[0], m.a[1], m.b[0], m.b[1]);
  model::QaRelation rel{};
  const bool has = model::relation_of(dx, dy, &rel);
  char buf[200];
  std::snprintf(buf, sizeof buf, "d = %.2f m  dx = %+.2f  dy = %+.2f  B is %s A%s", d, dx, dy,
                has ? model::relation_text(rel) : "diagonal to (no relation)",
                has && d >= model::kQaPairMin && d <= model::kQaPairMax ? "  (3..20 m: a valid pair distance)" : "");
  return buf;
}

void handle_click(AppState& s, double wx, double wy) {
  if (s.tool == Tool::measure) {
    if (s.measure.clicks != 1) {
      s.measure.a = {wx, wy};
      s.measure.clicks = 1;
    } else {
      s.measure.b = {wx, wy};
      s.measure.clicks = 2;
      s.status = "measure: " + measure_text(s.measure);
    }
    return;
  }
  if (s.tool == Tool::pick_target && s.labels && s.selected >= 0) {
    const model::Box* b = box_at(s.data.scene, wx, wy);
    if (!b) {
      s.status = "pick target: no box under the cursor";
      return;
    }
    std::string err;
    if (s.labels->set_target(s.selected, *b, &err)) {  // snaps to the box centre
      s.status = "target set to " + std::string(model::class_name(b->cls)) + " " + b->token + " (journaled)";
      s.annotate.message = s.status;
      s.triage.dirty = true;
      s.annotate.loaded_for.clear();
      s.tool = Tool::inspect;
    } else {
      s.status = "target not changed: " + err;
      s.annotate.message = s.status;
    }
  }
}

void draw_one_canvas(AppState& s, int side, const ScreenRect& full) {
  ImGuiIO& io = ImGui::GetIO();
  CanvasRender& c = s.canvas[side];
  const ImVec2 fb_scale = io.DisplayFramebufferScale;

  // The panel's content does not depend on the view: rebuild it only when its inputs change.
  const model::Trace* trace = side_trace(s, side);
  BevInputs in;
  in.scene = &s.data.scene;
  in.record = selected_record(s);
  in.trace = trace;
  in.point_range = point_range_for(s);
  in.score_range = score_range_for(s, trace);
  const uint64_t key = bev_panel_key(in, s.layers);
  if (!c.built || key != c.key) {
    c.panel = build_bev_panel(in, s.layers);
    c.key = key;
    c.built = true;
  }
  // The plot area viz draws into (its layout may keep a margin); the view maps onto exactly
  // that rectangle, so hover, picking and measuring read the metres drawn under the cursor.
  ScreenRect r = full;
  c.rect = {full.x * fb_scale.x, full.y * fb_scale.y, full.w * fb_scale.x, full.h * fb_scale.y};
  if (s.renderer) {
    const viz::PanelLayout L = s.renderer->layout_panel_in(c.panel, c.rect);
    r = {L.plot.x / fb_scale.x, L.plot.y / fb_scale.y, L.plot.w / fb_scale.x, L.plot.h / fb_scale.y};
  }
  if (side == 0) {
    s.view.rect = r;
    if (s.fit_requested) {
      fit_view(s);
      s.fit_requested = false;
    }
  }
  ImGui::SetCursorScreenPos({r.x, r.y});
  ImGui::PushID(side);
  ImGui::InvisibleButton("bev", {std::max(1.f, r.w), std::max(1.f, r.h)},
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const bool hovered = ImGui::IsItemHovered();
  const bool active = ImGui::IsItemActive();
  ImGui::PopID();
  const ImVec2 m = io.MousePos;
  // The shared view is defined on canvas 0's rectangle; canvas 1 maps the cursor onto it.
  const float mx = m.x - r.x + s.view.rect.x, my = m.y - r.y + s.view.rect.y;
  if (hovered && io.MouseWheel != 0) zoom_at(s.view, mx, my, std::pow(1.15, io.MouseWheel));
  const bool drag_left = ImGui::IsMouseDragging(ImGuiMouseButton_Left, 3.0f) && s.tool == Tool::inspect;
  const bool drag_other = ImGui::IsMouseDragging(ImGuiMouseButton_Right, 1.0f) ||
                          ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 1.0f);
  if (active && (drag_left || drag_other)) s.view.pan_pixels(io.MouseDelta.x, io.MouseDelta.y);
  c.view = s.view;
  c.view.rect = r;
  if (hovered && ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] < 16.0f) {
    const auto w = c.view.to_world(m.x, m.y);
    handle_click(s, w[0], w[1]);
  }
  set_panel_view(c.panel, c.view);
  if (side == 0 && !s.args.ui_map.empty()) {
    // Box centres on screen, for scripted clicks ("pick a box").
    for (size_t k = 0; k < s.data.scene.boxes.size(); ++k) {
      const auto& b = s.data.scene.boxes[k];
      const auto p = c.view.to_screen(b.x, b.y);
      if (r.contains(p[0], p[1])) s.ui_map.note("box" + std::to_string(k), {p[0] - 1, p[1] - 1, 2, 2}, b.token);
    }
  }
  c.renderer = s.renderer;
  c.fb_w = static_cast<int>(io.DisplaySize.x * fb_scale.x);
  c.fb_h = static_cast<int>(io.DisplaySize.y * fb_scale.y);

  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect({full.x, full.y}, {full.x + full.w, full.y + full.h}, true);
  if (!s.renderer)
    dl->AddRectFilled({full.x, full.y}, {full.x + full.w, full.y + full.h}, IM_COL32(250, 250, 250, 255));
  if (s.renderer) {
    dl->AddCallback(render_callback, &c);
    dl->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
  }

  // Overlay: measurement, hover readout, colour bar, side label.
  if (s.measure.clicks >= 1) {
    const auto a = c.view.to_screen(s.measure.a[0], s.measure.a[1]);
    dl->AddCircleFilled({a[0], a[1]}, 4.0f, IM_COL32(200, 0, 120, 255));
    const auto b = s.measure.clicks == 2 ? c.view.to_screen(s.measure.b[0], s.measure.b[1])
                                         : std::array<float, 2>{m.x, m.y};
    if (s.measure.clicks == 2 || hovered) {
      dl->AddLine({a[0], a[1]}, {b[0], b[1]}, IM_COL32(200, 0, 120, 255), 2.0f);
      dl->AddCircleFilled({b[0], b[1]}, 4.0f, IM_COL32(200, 0, 120, 255));
    }
  }
  std::vector<std::string> lines;
  if (s.live.compare) {
    const Side& sd = s.sides[side];
    const std::string label = sd.worker ? sd.worker->description() : sd.traces.path;
    lines.push_back(std::string(side_name(side)) + ": " + (label.empty() ? "(nothing open)" : label));
  }
  if (!s.data.scene_error.empty()) lines.push_back(s.data.scene_error);
  if (hovered) {
    const auto w = c.view.to_world(m.x, m.y);
    s.hover = hover_at(s, side, w[0], w[1], c.view.scale);
    char buf[96];
    std::snprintf(buf, sizeof buf, "x = %.2f  y = %.2f m", w[0], w[1]);
    lines.push_back(buf);
    for (const std::string* t : {&s.hover.box_text, &s.hover.token_text, &s.hover.beta_text, &s.hover.proposal_text})
      if (!t->empty()) lines.push_back(*t);
  }
  if (s.measure.clicks == 2) lines.push_back(measure_text(s.measure));
  if (s.tool != Tool::inspect)
    lines.push_back(s.tool == Tool::measure ? "measure: click two points (M to leave)"
                                            : "pick target: click a box (Esc to cancel)");
  draw_readout(dl, r, lines);
  if (const auto bar = bev_panel_colorbar(in, s.layers)) {
    const bool fixed = s.layers.shared_scale && s.layers.colour != viz::PointColoring::beta;
    draw_colorbar(dl, r, *bar, bar->label + (fixed ? "  [shared]" : "  [per sample]"));
  }
  dl->PopClipRect();
}

}  // namespace

void draw_canvas_panel(AppState& s, const ScreenRect& r) {
  if (!begin_fixed_window("##canvas", r, false)) {
    ImGui::End();
    return;
  }
  s.canvas_draw_list = ImGui::GetWindowDrawList();
  if (s.live.compare) {
    const float half = std::floor(r.w * 0.5f);
    draw_one_canvas(s, 0, {r.x, r.y, half - 2, r.h});
    draw_one_canvas(s, 1, {r.x + half + 2, r.y, r.w - half - 2, r.h});
    ImGui::GetWindowDrawList()->AddRectFilled({r.x + half - 2, r.y}, {r.x + half + 2, r.y + r.h},
                                              IM_COL32(60, 60, 60, 255));
  } else {
    draw_one_canvas(s, 0, r);
  }
  ImGui::End();
}

}  // namespace app
