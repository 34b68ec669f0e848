#pragma once
// The per-source-frame candidate budget of the library posture analysis (internal to
// core/analysis, used by posture_tiles.cpp and posture_tile_merge.cpp): while the tiles run,
// each source frame keeps only its best K local minima, so memory grows with frames × K instead
// of with the square of the library.
//
// "Best" is by D, smaller first, ties by destination frame: P falls as D grows whatever the
// library's D range, so these are the K highest P, and the floor on P (known only once every tile
// ran) can be applied afterwards to the kept ones with the same result as before the budget. The
// order is total, so what is kept does not depend on the order in which tiles arrive.

#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "core/analysis/posture_blocks.h"
#include "core/analysis/posture_tile_kernel.h"

namespace ks::posture_detail {

/// The best K minima of every source frame, filled by concurrent tiles.
class FrameBudget {
 public:
  /// Room for `per_frame` minima (≥ 1) of each of the library's frames.
  FrameBudget(const PostureLibrary& lib, int per_frame);

  /// Offers minima whose sources all lie in block `source_block`; keeps those among the best of
  /// their frame. Safe to call from several threads at once.
  void offer(int32_t source_block, std::span<const PairRecord> records);

  /// The minima kept for global frame `frame`, in no particular order.
  std::span<const PairRecord> kept(int64_t frame) const {
    return {slots_.data() + frame * per_frame_, static_cast<size_t>(count_[frame])};
  }

 private:
  // Offers one record to its frame's slots (the caller holds the block's lock).
  void offer_one(const PairRecord& r);

  int64_t per_frame_ = 1;
  std::vector<PairRecord> slots_;
  std::vector<int32_t> count_;
  std::vector<int32_t> worst_;
  std::unique_ptr<std::mutex[]> block_locks_;
};

/// True when `a` is a better minimum of its source frame than `b`: smaller D, then smaller
/// destination frame.
inline bool better_minimum(const PairRecord& a, const PairRecord& b) {
  return a.distance != b.distance ? a.distance < b.distance : a.dst < b.dst;
}

}  // namespace ks::posture_detail
