#pragma once
// The clock the music and the dance follow. With an audio device it is the device's own clock
// (PortAudio: the samples it has played, placed by the time each buffer reaches the speaker),
// so the dance cannot drift from what is heard; without one (CI, a remote machine) it is a
// silent clock on the steady clock, and the program says so once. Screenshots step a clock by
// the frame so that they show the same moment on any machine.

#include <chrono>
#include <memory>
#include <string>

#include "app/desktop/music_playback.h"

namespace ks::desktop {

/// Seconds of playing time, from 0 when the clock starts.
class AudioClock {
 public:
  virtual ~AudioClock() = default;
  /// The clock now, seconds.
  virtual double seconds() const = 0;
  /// True when an audio device keeps the time (and plays the samples).
  virtual bool on_device() const = 0;
  /// What keeps the time, in a few words for the user ("audio device: default (ALSA)").
  virtual const std::string& description() const = 0;
  /// Moves a stepped clock on by `seconds` (the others follow their own time).
  virtual void step(double /*seconds*/) {}
};

/// The silent clock: the steady clock since it was made.
class SilentClock : public AudioClock {
 public:
  /// Starts at 0 now; `why` says why there is no device (it goes into the description).
  explicit SilentClock(const std::string& why);
  double seconds() const override;
  bool on_device() const override { return false; }
  const std::string& description() const override { return description_; }

 private:
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::string description_;
};

/// A silent clock that moves only when stepped (the screenshot's fixed frame time).
class SteppedClock : public AudioClock {
 public:
  double seconds() const override { return seconds_; }
  bool on_device() const override { return false; }
  const std::string& description() const override { return description_; }
  void step(double seconds) override { seconds_ += seconds; }

 private:
  double seconds_ = 0.0;
  std::string description_ = "no audio device: a silent clock stepped by the frame";
};

/// Opens the default output device playing `playback` (which must outlive the clock) at its
/// track's sample rate; when none opens, a silent clock whose description says why.
std::unique_ptr<AudioClock> open_audio_clock(const MusicPlayback& playback);

}  // namespace ks::desktop
