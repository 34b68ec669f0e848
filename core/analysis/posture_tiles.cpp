// The library posture analysis of posture_tiles.h: preparation, the tile loop and the merge
// (the stages are in posture_blocks.cpp, posture_tile_kernel.cpp and posture_tile_merge.cpp).

#include "core/analysis/posture_tiles.h"

#include <chrono>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/posture_blocks.h"
#include "core/analysis/posture_budget.h"
#include "core/analysis/posture_distance.h"
#include "core/analysis/posture_tile_kernel.h"
#include "core/analysis/posture_tile_merge.h"

namespace ks {

using posture_detail::PostureLibrary;
using posture_detail::TileBlocks;
using posture_detail::TileOutput;

namespace {

// What a cancelled run returns.
PostureAnalysis cancelled_analysis() {
  PostureAnalysis r;
  r.cancelled = true;
  r.distance_min = r.distance_max = std::numeric_limits<double>::quiet_NaN();
  return r;
}

// Runs every tile on the pool, each into its own output. With a budget, each tile's minima go
// to it as soon as the tile is done and the tile's lists are freed. False when cancelled.
bool run_tiles(const PostureLibrary& lib, const std::vector<TileBlocks>& tiles,
               const PostureOptions& options, Isa isa, ThreadPool& pool,
               std::vector<TileOutput>& outputs, posture_detail::FrameBudget* budget) {
  const posture_detail::PostureKernels& kernels = posture_detail::posture_kernels(isa);
  std::vector<posture_detail::TileScratch> scratch(static_cast<size_t>(pool.thread_count()));
  return pool.parallel_for(
      static_cast<int64_t>(tiles.size()),
      [&](int64_t item, int worker) {
        const auto tile_t0 = std::chrono::steady_clock::now();
        const auto [bi, bj] = tiles[static_cast<size_t>(item)];
        TileOutput& out = outputs[static_cast<size_t>(item)];
        posture_detail::run_tile(kernels, lib, lib.blocks[bi], lib.blocks[bj], bi == bj,
                                 options.keep_every_pair, scratch[static_cast<size_t>(worker)],
                                 out);
        out.minima = static_cast<int64_t>(out.forward.size() + out.backward.size());
        if (budget != nullptr) {
          budget->offer(bi, out.forward);
          budget->offer(bj, out.backward);
          std::vector<posture_detail::PairRecord>().swap(out.forward);
          std::vector<posture_detail::PairRecord>().swap(out.backward);
        }
        out.tile_seconds = posture_detail::seconds_since(tile_t0);
      },
      options.cancel, options.progress);
}

}  // namespace

Status validate_posture_input(std::span<const CanonicalMotion> clips,
                              const PostureOptions& options) {
  if (clips.empty()) return Error{"posture analysis: the library has no clip"};
  if (!(options.min_posture >= 0.0 && options.min_posture <= 1.0)) {
    return Error{"posture analysis: the posture floor must be in [0, 1], got " +
                 std::to_string(options.min_posture)};
  }
  if (options.tile_anchors < 16 || options.tile_anchors > 4096) {
    return Error{"posture analysis: tile size must be in [16, 4096] anchors, got " +
                 std::to_string(options.tile_anchors)};
  }
  if (options.candidates_per_frame < 0 || options.candidates_per_frame > 4096) {
    return Error{"posture analysis: the candidates per frame must be in [0, 4096], got " +
                 std::to_string(options.candidates_per_frame)};
  }
  if (options.isa && !cpu_supports(*options.isa)) {
    return Error{"posture analysis: this CPU cannot run the " +
                 std::string(isa_name(*options.isa)) + " kernels"};
  }
  int64_t frames = 0;
  for (size_t c = 0; c < clips.size(); ++c) {
    if (Status s = validate_posture_motion(clips[c], "clip " + std::to_string(c)); !s) return s;
    frames += clips[c].frame_count;
  }
  if (frames >= (int64_t{1} << 31)) {
    return Error{"posture analysis: " + std::to_string(frames) + " frames is too many"};
  }
  return Ok{};
}

Result<PostureAnalysis> analyze_posture(std::span<const CanonicalMotion> clips,
                                        const PostureOptions& options) {
  using posture_detail::seconds_since;
  if (Status s = validate_posture_input(clips, options); !s) return s.error();
  if (cancel_requested(options.cancel)) return cancelled_analysis();
  PostureAnalysis result;
  result.stats.isa = options.isa.value_or(default_isa());

  auto t0 = std::chrono::steady_clock::now();
  const PostureLibrary lib = posture_detail::prepare_posture_library(clips, options.tile_anchors);
  result.stats.prepare_seconds = seconds_since(t0);
  if (cancel_requested(options.cancel)) return cancelled_analysis();

  const std::vector<TileBlocks> tiles =
      posture_detail::upper_tiles(static_cast<int64_t>(lib.blocks.size()));
  ThreadPool& pool = options.pool != nullptr ? *options.pool : shared_thread_pool();
  std::vector<TileOutput> outputs(tiles.size());
  std::optional<posture_detail::FrameBudget> budget;
  if (options.candidates_per_frame > 0) budget.emplace(lib, options.candidates_per_frame);
  t0 = std::chrono::steady_clock::now();
  const bool complete =
      run_tiles(lib, tiles, options, result.stats.isa, pool, outputs, budget ? &*budget : nullptr);
  result.stats.tiles_seconds = seconds_since(t0);
  if (!complete) return cancelled_analysis();

  t0 = std::chrono::steady_clock::now();
  posture_detail::total_tiles(lib, tiles, outputs, result);
  if (result.window_pairs == 0) {
    result.stats.merge_seconds = seconds_since(t0);
    return result;
  }
  const bool merged =
      budget ? posture_detail::merge_budget(lib, *budget, result.distance_min, result.distance_max,
                                            options, pool, result.candidates)
             : posture_detail::merge_minima(lib, outputs, result.distance_min, result.distance_max,
                                            options, pool, result.candidates);
  if (!merged) {
    return cancelled_analysis();
  }
  if (options.keep_every_pair) {
    posture_detail::merge_every_pair(lib, outputs, result.distance_min, result.distance_max, pool,
                                     result.every_pair);
  }
  result.stats.merge_seconds = seconds_since(t0);
  return result;
}

}  // namespace ks
