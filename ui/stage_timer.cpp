#include "ui/stage_timer.h"

#include <algorithm>

namespace ks::ui {

void StageTimer::observe(int64_t done, int64_t total, double now) {
  if (total <= 0 || finished_) return;
  if (!started_) {
    started_ = true;
    start_time_ = now;
  }
  done_ = std::clamp<int64_t>(done, 0, total);
  total_ = total;
  if (done_ == total_) {
    finished_ = true;
    end_time_ = now;
  }
}

double StageTimer::elapsed(double now) const {
  if (!started_) return 0.0;
  return std::max((finished_ ? end_time_ : now) - start_time_, 0.0);
}

std::optional<double> StageTimer::remaining(double now) const {
  if (finished_) return 0.0;
  if (!started_ || done_ <= 0) return std::nullopt;
  const double per_item = elapsed(now) / static_cast<double>(done_);
  return per_item * static_cast<double>(total_ - done_);
}

}  // namespace ks::ui
