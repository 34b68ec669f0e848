#pragma once
// The similarity heatmap of two clips: posture correlation P (LMA_SPEC §9.3) and the four style
// similarities s_c with their weighted mean S (LMA_SPEC §8) over a grid of at most G×G cells
// of window pairs, plus the candidate transitions between the two clips placed on that grid.
//
// Sections: binning anchors into cells, the input, the heatmap, computing it, live updates
// (weights, graph).
//
// Cells: the valid anchors of each clip (17 … N − 18) are cut into runs of `stride`
// consecutive anchors, stride = ⌈anchors / G⌉; cell r of a clip covers anchors
// first + r·stride … first + (r + 1)·stride − 1 (the last cell may be shorter). A cell's values
// are those of its sample pair, the middle anchor of each run, so a heatmap of two long clips
// costs G² window pairs whatever their length (it is a sampled picture, not a bin maximum; the
// candidates carry their own exact values). For P, every sample pair is the Kovar closed form
// in double precision on xz-centred window clouds: the three window sums are dot products of
// packed windows, so a block of cell rows is three matrix products (Eigen GEMM, one thread per
// block). Blocks of rows are independent pool items, so nothing depends on the thread count.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/analysis/candidates.h"
#include "core/analysis/style_options.h"
#include "core/base/result.h"
#include "core/jobs/progress.h"
#include "core/jobs/thread_pool.h"

namespace ks {

struct CanonicalMotion;
struct StyleVectors;

/// Default largest number of cells along each side of a heatmap.
inline constexpr int kHeatmapDefaultCells = 256;

/// How the valid anchors of one clip are binned into heatmap cells.
struct HeatmapAxis {
  /// Anchor frame of the first valid window (17 at 30 fps).
  int first_frame = 0;
  /// Number of valid anchors of the clip.
  int anchor_count = 0;
  /// Consecutive anchors per cell (at least 1).
  int stride = 1;
  /// Number of cells: ⌈anchor_count / stride⌉.
  int cells = 0;

  /// The cell holding anchor frame `frame`, or −1 when the frame has no valid window.
  int cell_of_frame(int frame) const;
  /// First anchor frame of cell `cell`.
  int first_frame_of_cell(int cell) const { return first_frame + cell * stride; }
  /// Last anchor frame of cell `cell` (the last cell may hold fewer than `stride` anchors).
  int last_frame_of_cell(int cell) const;
  /// The anchor frame whose window pair the cell's values come from (the run's middle anchor).
  int sample_frame(int cell) const;
};

/// Bins the valid anchors of a clip of `frame_count` frames into at most `max_cells` cells
/// (stride ⌈anchors / max_cells⌉). A clip without a full window gets zero cells.
HeatmapAxis make_heatmap_axis(int frame_count, int max_cells);

/// One candidate transition between the two clips, as the heatmap shows it.
struct HeatmapCandidate {
  /// Row of the candidate table it came from.
  int32_t row = 0;
  /// Anchor frame in clip A (the frame the transition leaves).
  int32_t frame_a = 0;
  /// Anchor frame in clip B (the frame whose window matches; the dance goes on at frame_b + 1).
  int32_t frame_b = 0;
  /// Cell of frame_a along A (set by compute_pair_heatmap; −1 before).
  int cell_a = -1;
  /// Cell of frame_b along B (set by compute_pair_heatmap; −1 before).
  int cell_b = -1;
  /// Posture correlation P of the candidate (from the table).
  float posture = 0.0f;
  /// BODY, EFFORT, SHAPE, SPACE similarities of the candidate (from the table; NaN without the
  /// style stage).
  std::array<float, kStyleComponentCount> s = {0.0f, 0.0f, 0.0f, 0.0f};
  /// S of the candidate with the heatmap's weights (NaN without style).
  float similarity = 0.0f;
};

/// The candidates of `table` from clip `clip_a` to clip `clip_b`, in table order, with their
/// table values (cells still −1). Cheap: rows are sorted by source clip, so only that clip's
/// rows are read. Fails when the table's columns differ in length.
Result<std::vector<HeatmapCandidate>> pair_candidates(const CandidateTable& table, int32_t clip_a,
                                                      int32_t clip_b);

/// What a heatmap is computed from. Pointers are borrowed for the duration of the computation.
struct PairHeatmapInput {
  /// Canonical joints of clip A (rows of the heatmap); 30 fps, at least one full window.
  const CanonicalMotion* a = nullptr;
  /// Library index of clip A (the candidates' source clip, the graph's clip), or −1.
  int32_t clip_a = -1;
  /// Library index of clip B (the candidates' destination clip), or −1.
  int32_t clip_b = -1;
  /// Canonical joints of clip B (columns of the heatmap).
  const CanonicalMotion* b = nullptr;
  /// True when A and B are the same library clip: cells whose sample anchors are closer than
  /// 35 frames are not transitions (LMA_SPEC C-38) and stay NaN.
  bool same_clip = false;
  /// Style vectors of A, made with the library's frozen statistics, or nullptr for a heatmap
  /// of P only.
  const StyleVectors* style_a = nullptr;
  /// Style vectors of B (nullptr exactly when style_a is).
  const StyleVectors* style_b = nullptr;
  /// Correlation choices (mapping, smoothing): the library analysis's, so cells agree with the
  /// candidates' s_c.
  StyleOptions style;
  /// Weights of S.
  StyleWeights weights;
  /// Smallest posture distance over the library's window pairs, m².
  double distance_min = 0.0;
  /// Largest posture distance over the library's window pairs, m² (≥ distance_min).
  double distance_max = 0.0;
  /// Candidates from A to B (see pair_candidates); placed on the grid by the computation.
  std::vector<HeatmapCandidate> candidates;
  /// Largest number of cells along each side, in [1, 4096].
  int max_cells = kHeatmapDefaultCells;
  /// Pool that runs the blocks of cell rows; nullptr means shared_thread_pool().
  ThreadPool* pool = nullptr;
  /// Block progress (started with the block count), or nullptr.
  StageProgress* progress = nullptr;
  /// Checked between blocks; when set, the computation stops and returns a cancelled heatmap.
  const CancelFlag* cancel = nullptr;
};

/// The heatmap of two clips: values per cell, row-major with A's cells as rows.
struct PairHeatmap {
  /// Binning of clip A's anchors (rows).
  HeatmapAxis axis_a;
  /// Binning of clip B's anchors (columns).
  HeatmapAxis axis_b;
  /// Library index of clip A, as given in the input.
  int32_t clip_a = -1;
  /// Library index of clip B, as given in the input.
  int32_t clip_b = -1;
  /// True when A and B are one clip (the band near the diagonal is NaN).
  bool same_clip = false;
  /// Posture distance D of each cell's sample pair, m² (NaN inside the same-clip band).
  std::vector<float> distance;
  /// P = 1 − (D − D_min)/(D_max − D_min) of each cell, P = 1 when D_max = D_min; not clamped,
  /// as for candidates (NaN inside the same-clip band).
  std::vector<float> posture;
  /// True when the style columns were computed (style vectors were given).
  bool has_style = false;
  /// s_c of each cell for BODY, EFFORT, SHAPE, SPACE, mapped and smoothed exactly as the
  /// candidates' (empty without style; NaN inside the same-clip band).
  std::array<std::vector<float>, kStyleComponentCount> style;
  /// S of each cell with `weights` (empty without style).
  std::vector<float> similarity;
  /// The weights `similarity` was made with.
  StyleWeights weights;
  /// The candidates from A to B, with their cells and S.
  std::vector<HeatmapCandidate> candidates;
  /// True when the cancel flag stopped the computation; then nothing else is meaningful.
  bool cancelled = false;
  /// Wall seconds of the computation.
  double seconds = 0.0;

  /// Number of cell rows (A's cells).
  int rows() const { return axis_a.cells; }
  /// Number of cell columns (B's cells).
  int cols() const { return axis_b.cells; }
  /// Index of cell (row, col) in the per-cell arrays.
  size_t index(int row, int col) const { return static_cast<size_t>(row) * axis_b.cells + col; }
};

/// Checks an input without computing anything: both motions given and valid for posture
/// windows, style vectors both given or both absent and covering the clips' anchors, style
/// options valid, finite distance range with min ≤ max, max_cells in range, every candidate's
/// frames valid anchors of its clip.
Status validate_pair_heatmap_input(const PairHeatmapInput& input);

/// Computes the heatmap. Returns an Error for invalid input, a heatmap with `cancelled` set
/// when the flag stopped it.
Result<PairHeatmap> compute_pair_heatmap(const PairHeatmapInput& input);

/// Recomputes S of every cell and candidate for new weights (a slider moved); cheap, no
/// correlation is recomputed. Does nothing without style.
void reweight_pair_heatmap(PairHeatmap& heatmap, const StyleWeights& weights);

}  // namespace ks
