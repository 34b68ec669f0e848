#pragma once
// The similarity map panel: pick two clips and see, for every moment of the first against every
// moment of the second, how alike the poses are (P) and how alike the style is (S), with the
// candidate transitions between them marked (kept in the current graph or filtered out).
// Hovering explains a cell or a transition; clicking a transition asks the program to preview
// it. The panel only shows and asks: the heatmap is computed elsewhere (core/analysis/
// pair_heatmap.h, run off the UI thread) and the program decides what a preview does.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/analysis/pair_heatmap.h"
#include "ui/panel_layout.h"
#include "ui/panel_settings.h"

namespace ks::ui {

/// Where the heatmap of the chosen clips is.
enum class HeatmapStatus {
  /// There is no analysed library yet.
  no_analysis,
  /// The map of the chosen clips is being computed.
  computing,
  /// `heatmap` is the map of the chosen clips.
  ready,
  /// The map could not be computed (see message).
  failed,
};

/// What the panel shows this frame.
struct HeatmapView {
  /// Names of the analysed clips, in library order (the pickers list them).
  std::span<const std::string> clip_names;
  /// Where the map is.
  HeatmapStatus status = HeatmapStatus::no_analysis;
  /// The map of the chosen clips when status is ready, else nullptr (or a stale map, not shown).
  const PairHeatmap* heatmap = nullptr;
  /// Per candidate of `heatmap`: 1 when the transition is kept in the current graph, 0 when
  /// the thresholds or the pruning left it out. Empty means unknown (all drawn as kept).
  std::span<const uint8_t> kept;
  /// Fraction computed while status is computing, in [0, 1].
  double progress = 0.0;
  /// Name of the graph the kept marks refer to, for the legend (e.g. "LMA Motion Graph").
  std::string_view graph_name;
  /// Why the map failed, when it did.
  std::string_view message;
  /// Textures holding heatmap_pixels() of the pose and style maps (ImGui texture ids), or
  /// null to draw the cells one by one (slow on big maps; for tests without a GL context).
  void* pose_texture = nullptr;
  /// See pose_texture.
  void* style_texture = nullptr;
};

/// The map's cells as RGBA pixels (rows of clip A from the top, the panel's colour scale),
/// for uploading into the textures of HeatmapView.
std::vector<uint32_t> heatmap_pixels(const std::vector<float>& values);

/// What the user asked for in the panel this frame.
struct HeatmapAction {
  /// The clip pickers changed settings.clip_a or settings.clip_b: compute the new map.
  bool clips_changed = false;
  /// The user clicked a transition marker: preview `candidate`.
  bool preview = false;
  /// Library index of the clip the previewed transition leaves (valid when preview).
  int32_t clip_a = -1;
  /// Library index of the clip the previewed transition goes to (valid when preview).
  int32_t clip_b = -1;
  /// The clicked transition (its row in the candidate table, frames and values; valid when
  /// preview).
  HeatmapCandidate candidate;
};

/// Draws the panel at `rect` (see place_next_panel). Returns what the user asked for.
HeatmapAction draw_heatmap_panel(HeatmapSettings& settings, const HeatmapView& view,
                                 const Rect& rect, bool relayout);

}  // namespace ks::ui
