#pragma once
// Pure geometry of the heatmap panel, testable without a window: where a heatmap sits in the
// panel, which cell and which clip frames lie under the mouse, where a candidate's marker is
// drawn and which marker the mouse is on, and the colour scale.
//
// Orientation: clip A runs down (rows, first frame at the top), clip B runs right (columns).

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "core/analysis/pair_heatmap.h"
#include "ui/panel_layout.h"

namespace ks::ui {

/// A heatmap of rows × cols cells drawn into a screen rectangle.
struct HeatmapGrid {
  /// Screen rectangle of the whole map, pixels.
  Rect area;
  /// Cells down (clip A).
  int rows = 0;
  /// Cells across (clip B).
  int cols = 0;

  /// Height of one cell, pixels (0 for an empty grid).
  float cell_height() const { return rows > 0 ? area.height / static_cast<float>(rows) : 0.0f; }
  /// Width of one cell, pixels (0 for an empty grid).
  float cell_width() const { return cols > 0 ? area.width / static_cast<float>(cols) : 0.0f; }
};

/// One cell of a grid.
struct CellIndex {
  /// Row (clip A's cell).
  int row = 0;
  /// Column (clip B's cell).
  int col = 0;
};

/// A point on screen, pixels.
struct ScreenPoint {
  /// Horizontal position.
  float x = 0.0f;
  /// Vertical position.
  float y = 0.0f;
};

/// The largest rectangle inside `available` with the aspect of rows × cols square cells,
/// centred horizontally and placed at the top. Empty (zero size) for an empty grid.
Rect fit_heatmap(const Rect& available, int rows, int cols);

/// The cell under screen point `p`, or nothing when `p` is outside the map.
std::optional<CellIndex> cell_at(const HeatmapGrid& grid, ScreenPoint p);

/// Screen rectangle of a cell.
Rect cell_rect(const HeatmapGrid& grid, CellIndex cell);

/// Where the marker of a candidate transition is drawn: inside its cell, at the exact position
/// of its frames (so candidates sharing a coarse cell do not hide each other).
ScreenPoint candidate_point(const HeatmapGrid& grid, const PairHeatmap& heatmap,
                            const HeatmapCandidate& candidate);

/// Index in heatmap.candidates of the marker nearest to `p` within `radius` pixels, or −1. Ties
/// go to the earlier candidate.
int nearest_candidate(const HeatmapGrid& grid, const PairHeatmap& heatmap, ScreenPoint p,
                      float radius);

/// The clip frames a cell stands for.
struct CellFrames {
  /// First and last anchor frame of clip A in the cell.
  int a_first = 0, a_last = 0;
  /// First and last anchor frame of clip B in the cell.
  int b_first = 0, b_last = 0;
  /// The frames of the window pair whose values the cell shows.
  int a_sample = 0, b_sample = 0;
};

/// The frames of cell `cell` of `heatmap`.
CellFrames cell_frames(const PairHeatmap& heatmap, CellIndex cell);

/// Colour of a value in [0, 1] on the heatmap's scale (dark blue → teal → yellow, a
/// perceptually ordered ramp), as RGB in [0, 1]; values outside are clamped, NaN is grey.
std::array<float, 3> heatmap_colour(float value);

/// The colour scale quantised to `levels` steps: the step of `value` in [0, levels − 1], or −1
/// for NaN. Runs of cells with the same step are drawn as one rectangle.
int heatmap_level(float value, int levels);

}  // namespace ks::ui
