#include "core/analysis/posture_tile_merge.h"

#include <algorithm>
#include <limits>

#include "core/base/huge_pages.h"

namespace ks::posture_detail {

namespace {

// Sorts records by (src, dst) without comparing all of them: a counting pass by source frame,
// then a sort by destination inside each (small) bucket.
std::vector<PairRecord> sort_by_source(std::vector<PairRecord>&& records, int64_t frame_count) {
  std::vector<int64_t> start(static_cast<size_t>(frame_count) + 1, 0);
  for (const PairRecord& r : records) ++start[r.src + 1];
  for (int64_t f = 0; f < frame_count; ++f) start[f + 1] += start[f];
  std::vector<PairRecord> sorted(records.size());
  std::vector<int64_t> next(start.begin(), start.end() - 1);
  for (const PairRecord& r : records) sorted[next[r.src]++] = r;
  for (int64_t f = 0; f < frame_count; ++f) {
    std::sort(sorted.begin() + start[f], sorted.begin() + start[f + 1],
              [](const PairRecord& x, const PairRecord& y) { return x.dst < y.dst; });
  }
  return sorted;
}

// Gives every column of `table` n rows (style columns NaN), one column per pool item.
void size_table(CandidateTable& table, size_t n, ThreadPool& pool) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<int32_t>* ints[] = {&table.src_clip, &table.src_frame, &table.dst_clip,
                                  &table.dst_frame};
  std::vector<float>* floats[] = {&table.distance, &table.theta,   &table.x0,
                                  &table.z0,       &table.posture, &table.s_body,
                                  &table.s_effort, &table.s_shape, &table.s_space};
  // The table columns are the only large fresh allocations of the analysis, and first touching
  // fresh memory in 4 KiB pages costs more than filling it, hence huge pages.
  pool.parallel_for(13, [&](int64_t k, int) {
    if (k < 4) {
      resize_on_huge_pages(*ints[k], n, int32_t{0});
    } else {
      resize_on_huge_pages(*floats[k - 4], n, k >= 9 ? nan : 0.0f);
    }
  });
}

// Writes `records` into rows offset … offset + size of a sized table.
void fill_rows(const std::vector<PairRecord>& records, const PostureLibrary& lib, double d_min,
               double d_max, CandidateTable& table, size_t offset) {
  const double range = d_max - d_min;
  for (size_t n = 0; n < records.size(); ++n) {
    const PairRecord& r = records[n];
    const size_t k = offset + n;
    const int32_t src_clip = lib.clip_of_frame[r.src];
    const int32_t dst_clip = lib.clip_of_frame[r.dst];
    table.src_clip[k] = src_clip;
    table.src_frame[k] = static_cast<int32_t>(r.src - lib.clip_begin[src_clip]);
    table.dst_clip[k] = dst_clip;
    table.dst_frame[k] = static_cast<int32_t>(r.dst - lib.clip_begin[dst_clip]);
    table.distance[k] = static_cast<float>(r.distance);
    table.theta[k] = r.theta;
    table.x0[k] = r.x0;
    table.z0[k] = r.z0;
    table.posture[k] = static_cast<float>(range > 0.0 ? 1.0 - (r.distance - d_min) / range : 1.0);
  }
}

// Index of tile (i, j), i ≤ j, in the row-major list of tiles on and above the diagonal.
int64_t tile_index(int64_t i, int64_t j, int64_t block_count) {
  return i * block_count - i * (i - 1) / 2 + (j - i);
}

// Whether a minimum at distance `d` is kept: P ≥ the floor, i.e. D ≤ D_min + (1 − floor)(D_max −
// D_min), tested on P itself so that the table never holds a row whose stored P is below it.
auto above_floor(double d_min, double d_max, double floor) {
  const double range = d_max - d_min;
  return [=](double d) {
    const double p = range > 0.0 ? 1.0 - (d - d_min) / range : 1.0;
    return p >= floor;
  };
}

// Fills `table` per source block, in parallel: `for_each_source(s, f)` calls f on every kept
// minimum whose source lies in block s. Each block sorts its own (by source, then destination)
// and writes them at its offset, so the table is the same for any thread count. (Counted first
// so that the table is the only large allocation: fresh pages are costly.)
template <class ForEachSource>
bool fill_by_source_block(const PostureLibrary& lib, double d_min, double d_max,
                          const PostureOptions& options, ThreadPool& pool, CandidateTable& table,
                          ForEachSource for_each_source) {
  const int64_t nb = static_cast<int64_t>(lib.blocks.size());
  std::vector<size_t> offset(static_cast<size_t>(nb) + 1, 0);
  const bool counted = pool.parallel_for(
      nb,
      [&](int64_t s, int) {
        size_t count = 0;
        for_each_source(s, [&](const PairRecord&) { ++count; });
        offset[s + 1] = count;
      },
      options.cancel);
  if (!counted) return false;
  for (int64_t s = 0; s < nb; ++s) offset[s + 1] += offset[s];
  size_table(table, offset.back(), pool);
  std::vector<std::vector<PairRecord>> block_scratch(static_cast<size_t>(pool.thread_count()));
  return pool.parallel_for(
      nb,
      [&](int64_t s, int worker) {
        std::vector<PairRecord>& mine = block_scratch[static_cast<size_t>(worker)];
        mine.clear();
        for_each_source(s, [&](const PairRecord& r) { mine.push_back(r); });
        std::sort(mine.begin(), mine.end(), [](const PairRecord& x, const PairRecord& y) {
          return x.src != y.src ? x.src < y.src : x.dst < y.dst;
        });
        fill_rows(mine, lib, d_min, d_max, table, offset[s]);
      },
      options.cancel);
}

}  // namespace

std::vector<TileBlocks> upper_tiles(int64_t block_count) {
  std::vector<TileBlocks> tiles;
  tiles.reserve(static_cast<size_t>(block_count * (block_count + 1) / 2));
  for (int64_t i = 0; i < block_count; ++i)
    for (int64_t j = i; j < block_count; ++j)
      tiles.emplace_back(static_cast<int32_t>(i), static_cast<int32_t>(j));
  return tiles;
}

void total_tiles(const PostureLibrary& lib, std::span<const TileBlocks> tiles,
                 std::span<const TileOutput> outputs, PostureAnalysis& result) {
  double d_min = std::numeric_limits<double>::infinity();
  double d_max = -std::numeric_limits<double>::infinity();
  int64_t pairs = 0, minima = 0;
  for (size_t t = 0; t < tiles.size(); ++t) {
    const TileOutput& out = outputs[t];
    d_min = std::min(d_min, out.distance_min);
    d_max = std::max(d_max, out.distance_max);
    pairs += out.pairs;
    minima += out.minima;
    result.stats.gemm_thread_seconds += out.gemm_seconds;
    result.stats.tile_thread_seconds += out.tile_seconds;
    const PostureBlock& rb = lib.blocks[tiles[t].first];
    const PostureBlock& cb = lib.blocks[tiles[t].second];
    result.stats.gemm_flops += 2.0 * static_cast<double>(rb.frame_end - rb.frame_begin) *
                               static_cast<double>(cb.frame_end - cb.frame_begin) *
                               (2.0 * 2 * kRoleCount + kRoleCount);
  }
  result.stats.tiles = static_cast<int64_t>(tiles.size());
  result.window_pairs = 2 * pairs;
  result.local_minima = minima;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  result.distance_min = pairs == 0 ? nan : d_min;
  result.distance_max = pairs == 0 ? nan : d_max;
}

bool merge_minima(const PostureLibrary& lib, std::span<const TileOutput> outputs, double d_min,
                  double d_max, const PostureOptions& options, ThreadPool& pool,
                  CandidateTable& table) {
  const int64_t nb = static_cast<int64_t>(lib.blocks.size());
  const auto keep = above_floor(d_min, d_max, options.min_posture);
  // The minima whose source lies in block s come from the forward lists of the block's tile row
  // and the backward lists of its tile column.
  auto for_each_source = [&](int64_t s, auto&& f) {
    for (int64_t j = s; j < nb; ++j)
      for (const PairRecord& r : outputs[tile_index(s, j, nb)].forward)
        if (keep(r.distance)) f(r);
    for (int64_t i = 0; i <= s; ++i)
      for (const PairRecord& r : outputs[tile_index(i, s, nb)].backward)
        if (keep(r.distance)) f(r);
  };
  return fill_by_source_block(lib, d_min, d_max, options, pool, table, for_each_source);
}

bool merge_budget(const PostureLibrary& lib, const FrameBudget& budget, double d_min, double d_max,
                  const PostureOptions& options, ThreadPool& pool, CandidateTable& table) {
  const auto keep = above_floor(d_min, d_max, options.min_posture);
  // The minima of block s are those kept for each of its frames.
  auto for_each_source = [&](int64_t s, auto&& f) {
    const PostureBlock& b = lib.blocks[static_cast<size_t>(s)];
    for (int64_t frame = b.anchor_begin; frame < b.anchor_end; ++frame)
      for (const PairRecord& r : budget.kept(frame))
        if (keep(r.distance)) f(r);
  };
  return fill_by_source_block(lib, d_min, d_max, options, pool, table, for_each_source);
}

void merge_every_pair(const PostureLibrary& lib, std::span<const TileOutput> outputs, double d_min,
                      double d_max, ThreadPool& pool, CandidateTable& table) {
  std::vector<PairRecord> every;
  for (const TileOutput& out : outputs)
    every.insert(every.end(), out.every_pair.begin(), out.every_pair.end());
  every = sort_by_source(std::move(every), lib.frame_count);
  size_table(table, every.size(), pool);
  fill_rows(every, lib, d_min, d_max, table, 0);
}

}  // namespace ks::posture_detail
