#include "core/analysis/posture_budget.h"

namespace ks::posture_detail {

FrameBudget::FrameBudget(const PostureLibrary& lib, int per_frame)
    : per_frame_(per_frame),
      slots_(static_cast<size_t>(lib.frame_count * per_frame)),
      count_(static_cast<size_t>(lib.frame_count), 0),
      worst_(static_cast<size_t>(lib.frame_count), 0),
      block_locks_(new std::mutex[lib.blocks.size()]) {}

void FrameBudget::offer(int32_t source_block, std::span<const PairRecord> records) {
  if (records.empty()) return;
  std::lock_guard<std::mutex> lock(block_locks_[source_block]);
  for (const PairRecord& r : records) offer_one(r);
}

void FrameBudget::offer_one(const PairRecord& r) {
  PairRecord* slots = slots_.data() + r.src * per_frame_;
  int32_t& count = count_[r.src];
  int32_t& worst = worst_[r.src];
  if (count < per_frame_) {
    slots[count] = r;
    if (count == 0 || better_minimum(slots[worst], r)) worst = count;
    ++count;
    return;
  }
  // Full: the newcomer replaces the worst kept one if it is better, and the worst is found anew
  // (rare once the frame holds its best ones, so the common case is one comparison).
  if (!better_minimum(r, slots[worst])) return;
  slots[worst] = r;
  int32_t w = 0;
  for (int32_t k = 1; k < per_frame_; ++k)
    if (better_minimum(slots[w], slots[k])) w = k;
  worst = w;
}

}  // namespace ks::posture_detail
