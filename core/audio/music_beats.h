#pragma once
// The beat grid of a track as a user asks for it: the tracked beats, or a fixed tempo (given
// or tapped) when the user overrides it or the track has no beat to find; with the meter and
// the downbeat the user chose. The command line and the desktop program both call this.

#include <optional>
#include <string>

#include "core/audio/audio_track.h"
#include "core/audio/beat_grid.h"
#include "core/audio/beat_tracking.h"
#include "core/base/result.h"

namespace ks {

/// What the user chose about the beats of a track.
struct MusicBeatOptions {
  /// A tempo given or tapped: a fixed grid at it instead of the tracked beats (nothing: track).
  std::optional<double> bpm;
  /// Beats per bar.
  int beats_per_bar = kDefaultBeatsPerBar;
  /// A downbeat time, seconds. With tracked beats the beat nearest it starts a bar (nothing:
  /// the first beat); for a fixed grid it is the grid's phase (nothing: the phase that best
  /// fits the tracked beats, or 0 when the track has none).
  std::optional<double> downbeat;
  /// How beats are tracked.
  BeatTrackingOptions tracking;
};

/// The grid of a track and what tracking found.
struct MusicBeats {
  /// The beats and bars to compose on.
  BeatGrid grid;
  /// What beat tracking found, when it succeeded.
  std::optional<BeatTrack> tracked;
  /// Why tracking failed, when a fixed grid was used without tracked beats ("" otherwise).
  std::string tracking_problem;
};

/// The grid of `track` under the user's choices. Without a tempo, a track whose beats cannot
/// be found fails with tracking's one-line message; with one, the fixed grid is made whatever
/// tracking found (and only its phase is fitted to the tracked beats).
Result<MusicBeats> music_beats(const AudioTrack& track, const MusicBeatOptions& options);

}  // namespace ks
