#pragma once
// Click tracks: a short tone at given times. The exact beats of the tests are made so (the
// project ships no recorded audio of its own), and so is a metronome a user can hear a fixed
// grid or the found beats with.

#include <span>
#include <vector>

namespace ks {

/// The sound of one click.
struct ClickSound {
  /// Tone frequency, Hz.
  double frequency = 1000.0;
  /// Peak amplitude (the tone starts at its peak envelope and decays).
  double amplitude = 0.8;
  /// Time constant of the exponential decay, seconds.
  double decay = 0.005;
  /// Length of one click, seconds (it is cut there).
  double length = 0.03;
};

/// `seconds` of mono audio at `sample_rate` with one click starting at each of `times`
/// (seconds; times outside the track are skipped; overlapping clicks add). A non-positive rate
/// or length gives an empty track.
std::vector<float> click_track(std::span<const double> times, double seconds, int sample_rate,
                               const ClickSound& sound = {});

/// The times of a steady beat: first, first + 60 / bpm, ... while below `until` (empty unless
/// bpm is in (0, 1000] and first and until are finite).
std::vector<double> steady_beats(double first, double bpm, double until);

}  // namespace ks
