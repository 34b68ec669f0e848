#pragma once
// Tempo and beats of a track, found with aubio's beat tracker, and the checks that say when a
// track has no beat to find: too quiet, or an onset strength with no periodicity (noise, a held
// tone, random hits). A track that fails them can still be composed to with a fixed BPM grid
// (beat_grid.h).
//
// The tracker runs on hops of about 3 ms (128 samples at 44.1 or 48 kHz), so a beat is placed
// within a few milliseconds of its onset; it needs about 1.5 s of music before its first beat
// and about 7 s to follow a change of tempo.

#include <span>
#include <vector>

#include "core/audio/audio_track.h"
#include "core/base/result.h"

namespace ks {

/// Choices of beat tracking; the defaults suit music and click tracks alike.
struct BeatTrackingOptions {
  /// A track whose peak level is below this (dBFS) is too quiet for beats.
  double min_peak_db = -60.0;
  /// Beats are trusted when the onset strength's periodicity reaches this: the highest peak of
  /// its normalised autocorrelation at lags of 0.25–1.5 s (240–40 BPM). Click tracks score
  /// about 0.9, recorded music 0.3–0.45, noise and random hits below 0.06.
  double min_periodicity = 0.15;
  /// Fills in the beats before the tracker's first at the period of the first beats found.
  bool extend_to_start = true;
};

/// The beats of a track.
struct BeatTrack {
  /// Tempo: 60 / the steady period of the intervals between the tracker's beats.
  double bpm = 0.0;
  /// Beat times in seconds, increasing.
  std::vector<double> beats;
  /// How many of the first beats were filled in before the tracker's first.
  int filled_in = 0;
  /// The onset strength's periodicity (see BeatTrackingOptions::min_periodicity).
  double periodicity = 0.0;
  /// Peak level of the track, dBFS (−inf for silence).
  double peak_db = 0.0;
  /// Length of the track, seconds.
  double seconds = 0.0;
};

/// Finds the tempo and the beats of `track`. Fails with one line naming the track when it has
/// no samples, is too quiet, has no periodic onsets or yields fewer than four beats; each
/// message says that a fixed BPM grid still works.
Result<BeatTrack> track_beats(const AudioTrack& track, const BeatTrackingOptions& options = {});

/// The steady period of a list of intervals: the mean of those within 10 % of their median
/// (tempo changes and a missed or doubled beat do not pull it). 0 for no intervals.
double steady_period(std::span<const double> intervals);

/// The highest normalised autocorrelation of `onsets` (one value per frame, `frame_rate`
/// frames a second) at lags of [min_lag, max_lag] seconds, after removing its mean: 1 for a
/// perfectly periodic signal, about 0 for noise; 0 for a constant or too short signal.
double periodicity(std::span<const double> onsets, double frame_rate, double min_lag,
                   double max_lag);

}  // namespace ks
