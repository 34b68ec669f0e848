#pragma once
// Where the music is at any moment of an audio clock, shared by the audio output (which renders
// the samples of each buffer from it) and the dance (whose time is read from it): both ask the
// same function of the same clock, so scrubbing, pausing, speed and loop cannot set them apart.
// The clock is the audio device's when one plays (audio_clock.h), else a silent one.

#include <memory>
#include <mutex>
#include <span>

#include "core/audio/audio_track.h"

namespace ks::desktop {

/// The play state of a track over a section [start, end) of it, as a function of a clock
/// (seconds). Thread-safe: the audio callback renders while the UI thread plays and seeks.
class MusicPlayback {
 public:
  /// Plays nothing (position 0, silent samples).
  MusicPlayback() = default;
  /// Plays `track` over [start, end) track seconds (clamped to the track), paused at `start`.
  MusicPlayback(std::shared_ptr<const AudioTrack> track, double start, double end);

  /// Plays from where it is at `clock`; at the end of the section without loop, from its start.
  void play(double clock);
  /// Stops where it is at `clock`.
  void pause(double clock);
  /// Moves to `track_seconds` (clamped to the section) at `clock`, keeping play or pause.
  void seek(double track_seconds, double clock);
  /// Sets the speed factor (clamped to [0.05, 4]) from `clock` on.
  void set_speed(double speed, double clock);
  /// Turns looping over the section on or off from `clock` on.
  void set_loop(bool loop, double clock);

  /// Track seconds heard at `clock` (not before the last change).
  double position(double clock) const;
  /// True while the music plays at `clock` (false once it reached the end without loop).
  bool playing(double clock) const;
  /// Fills `out` with the mono samples heard from `clock` on, one every 1 / `rate` seconds of
  /// the clock (linear between the track's samples; speed changes the pitch, as a tape does);
  /// silence while paused.
  void render(std::span<float> out, int rate, double clock) const;

  /// Start of the section, track seconds.
  double start() const { return start_; }
  /// End of the section, track seconds.
  double end() const { return end_; }
  /// The track (null for none).
  const AudioTrack* track() const { return track_.get(); }

 private:
  struct Anchor {
    double clock = 0.0;     // the clock at the last change
    double position = 0.0;  // track seconds then
    double speed = 1.0;
    bool playing = false;
    bool loop = true;
  };
  double position_at(const Anchor& a, double clock) const;
  void re_anchor(double clock);

  std::shared_ptr<const AudioTrack> track_;
  double start_ = 0.0, end_ = 0.0;
  mutable std::mutex mutex_;
  Anchor anchor_;
};

}  // namespace ks::desktop
