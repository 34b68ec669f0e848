#pragma once
// The music of the desktop program, without any drawing: the track and its beats in the chosen
// section (core/workflow/music_dance.h, as synth --music finds them), its playback on the audio
// clock, the waveform the timeline draws, and the link that makes the viewport's transport show
// the music's time: what the user does to the transport (play, pause, scrub, speed, loop) goes
// to the playback, and the frame shown comes back from the audio clock.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/desktop/audio_clock.h"
#include "app/desktop/music_playback.h"
#include "core/audio/audio_track.h"
#include "core/base/result.h"
#include "core/workflow/music_dance.h"
#include "ui/transport.h"

namespace ks::desktop {

/// Which clock plays the music.
enum class MusicClockKind {
  /// The audio device's, or the silent steady clock when none opens.
  device,
  /// A silent clock stepped by the frame (screenshots).
  stepped,
};

/// The loudest sample (absolute) of each of `buckets` equal slices of `samples` between track
/// seconds [start, end) at `rate`: the waveform's outline. Empty slices give 0.
std::vector<float> waveform_peaks(const std::vector<float>& samples, int rate, double start,
                                  double end, int buckets);

/// The track, its beats and its playback.
class MusicPlayer {
 public:
  /// Waveform slices per second of the section.
  static constexpr int kPeaksPerSecond = 100;

  /// Reads `path`, finds its beats under `options` and gets ready to play the section from its
  /// start (paused until the transport plays). A track without beats to find is danced on a
  /// fixed 120 BPM grid, and notice() says so. On error nothing changes; the message names the
  /// file. `clock` chooses the clock.
  Status open(const std::string& path, const MusicDanceOptions& options,
              MusicClockKind clock = MusicClockKind::device);
  /// Finds the beats of the open track again under new options (section, tempo, meter,
  /// downbeat, cut times, warp); on error nothing changes.
  Status retime(const MusicDanceOptions& options);
  /// Stops and forgets the track.
  void close();
  /// True while a track is open.
  bool open() const { return track_ != nullptr; }

  /// Once per frame, after the user's input reached `transport` and instead of advancing it:
  /// the changes the user made go to the playback, then the transport shows the frame the music
  /// is at. `frame_seconds` moves a stepped clock.
  void follow(ui::Transport& transport, double frame_seconds);

  /// The track (null when none is open).
  const AudioTrack* track() const { return track_.get(); }
  /// The options the beats were found with.
  const MusicDanceOptions& options() const { return options_; }
  /// The beats in the section (valid while open()).
  const MusicTiming& timing() const { return timing_; }
  /// The waveform of the section, kPeaksPerSecond slices a second.
  const std::vector<float>& peaks() const { return peaks_; }
  /// Dance seconds (from the section's start) the music is at now.
  double dance_seconds() const;
  /// The clock (null when none is open).
  const AudioClock* clock() const { return clock_.get(); }
  /// What the user should read once about the track (no beats found, no audio device), or
  /// empty; each notice is given once.
  std::string take_notice();

 private:
  void start_playback();

  std::shared_ptr<const AudioTrack> track_;
  MusicDanceOptions options_;
  MusicTiming timing_;
  std::vector<float> peaks_;
  MusicClockKind clock_kind_ = MusicClockKind::device;
  std::string notice_;
  // What the transport showed after the last follow(), to tell the user's changes apart.
  struct Seen {
    bool playing = false;
    bool loop = true;
    double speed = 1.0;
    int frame = -1;
  } seen_;
  // Declared last, the clock (whose device callback reads the playback) goes first.
  std::unique_ptr<MusicPlayback> playback_;
  std::unique_ptr<AudioClock> clock_;
};

}  // namespace ks::desktop
