#include "ui/music_strip.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ks::ui {

double nearest_beat_offset(std::span<const double> beats, double time) {
  if (beats.empty()) return std::numeric_limits<double>::infinity();
  const auto after = std::lower_bound(beats.begin(), beats.end(), time);
  double best = std::numeric_limits<double>::infinity();
  if (after != beats.begin()) best = *(after - 1) - time;
  if (after != beats.end() && *after - time < std::abs(best)) best = *after - time;
  return best;
}

BeatFit beat_fit(double offset, double fps) {
  const double frames = std::abs(offset) * fps;
  if (frames <= 1.0 + 1e-9) return BeatFit::on_beat;
  if (frames <= 3.0 + 1e-9) return BeatFit::near;
  return BeatFit::off;
}

}  // namespace ks::ui
