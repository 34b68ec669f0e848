#pragma once
// The music under the timeline's strip: the waveform of the section, the beat and bar grid, and
// a marker at every cut coloured by how far it falls from the nearest beat. The arithmetic
// (which beat is nearest, how a distance is judged) is here so that it is tested without a
// window; the drawing is in timeline_panel.cpp.

#include <span>
#include <vector>

namespace ks::ui {

/// What the music strip shows. Times are dance seconds (0 at the section's start); spans point
/// into the caller's data.
struct MusicStripView {
  /// The loudest sample of each equal slice of the section, in [0, 1].
  std::span<const float> peaks;
  /// Length of the section the peaks cover, seconds.
  double seconds = 0.0;
  /// Beat times, increasing.
  std::span<const double> beats;
  /// Bar (downbeat) times, increasing.
  std::span<const double> bars;
};

/// How a cut falls against the beats.
enum class BeatFit {
  /// Within one frame of a beat.
  on_beat,
  /// Within three frames.
  near,
  /// Further (or there are no beats).
  off,
};

/// Signed seconds from `time` to the nearest of `beats` (increasing): negative when the beat
/// comes first. Ties go to the earlier beat; with no beats, infinity.
double nearest_beat_offset(std::span<const double> beats, double time);

/// How a cut `offset` seconds from its nearest beat fits at `fps` frames a second (one frame
/// is on the beat, three are near).
BeatFit beat_fit(double offset, double fps);

}  // namespace ks::ui
