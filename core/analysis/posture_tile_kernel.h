#pragma once
// The tile kernel of the library posture analysis (internal to core/analysis, used by
// posture_tiles.cpp and posture_tile_merge.cpp): for one tile of the anchor × anchor grid, the
// frame-pair GEMMs, the running window sums along the diagonals, D by the closed form, the
// local-minimum test and the per-tile reductions.

#include <chrono>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/analysis/posture_blocks.h"
#include "core/analysis/posture_kernels.h"

namespace ks::posture_detail {

/// One ordered window pair found by a tile (global frame indices).
struct PairRecord {
  /// Source anchor (global frame).
  int32_t src = 0;
  /// Destination anchor (global frame).
  int32_t dst = 0;
  /// Window distance D, m².
  double distance = 0.0;
  /// Alignment rotation about the vertical axis, radians.
  float theta = 0.0f;
  /// Alignment translation along x, m.
  float x0 = 0.0f;
  /// Alignment translation along z, m.
  float z0 = 0.0f;
};

/// What one tile hands to the merge.
struct TileOutput {
  /// Minima of the (A, B) grid: sources in the row block.
  std::vector<PairRecord> forward;
  /// Minima of the (B, A) grid: sources in the column block.
  std::vector<PairRecord> backward;
  /// Every computed ordered pair (only with keep_every_pair).
  std::vector<PairRecord> every_pair;
  /// Smallest finite D of the tile.
  double distance_min = std::numeric_limits<double>::infinity();
  /// Largest finite D of the tile.
  double distance_max = -std::numeric_limits<double>::infinity();
  /// Minima found (forward and backward), counted before a budget empties the lists.
  int64_t minima = 0;
  /// Unordered cells (a < b) computed.
  int64_t pairs = 0;
  /// Seconds spent in the GEMMs.
  double gemm_seconds = 0.0;
  /// Seconds spent in the whole tile.
  double tile_seconds = 0.0;
};

/// Per-worker memory, reused from tile to tile so the hot loop never allocates.
struct TileScratch {
  /// Frame-pair products Σ xx′+zz′ and Σ xz′−zx′, side by side per row.
  std::vector<float> g12;
  /// Frame-pair products Σ yy′.
  std::vector<float> g3;
  /// Window sums of two consecutive rows (three sums each).
  std::vector<double> sums[6];
  /// D of three consecutive rows, +inf padded.
  std::vector<double> ring[3];
  /// A row of +inf (no neighbour).
  std::vector<double> inf_row;
  /// Column anchors' window sums of x.
  std::vector<double> col_sx;
  /// Column anchors' window sums of z.
  std::vector<double> col_sz;
  /// Column anchors' window spreads.
  std::vector<double> col_spread;
  /// Cells of one row that may be minima.
  std::vector<int64_t> maybe;
};

/// Seconds elapsed since `t0`.
inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Computes the tile of row block `rows` and column block `cols` (rows at or before cols in
/// anchor order; `diagonal` when they are the same block) into `out`, with `kernels`' loops.
void run_tile(const PostureKernels& kernels, const PostureLibrary& lib, const PostureBlock& rows,
              const PostureBlock& cols, bool diagonal, bool keep_every_pair, TileScratch& scratch,
              TileOutput& out);

}  // namespace ks::posture_detail
