#include "core/jobs/progress.h"

#include <algorithm>

namespace ks {

void StageProgress::start(int64_t item_count) {
  // Publish total after resetting done so a reader never sees done > total for a new stage.
  done.store(0, std::memory_order_relaxed);
  total.store(std::max<int64_t>(item_count, 0), std::memory_order_release);
}

double StageProgress::fraction() const {
  const int64_t t = total.load(std::memory_order_acquire);
  if (t <= 0) return 0.0;
  const int64_t d = done.load(std::memory_order_relaxed);
  return std::clamp(static_cast<double>(d) / static_cast<double>(t), 0.0, 1.0);
}

}  // namespace ks
