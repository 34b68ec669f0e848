#pragma once
// Beats and bars, what a dance is composed on: from tracked beats, from a fixed BPM, or from a
// tempo the user taps. Bars come from a meter (beats per bar, 4 by default) and a downbeat the
// user can move; the beats before the first downbeat are a pickup.

#include <span>
#include <vector>

#include "core/base/result.h"

namespace ks {

/// Beats per bar of the common meter (4/4).
inline constexpr int kDefaultBeatsPerBar = 4;
/// Tempi a grid may have, beats per minute.
inline constexpr double kMinBpm = 20.0;
/// Tempi a grid may have, beats per minute.
inline constexpr double kMaxBpm = 400.0;

/// The beats and bars of a piece.
struct BeatGrid {
  /// Tempo, beats per minute.
  double bpm = 0.0;
  /// Beats per bar.
  int beats_per_bar = kDefaultBeatsPerBar;
  /// Beat times, seconds, increasing.
  std::vector<double> beats;
  /// Index in `beats` of the first downbeat (the beats before it are a pickup).
  int first_downbeat = 0;
  /// Downbeat times (every beats_per_bar-th beat from first_downbeat), seconds.
  std::vector<double> bars;
  /// True for a grid at a fixed tempo, false for tracked beats.
  bool fixed = false;
};

/// The grid of tracked beats: the beat nearest `downbeat` (seconds; the earlier of two equally
/// near) starts a bar, and bars follow every `beats_per_bar` beats both ways. The tempo is
/// 60 / steady_period of the intervals. Fails for fewer than two beats, beats that are not
/// finite and increasing, or beats_per_bar outside [1, 16].
Result<BeatGrid> beat_grid(std::vector<double> beats, int beats_per_bar, double downbeat);

/// A fixed grid over [0, seconds): beats at phase + k · 60 / bpm, and a downbeat at `phase`.
/// Fails for a tempo outside [kMinBpm, kMaxBpm], a non-finite phase, a length that is not
/// positive or over a day, fewer than two beats, or beats_per_bar outside [1, 16].
Result<BeatGrid> fixed_grid(double bpm, double phase, double seconds, int beats_per_bar);

/// The phase in [0, 60 / bpm) of a grid at `bpm` that best fits `beats`: their circular mean
/// modulo the period (0 without beats or for a tempo that is not positive).
double fitted_phase(std::span<const double> beats, double bpm);

/// A tempo tapped by the user.
struct TapTempo {
  /// Beats per minute: 60 / the slope of the least-squares line through (tap index, time).
  double bpm = 0.0;
  /// The time of the first tap on that line, seconds.
  double phase = 0.0;
};

/// The tempo of tap times (seconds, increasing). Fails for fewer than two taps, taps that are
/// not finite and increasing, or a tempo outside [kMinBpm, kMaxBpm].
Result<TapTempo> tap_tempo(std::span<const double> taps);

}  // namespace ks
