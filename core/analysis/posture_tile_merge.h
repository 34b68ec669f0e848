#pragma once
// The merge of the library posture analysis (internal to core/analysis, used by
// posture_tiles.cpp): the tiles' reductions summed, and their minima and pairs gathered into
// candidate tables, in tile order, so nothing depends on the thread count.

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/analysis/candidates.h"
#include "core/analysis/posture_budget.h"
#include "core/analysis/posture_tile_kernel.h"
#include "core/analysis/posture_tiles.h"
#include "core/jobs/thread_pool.h"

namespace ks::posture_detail {

/// A tile: its row block and column block (row ≤ column).
using TileBlocks = std::pair<int32_t, int32_t>;

/// The tiles on and above the block diagonal of `block_count` blocks, in row-major order.
std::vector<TileBlocks> upper_tiles(int64_t block_count);

/// Sums the tiles' reductions into `result`: D range (NaN when no pair was computed), window
/// pairs, local minima, tile count and GEMM figures.
void total_tiles(const PostureLibrary& lib, std::span<const TileBlocks> tiles,
                 std::span<const TileOutput> outputs, PostureAnalysis& result);

/// Fills `table` with the minima of every tile whose P (from the D range) reaches
/// `options.min_posture`, sorted by (source, destination). False when cancelled.
bool merge_minima(const PostureLibrary& lib, std::span<const TileOutput> outputs, double d_min,
                  double d_max, const PostureOptions& options, ThreadPool& pool,
                  CandidateTable& table);

/// Fills `table` with the minima the budget kept whose P reaches `options.min_posture`, sorted by
/// (source, destination). False when cancelled.
bool merge_budget(const PostureLibrary& lib, const FrameBudget& budget, double d_min, double d_max,
                  const PostureOptions& options, ThreadPool& pool, CandidateTable& table);

/// Fills `table` with every computed pair of every tile, sorted by (source, destination).
void merge_every_pair(const PostureLibrary& lib, std::span<const TileOutput> outputs, double d_min,
                      double d_max, ThreadPool& pool, CandidateTable& table);

}  // namespace ks::posture_detail
