#include "core/audio/click_track.h"

#include <cmath>
#include <cstdint>
#include <numbers>

namespace ks {

std::vector<float> click_track(std::span<const double> times, double seconds, int sample_rate,
                               const ClickSound& sound) {
  if (sample_rate <= 0 || !(seconds > 0.0)) return {};
  const auto total = static_cast<int64_t>(std::llround(seconds * sample_rate));
  std::vector<float> out(static_cast<size_t>(total), 0.0f);
  const auto length = static_cast<int64_t>(std::llround(sound.length * sample_rate));
  const double w = 2.0 * std::numbers::pi * sound.frequency;
  for (const double t : times) {
    if (!(t >= 0.0) || t >= seconds) continue;
    const int64_t first = std::llround(t * sample_rate);
    for (int64_t i = 0; i < length && first + i < total; ++i) {
      const double s = static_cast<double>(i) / sample_rate;
      out[first + i] +=
          static_cast<float>(sound.amplitude * std::sin(w * s) * std::exp(-s / sound.decay));
    }
  }
  return out;
}

std::vector<double> steady_beats(double first, double bpm, double until) {
  std::vector<double> out;
  if (!(bpm > 0.0 && bpm <= 1000.0) || !std::isfinite(first) || !std::isfinite(until)) return out;
  const double period = 60.0 / bpm;
  for (int64_t k = 0;; ++k) {
    const double t = first + static_cast<double>(k) * period;
    if (!(t < until)) break;
    out.push_back(t);
  }
  return out;
}

}  // namespace ks
