#include "core/audio/beat_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <string>

#include "core/audio/beat_tracking.h"

namespace ks {
namespace {

constexpr int kMaxBeatsPerBar = 16;
constexpr double kMaxGridSeconds = 86400.0;

Status check_beats_per_bar(int beats_per_bar) {
  if (beats_per_bar >= 1 && beats_per_bar <= kMaxBeatsPerBar) return Ok{};
  return Error{"beats per bar must be in [1, 16], not " + std::to_string(beats_per_bar)};
}

// Whether the times are finite and strictly increasing.
bool increasing(std::span<const double> t) {
  for (size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || (i > 0 && !(t[i] > t[i - 1]))) return false;
  }
  return true;
}

std::string bpm_text(double bpm) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.2f", bpm);
  return buffer;
}

Status check_bpm(double bpm, const char* what) {
  if (bpm >= kMinBpm && bpm <= kMaxBpm) return Ok{};
  return Error{std::string(what) + " " + bpm_text(bpm) + " BPM is outside [20, 400]"};
}

// The beat nearest t (the earlier of two equally near).
int nearest_beat(std::span<const double> beats, double t) {
  int best = 0;
  for (int i = 1; i < static_cast<int>(beats.size()); ++i) {
    if (std::abs(beats[i] - t) < std::abs(beats[best] - t)) best = i;
  }
  return best;
}

// Fills first_downbeat and bars of a grid whose beats are set, the bar of `anchor` starting there.
void place_bars(BeatGrid& grid, int anchor) {
  grid.first_downbeat = anchor % grid.beats_per_bar;
  grid.bars.clear();
  for (size_t i = grid.first_downbeat; i < grid.beats.size(); i += grid.beats_per_bar) {
    grid.bars.push_back(grid.beats[i]);
  }
}

}  // namespace

Result<BeatGrid> beat_grid(std::vector<double> beats, int beats_per_bar, double downbeat) {
  if (Status s = check_beats_per_bar(beats_per_bar); !s) return s.error();
  if (beats.size() < 2) return Error{"a beat grid needs at least two beats"};
  if (!increasing(beats)) return Error{"beat times must be finite and increasing"};
  if (!std::isfinite(downbeat)) return Error{"the downbeat time must be finite"};
  std::vector<double> intervals;
  for (size_t i = 1; i < beats.size(); ++i) intervals.push_back(beats[i] - beats[i - 1]);
  BeatGrid grid;
  grid.bpm = 60.0 / steady_period(intervals);
  grid.beats_per_bar = beats_per_bar;
  grid.beats = std::move(beats);
  place_bars(grid, nearest_beat(grid.beats, downbeat));
  return grid;
}

Result<BeatGrid> fixed_grid(double bpm, double phase, double seconds, int beats_per_bar) {
  if (Status s = check_beats_per_bar(beats_per_bar); !s) return s.error();
  if (Status s = check_bpm(bpm, "a tempo of"); !s) return s.error();
  if (!std::isfinite(phase)) return Error{"the grid's phase must be finite"};
  if (!(seconds > 0.0 && seconds <= kMaxGridSeconds)) {
    return Error{"the grid's length must be positive and at most a day"};
  }
  const double period = 60.0 / bpm;
  // k0 is the beat at the phase; the grid starts at the first k ≥ 0 in time.
  const double first_k = std::ceil(-phase / period - 1e-9);
  BeatGrid grid;
  grid.bpm = bpm;
  grid.beats_per_bar = beats_per_bar;
  grid.fixed = true;
  for (double k = first_k;; k += 1.0) {
    const double t = phase + k * period;
    if (!(t < seconds)) break;
    grid.beats.push_back(std::max(t, 0.0));
  }
  if (grid.beats.size() < 2) return Error{"the track is shorter than two beats"};
  // The downbeat's index −first_k, possibly negative or past the end: bars keep its residue.
  const auto span = static_cast<int64_t>(beats_per_bar);
  const auto anchor = static_cast<int64_t>(-first_k);
  place_bars(grid, static_cast<int>(((anchor % span) + span) % span));
  return grid;
}

double fitted_phase(std::span<const double> beats, double bpm) {
  if (beats.empty() || !(bpm > 0.0)) return 0.0;
  const double period = 60.0 / bpm, w = 2.0 * std::numbers::pi / period;
  double c = 0.0, s = 0.0;
  for (const double t : beats) {
    c += std::cos(w * t);
    s += std::sin(w * t);
  }
  double phase = std::atan2(s, c) / w;
  if (phase < 0.0) phase += period;
  return phase >= period ? 0.0 : phase;
}

Result<TapTempo> tap_tempo(std::span<const double> taps) {
  if (taps.size() < 2) return Error{"a tapped tempo needs at least two taps"};
  if (!increasing(taps)) return Error{"tap times must be finite and increasing"};
  const double n = static_cast<double>(taps.size());
  const double mean_i = 0.5 * (n - 1.0);
  double mean_t = 0.0;
  for (const double t : taps) mean_t += t;
  mean_t /= n;
  double sit = 0.0, sii = 0.0;
  for (size_t i = 0; i < taps.size(); ++i) {
    const double di = static_cast<double>(i) - mean_i;
    sit += di * (taps[i] - mean_t);
    sii += di * di;
  }
  const double slope = sit / sii;
  TapTempo out;
  out.bpm = 60.0 / slope;
  out.phase = mean_t - slope * mean_i;
  if (Status s = check_bpm(out.bpm, "the tapped tempo of"); !s) return s.error();
  return out;
}

}  // namespace ks
