#include "ui/heatmap_geometry.h"

#include <algorithm>
#include <cmath>

namespace ks::ui {

Rect fit_heatmap(const Rect& available, int rows, int cols) {
  if (rows <= 0 || cols <= 0 || available.width <= 0.0f || available.height <= 0.0f) {
    return Rect{available.x, available.y, 0.0f, 0.0f};
  }
  const float cell = std::min(available.width / static_cast<float>(cols),
                              available.height / static_cast<float>(rows));
  const float w = cell * static_cast<float>(cols), h = cell * static_cast<float>(rows);
  return Rect{available.x + 0.5f * (available.width - w), available.y, w, h};
}

std::optional<CellIndex> cell_at(const HeatmapGrid& grid, ScreenPoint p) {
  if (grid.rows <= 0 || grid.cols <= 0 || !grid.area.contains(p.x, p.y)) return std::nullopt;
  const int row = static_cast<int>((p.y - grid.area.y) / grid.cell_height());
  const int col = static_cast<int>((p.x - grid.area.x) / grid.cell_width());
  return CellIndex{std::clamp(row, 0, grid.rows - 1), std::clamp(col, 0, grid.cols - 1)};
}

Rect cell_rect(const HeatmapGrid& grid, CellIndex cell) {
  const float w = grid.cell_width(), h = grid.cell_height();
  return Rect{grid.area.x + static_cast<float>(cell.col) * w,
              grid.area.y + static_cast<float>(cell.row) * h, w, h};
}

namespace {

// Position of `frame` inside its cell as a fraction of the cell, in (0, 1).
float fraction_in_cell(const HeatmapAxis& axis, int cell, int frame) {
  const int first = axis.first_frame_of_cell(cell), last = axis.last_frame_of_cell(cell);
  return (static_cast<float>(frame - first) + 0.5f) / static_cast<float>(last - first + 1);
}

}  // namespace

ScreenPoint candidate_point(const HeatmapGrid& grid, const PairHeatmap& heatmap,
                            const HeatmapCandidate& c) {
  const float fy = fraction_in_cell(heatmap.axis_a, c.cell_a, c.frame_a);
  const float fx = fraction_in_cell(heatmap.axis_b, c.cell_b, c.frame_b);
  return ScreenPoint{grid.area.x + (static_cast<float>(c.cell_b) + fx) * grid.cell_width(),
                     grid.area.y + (static_cast<float>(c.cell_a) + fy) * grid.cell_height()};
}

int nearest_candidate(const HeatmapGrid& grid, const PairHeatmap& heatmap, ScreenPoint p,
                      float radius) {
  int best = -1;
  float best_d2 = radius * radius;
  for (size_t i = 0; i < heatmap.candidates.size(); ++i) {
    const HeatmapCandidate& c = heatmap.candidates[i];
    if (c.cell_a < 0 || c.cell_b < 0) continue;
    const ScreenPoint q = candidate_point(grid, heatmap, c);
    const float dx = q.x - p.x, dy = q.y - p.y, d2 = dx * dx + dy * dy;
    if (d2 <= best_d2 && (best < 0 || d2 < best_d2)) {
      best = static_cast<int>(i);
      best_d2 = d2;
    }
  }
  return best;
}

CellFrames cell_frames(const PairHeatmap& heatmap, CellIndex cell) {
  CellFrames f;
  f.a_first = heatmap.axis_a.first_frame_of_cell(cell.row);
  f.a_last = heatmap.axis_a.last_frame_of_cell(cell.row);
  f.a_sample = heatmap.axis_a.sample_frame(cell.row);
  f.b_first = heatmap.axis_b.first_frame_of_cell(cell.col);
  f.b_last = heatmap.axis_b.last_frame_of_cell(cell.col);
  f.b_sample = heatmap.axis_b.sample_frame(cell.col);
  return f;
}

std::array<float, 3> heatmap_colour(float value) {
  if (std::isnan(value)) return {0.35f, 0.35f, 0.35f};
  // Five stops of a viridis-like ramp.
  static constexpr float kStops[5][3] = {{0.267f, 0.005f, 0.329f},
                                         {0.230f, 0.322f, 0.546f},
                                         {0.128f, 0.567f, 0.551f},
                                         {0.369f, 0.789f, 0.383f},
                                         {0.993f, 0.906f, 0.144f}};
  const float t = std::clamp(value, 0.0f, 1.0f) * 4.0f;
  const int i = std::min(static_cast<int>(t), 3);
  const float u = t - static_cast<float>(i);
  std::array<float, 3> rgb;
  for (int k = 0; k < 3; ++k) rgb[k] = kStops[i][k] + u * (kStops[i + 1][k] - kStops[i][k]);
  return rgb;
}

int heatmap_level(float value, int levels) {
  if (std::isnan(value)) return -1;
  const float t = std::clamp(value, 0.0f, 1.0f);
  return std::min(static_cast<int>(t * static_cast<float>(levels)), levels - 1);
}

}  // namespace ks::ui
