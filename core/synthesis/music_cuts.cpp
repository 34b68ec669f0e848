#include "core/synthesis/music_cuts.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ks {

MusicCutLanding land_on_music(const MusicCuts& music, double start, int64_t frames) {
  const double length = static_cast<double>(frames) / 30.0;
  const double end = start + length;
  const double reach = music.warp > 0.0 ? length * music.warp / 3.0 : 1.0 / 30.0;
  const double lo = end - reach, hi = end + reach;
  const std::vector<double>& t = music.times;
  // The first time ≥ lo, and the one before it, are the nearest candidates to `end` at or after
  // lo; the nearest within [lo, hi] is one of the times from lo up to the first after `end`.
  auto it = std::lower_bound(t.begin(), t.end(), lo);
  MusicCutLanding out{-1, end};
  double best = 0.0;
  for (; it != t.end() && *it <= hi; ++it) {
    const double d = std::abs(*it - end);
    if (out.index < 0 || d < best) {
      out.index = static_cast<int32_t>(it - t.begin());
      best = d;
    }
    if (*it > end) break;
  }
  if (out.index >= 0 && music.warp > 0.0) out.time = t[static_cast<size_t>(out.index)];
  return out;
}

double segment_rhythm(const MusicCuts& music, std::span<const int32_t> frames, int32_t first,
                      int32_t length, double start, double end) {
  const std::vector<double>& b = music.beats;
  if (b.size() < 2 || length <= 0) return 1.0;
  constexpr double kSigma = 0.05;
  // A segment without kinematic beats scores what a beat at a random time does, σ√(2π) / period
  // (so stillness is neither a way out nor a fault).
  if (frames.empty()) {
    const double period = (b.back() - b.front()) / static_cast<double>(b.size() - 1);
    return std::min(1.0, kSigma * std::sqrt(2.0 * std::numbers::pi) / period);
  }
  const double rate = (end - start) / length;  // played seconds per frame
  constexpr double kTwoSigma2 = 2.0 * kSigma * kSigma;
  double sum = 0.0;
  for (const int32_t f : frames) {
    const double t = start + (f - first) * rate;
    const auto next = std::lower_bound(b.begin(), b.end(), t);
    double d = next == b.end() ? t - b.back() : *next - t;
    if (next != b.begin()) d = std::min(d, t - *(next - 1));
    sum += std::exp(-d * d / kTwoSigma2);
  }
  return sum / static_cast<double>(frames.size());
}

}  // namespace ks
