#include "ui/timeline_geometry.h"

#include <algorithm>
#include <cmath>

namespace ks::ui {

float TimelineScale::x_of(double frame) const {
  if (frame_count <= 0) return x;
  return x + static_cast<float>(frame / static_cast<double>(frame_count) * width);
}

int64_t TimelineScale::frame_at(float px) const {
  if (frame_count <= 0 || !(width > 0.0f)) return 0;
  const double f = std::floor((px - x) / static_cast<double>(width) * frame_count);
  if (!std::isfinite(f)) return 0;
  return static_cast<int64_t>(std::clamp(f, 0.0, static_cast<double>(frame_count - 1)));
}

std::vector<TimelineSpan> segment_spans(std::span<const int64_t> starts,
                                        const TimelineScale& scale) {
  std::vector<TimelineSpan> spans;
  if (starts.size() < 2) return spans;
  spans.reserve(starts.size() - 1);
  for (size_t k = 0; k + 1 < starts.size(); ++k) {
    const float a = scale.x_of(static_cast<double>(starts[k]));
    spans.push_back({a, std::max(a, scale.x_of(static_cast<double>(starts[k + 1])))});
  }
  return spans;
}

int nearest_cut(std::span<const int64_t> starts, int64_t frame) {
  // Cuts are starts[1] … starts[size − 2]; the last entry is the dance's length.
  if (starts.size() < 3) return -1;
  const auto cuts_begin = starts.begin() + 1, cuts_end = starts.end() - 1;
  const auto after = std::lower_bound(cuts_begin, cuts_end, frame);
  if (after == cuts_begin) return 0;
  if (after == cuts_end) return static_cast<int>(cuts_end - cuts_begin) - 1;
  const auto before = after - 1;
  const int index = static_cast<int>(before - cuts_begin);
  return frame - *before <= *after - frame ? index : index + 1;
}

int cut_at_x(std::span<const int64_t> starts, const TimelineScale& scale, float x,
             float tolerance) {
  int best = -1;
  float best_distance = tolerance;
  for (size_t k = 1; k + 1 < starts.size(); ++k) {
    const float d = std::abs(scale.x_of(static_cast<double>(starts[k])) - x);
    if (d <= best_distance) {
      if (best >= 0 && d == best_distance) continue;  // ties go to the earlier cut
      best = static_cast<int>(k) - 1;
      best_distance = d;
    }
  }
  return best;
}

}  // namespace ks::ui
