#include "ui/heatmap_panel.h"

#include <algorithm>

#include <cfloat>
#include <cmath>
#include <string>
#include <vector>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/clip_search.h"
#include "ui/heatmap_geometry.h"
#include "ui/item_probe.h"
#include "ui/panel_placement.h"
#include "ui/widgets.h"

namespace ks::ui {
namespace {

const ImU32 kKeptFill = IM_COL32(255, 255, 255, 255);
const ImU32 kKeptOutline = IM_COL32(20, 20, 20, 255);
const ImU32 kFilteredRing = IM_COL32(255, 110, 70, 255);
const ImU32 kHoverRing = IM_COL32(255, 255, 255, 255);
constexpr float kMarkerRadius = 3.5f;
constexpr float kPickRadius = 7.0f;
// Colour steps: runs of equal steps along a row are drawn as one rectangle.
constexpr int kLevels = 64;

// Continues the line after the last item when `width` more pixels (after `spacing`) fit before
// the panel's right edge; else the next item starts a new line, so nothing runs past the edge
// (where another panel may cover it).
void same_line_if_fits(float width, float spacing) {
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  if (ImGui::GetItemRectMax().x + spacing + width <= right) ImGui::SameLine(0.0f, spacing);
}

ImU32 colour_u32(float value) {
  const std::array<float, 3> c = heatmap_colour(value);
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], 1.0f));
}

ImU32 level_u32(int level) {
  return colour_u32(level < 0 ? NAN : (static_cast<float>(level) + 0.5f) / kLevels);
}

const char* name_of(const HeatmapView& view, int clip) {
  if (clip < 0 || clip >= static_cast<int>(view.clip_names.size())) return "?";
  return view.clip_names[static_cast<size_t>(clip)].c_str();
}

// A clip dropdown with a search field at its top (`query` keeps what was typed).
bool clip_picker(const char* label, const char* hint, int& clip, const HeatmapView& view,
                 std::string& query) {
  bool changed = false;
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12.0f);
  if (ImGui::BeginCombo(label, name_of(view, clip), ImGuiComboFlags_HeightLarge)) {
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(-FLT_MIN);
    ImGui::InputTextWithHint("##search", "search clips", &query);
    note_item("heatmap.search");
    for (int i = 0; i < static_cast<int>(view.clip_names.size()); ++i) {
      if (!clip_name_matches(view.clip_names[static_cast<size_t>(i)], query)) continue;
      const bool selected = i == clip;
      if (ImGui::Selectable(view.clip_names[static_cast<size_t>(i)].c_str(), selected) &&
          i != clip) {
        clip = i;
        changed = true;
      }
      if (selected) ImGui::SetItemDefaultFocus();
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", hint);
  return changed;
}

void mode_toggle(HeatmapMode& mode) {
  int m = static_cast<int>(mode);
  ImGui::RadioButton("Pose", &m, static_cast<int>(HeatmapMode::posture));
  note_item("heatmap.Pose");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("How alike the body positions are (P).");
  ImGui::SameLine();
  ImGui::RadioButton("Style", &m, static_cast<int>(HeatmapMode::style));
  note_item("heatmap.Style");
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("How alike the way of moving is (S): body, effort, shape and space.");
  }
  ImGui::SameLine();
  ImGui::RadioButton("Both", &m, static_cast<int>(HeatmapMode::both));
  mode = static_cast<HeatmapMode>(m);
}

void legend(const HeatmapView& view) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  // The colour bar gives way to the words around it in a narrow panel (at 1000 × 600 it ran
  // past the panel's edge, under the Graph panel).
  const float words = ImGui::CalcTextSize("different").x + ImGui::CalcTextSize("alike").x +
                      2.0f * ImGui::GetStyle().ItemSpacing.x;
  const float w = std::clamp(ImGui::GetContentRegionAvail().x - words, ImGui::GetFontSize() * 2.0f,
                             ImGui::GetFontSize() * 10.0f);
  const float h = ImGui::GetTextLineHeight();
  ImGui::TextUnformatted("different");
  ImGui::SameLine();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  constexpr int kSteps = 32;
  for (int i = 0; i < kSteps; ++i) {
    const float x0 = p.x + w * static_cast<float>(i) / kSteps;
    const float x1 = p.x + w * static_cast<float>(i + 1) / kSteps;
    draw->AddRectFilled(ImVec2(x0, p.y), ImVec2(x1, p.y + h),
                        colour_u32((static_cast<float>(i) + 0.5f) / kSteps));
  }
  ImGui::Dummy(ImVec2(w, h));
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("0 = nothing alike, 1 = the same. Grey: not a transition.");
  }
  ImGui::SameLine();
  ImGui::TextUnformatted("alike");
  // The markers' key, each of its two parts on the next line when the panel is too narrow for
  // it (at 1000 × 600 "left out" ran past the panel's edge, under the Graph panel).
  const std::string kept_text =
      view.graph_name.empty() ? std::string("kept") : "kept in the " + std::string(view.graph_name);
  const float marker = 2.0f * kMarkerRadius + 2.0f + ImGui::GetStyle().ItemSpacing.x;
  same_line_if_fits(marker + ImGui::CalcTextSize(kept_text.c_str()).x, ImGui::GetFontSize() * 1.5f);
  ImVec2 m = ImGui::GetCursorScreenPos();
  draw->AddCircleFilled(ImVec2(m.x + kMarkerRadius + 1.0f, m.y + 0.5f * h), kMarkerRadius,
                        kKeptFill);
  draw->AddCircle(ImVec2(m.x + kMarkerRadius + 1.0f, m.y + 0.5f * h), kMarkerRadius + 0.5f,
                  kKeptOutline);
  ImGui::Dummy(ImVec2(2.0f * kMarkerRadius + 2.0f, h));
  ImGui::SameLine();
  ImGui::TextUnformatted(kept_text.c_str());
  same_line_if_fits(marker + ImGui::CalcTextSize("left out").x, ImGui::GetFontSize());
  m = ImGui::GetCursorScreenPos();
  draw->AddCircle(ImVec2(m.x + kMarkerRadius + 1.0f, m.y + 0.5f * h), kMarkerRadius, kFilteredRing,
                  0, 1.5f);
  ImGui::Dummy(ImVec2(2.0f * kMarkerRadius + 2.0f, h));
  ImGui::SameLine();
  ImGui::TextUnformatted("left out");
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "Transitions the thresholds or the pruning left out of the graph. Lower the "
        "thresholds to bring them back.");
  }
}

// The cells, one rectangle per run of equal colour steps along each row.
void draw_cells(ImDrawList* draw, const HeatmapGrid& grid, const std::vector<float>& values) {
  const float ch = grid.cell_height(), cw = grid.cell_width();
  for (int r = 0; r < grid.rows; ++r) {
    const float y0 = grid.area.y + static_cast<float>(r) * ch;
    int run_start = 0;
    int run_level = heatmap_level(values[static_cast<size_t>(r) * grid.cols], kLevels);
    for (int c = 1; c <= grid.cols; ++c) {
      const int level = c < grid.cols
                            ? heatmap_level(values[static_cast<size_t>(r) * grid.cols + c], kLevels)
                            : -2;
      if (level == run_level) continue;
      draw->AddRectFilled(ImVec2(grid.area.x + static_cast<float>(run_start) * cw, y0),
                          ImVec2(grid.area.x + static_cast<float>(c) * cw, y0 + ch),
                          level_u32(run_level));
      run_start = c;
      run_level = level;
    }
  }
}

bool is_kept(const HeatmapView& view, size_t i) {
  return view.kept.empty() || (i < view.kept.size() && view.kept[i] != 0);
}

void value_line(const char* what, float v) {
  if (std::isnan(v)) {
    ImGui::Text("%s: not computed", what);
  } else {
    ImGui::Text("%s: %.2f", what, v);
  }
}

void style_lines(const std::array<float, kStyleComponentCount>& s, float similarity) {
  value_line("Style match S", similarity);
  ImGui::Indent();
  value_line("Body (which parts move)", s[0]);
  value_line("Effort (dynamics, energy)", s[1]);
  value_line("Shape (how the body forms itself)", s[2]);
  value_line("Space (how it uses the room)", s[3]);
  ImGui::Unindent();
}

void candidate_tooltip(const HeatmapView& view, const PairHeatmap& h, size_t i) {
  const HeatmapCandidate& c = h.candidates[i];
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 26.0f);
  ImGui::Text("Transition: %s frame %d -> %s frame %d", name_of(view, h.clip_a), c.frame_a,
              name_of(view, h.clip_b), c.frame_b);
  ImGui::TextDisabled("The dance leaves %s at frame %d and carries on with %s from frame %d.",
                      name_of(view, h.clip_a), c.frame_a, name_of(view, h.clip_b), c.frame_b + 1);
  value_line("Pose match P", c.posture);
  style_lines(c.s, c.similarity);
  if (is_kept(view, i)) {
    ImGui::TextUnformatted("Kept in the current graph.");
  } else {
    ImGui::TextColored(kErrorColour,
                       "Left out of the current graph (below a threshold, or no way on from it).");
  }
  ImGui::TextUnformatted("Click to preview this transition.");
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
}

void cell_tooltip(const HeatmapView& view, const PairHeatmap& h, CellIndex cell) {
  const CellFrames f = cell_frames(h, cell);
  const size_t k = h.index(cell.row, cell.col);
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 26.0f);
  if (f.a_first == f.a_last && f.b_first == f.b_last) {
    ImGui::Text("%s frame %d against %s frame %d", name_of(view, h.clip_a), f.a_sample,
                name_of(view, h.clip_b), f.b_sample);
  } else {
    ImGui::Text("%s frames %d-%d against %s frames %d-%d", name_of(view, h.clip_a), f.a_first,
                f.a_last, name_of(view, h.clip_b), f.b_first, f.b_last);
    ImGui::TextDisabled("Values of frame %d -> %d, the middle of this square.", f.a_sample,
                        f.b_sample);
  }
  if (std::isnan(h.posture[k])) {
    ImGui::TextUnformatted(
        "Too close in time within the same clip to be a transition (less than 35 frames).");
  } else {
    value_line("Pose match P", h.posture[k]);
    if (h.has_style) {
      style_lines({h.style[0][k], h.style[1][k], h.style[2][k], h.style[3][k]}, h.similarity[k]);
    }
  }
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
}

// One map: cells, markers, hover and click. Returns the clicked candidate, or -1.
int draw_map(const char* id, const char* title, const HeatmapView& view, const PairHeatmap& h,
             const std::vector<float>& values, void* texture, const Rect& available) {
  ImGui::TextUnformatted(title);
  const Rect area =
      fit_heatmap(Rect{available.x, available.y + ImGui::GetTextLineHeightWithSpacing(),
                       available.width, available.height - ImGui::GetTextLineHeightWithSpacing()},
                  h.rows(), h.cols());
  if (area.width < 4.0f || area.height < 4.0f || values.empty()) return -1;
  ImGui::SetCursorScreenPos(ImVec2(area.x, area.y));
  ImGui::InvisibleButton(id, ImVec2(area.width, area.height));
  const bool hovered = ImGui::IsItemHovered();
  const bool clicked = ImGui::IsItemClicked(ImGuiMouseButton_Left);
  const HeatmapGrid grid{area, h.rows(), h.cols()};
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->PushClipRect(ImVec2(area.x, area.y), ImVec2(area.x + area.width, area.y + area.height),
                     true);
  if (texture != nullptr) {
    draw->AddImage(texture, ImVec2(area.x, area.y),
                   ImVec2(area.x + area.width, area.y + area.height));
  } else {
    draw_cells(draw, grid, values);
  }
  // Filtered-out transitions first, so kept ones are drawn on top.
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t i = 0; i < h.candidates.size(); ++i) {
      const bool kept = is_kept(view, i);
      if (kept != (pass == 1)) continue;
      const ScreenPoint p = candidate_point(grid, h, h.candidates[i]);
      if (kept) {
        draw->AddCircleFilled(ImVec2(p.x, p.y), kMarkerRadius, kKeptFill);
        draw->AddCircle(ImVec2(p.x, p.y), kMarkerRadius + 0.5f, kKeptOutline);
      } else {
        draw->AddCircle(ImVec2(p.x, p.y), kMarkerRadius, kFilteredRing, 0, 1.5f);
      }
    }
  }
  draw->PopClipRect();
  int picked = -1;
  if (hovered) {
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const ScreenPoint m{mouse.x, mouse.y};
    const int near = nearest_candidate(grid, h, m, kPickRadius);
    if (near >= 0) {
      const ScreenPoint p = candidate_point(grid, h, h.candidates[static_cast<size_t>(near)]);
      draw->AddCircle(ImVec2(p.x, p.y), kMarkerRadius + 3.0f, kHoverRing, 0, 1.5f);
      candidate_tooltip(view, h, static_cast<size_t>(near));
      if (clicked) picked = near;
    } else if (const std::optional<CellIndex> cell = cell_at(grid, m)) {
      cell_tooltip(view, h, *cell);
    }
  }
  return picked;
}

void maps(const HeatmapSettings& settings, const HeatmapView& view, const PairHeatmap& h,
          HeatmapAction& action) {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const bool both = settings.mode == HeatmapMode::both && h.has_style;
  const float gap = ImGui::GetFontSize();
  const float w = both ? 0.5f * (avail.x - gap) : avail.x;
  int picked = -1;
  const bool style_only = settings.mode == HeatmapMode::style && h.has_style;
  if (!style_only) {
    ImGui::SetCursorScreenPos(origin);
    picked = draw_map("##pose", "Pose match P", view, h, h.posture, view.pose_texture,
                      Rect{origin.x, origin.y, w, avail.y});
  }
  if (both || style_only) {
    const float x = both ? origin.x + w + gap : origin.x;
    ImGui::SetCursorScreenPos(ImVec2(x, origin.y));
    const int p = draw_map("##style", "Style match S", view, h, h.similarity, view.style_texture,
                           Rect{x, origin.y, w, avail.y});
    if (p >= 0) picked = p;
  }
  if (picked >= 0) {
    action.preview = true;
    action.clip_a = h.clip_a;
    action.clip_b = h.clip_b;
    action.candidate = h.candidates[static_cast<size_t>(picked)];
  }
}

}  // namespace

std::vector<uint32_t> heatmap_pixels(const std::vector<float>& values) {
  std::vector<uint32_t> pixels(values.size());
  for (size_t k = 0; k < values.size(); ++k) {
    // ImU32 packs R in its low byte: in memory that is R, G, B, A on a little-endian machine.
    pixels[k] = level_u32(heatmap_level(values[k], kLevels));
  }
  return pixels;
}

HeatmapAction draw_heatmap_panel(HeatmapSettings& settings, const HeatmapView& view,
                                 const Rect& rect, bool relayout) {
  place_next_panel(rect, relayout);
  HeatmapAction action;
  ImGui::SetNextWindowCollapsed(settings.folded_at_start, ImGuiCond_FirstUseEver);
  const bool unfolded = ImGui::Begin("Similarity map");
  // The fold arrow at the left of the title bar (FramePadding in, a font size wide).
  const ImVec2 at = ImGui::GetWindowPos(), pad = ImGui::GetStyle().FramePadding;
  note_point("heatmap.fold", at.x + pad.x + 0.5f * ImGui::GetFontSize(),
             at.y + pad.y + 0.5f * ImGui::GetFontSize());
  if (unfolded) {
    if (view.status == HeatmapStatus::no_analysis || view.clip_names.empty()) {
      ImGui::TextWrapped(
          "Analyse the library to compare two clips moment by moment and see where the dance "
          "can cut from one to the other.");
      ImGui::End();
      return action;
    }
    // What was typed into each dropdown's search field, for this program run.
    static std::string from_query, to_query;
    action.clips_changed |=
        clip_picker("from", "The clip the dance leaves (down the side of the map).",
                    settings.clip_a, view, from_query);
    same_line_if_fits(ImGui::GetFontSize() * 13.5f, ImGui::GetStyle().ItemSpacing.x);
    action.clips_changed |=
        clip_picker("to", "The clip the dance goes to (along the top of the map).", settings.clip_b,
                    view, to_query);
    same_line_if_fits(ImGui::CalcTextSize("Pose Style Both").x + ImGui::GetFontSize() * 6.0f,
                      ImGui::GetFontSize() * 1.5f);
    mode_toggle(settings.mode);
    note_item("heatmap.Both");
    ImGui::BeginGroup();
    legend(view);
    ImGui::EndGroup();
    note_item("heatmap.legend");
    const PairHeatmap* h = view.heatmap;
    if (view.status == HeatmapStatus::computing) {
      ImGui::ProgressBar(static_cast<float>(view.progress), ImVec2(-FLT_MIN, 0.0f),
                         "Comparing every moment of the two clips...");
    } else if (view.status == HeatmapStatus::failed) {
      ImGui::TextColored(kErrorColour, "Could not compare these clips: %.*s",
                         static_cast<int>(view.message.size()), view.message.data());
    } else if (h != nullptr && !h->cancelled) {
      // Wrapped, so that long clip names never run past the panel's edge.
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
      ImGui::TextWrapped("%s down, %s across; %d transitions between them.",
                         name_of(view, h->clip_a), name_of(view, h->clip_b),
                         static_cast<int>(h->candidates.size()));
      note_item("heatmap.caption");
      ImGui::PopStyleColor();
      if (!h->has_style && settings.mode != HeatmapMode::posture) {
        ImGui::TextDisabled("No style analysis for this library: showing the pose match.");
      }
      maps(settings, view, *h, action);
    }
  }
  ImGui::End();
  return action;
}

}  // namespace ks::ui
