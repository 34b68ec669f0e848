#pragma once
// The music a dance is composed on, as the composer (policy `compose`) reads it: the times, in
// dance seconds, where a cut may fall (the beats or the bars of the chosen section), and how far
// beat-synchronous warping (beat_warp.h) may stretch the dance's timing to reach them.
//
// A segment that plays L frames from warped dance time T may end on a beat b when b lies in
// [T + (1 − r)·L/30, T + (1 + r)·L/30], r = warp / 3: the cut is then placed exactly on b and the
// dance's time map runs from cut to cut at a mean slope within ±warp/3, which leaves the smooth
// map (a C¹ monotone cubic through every cut) room to keep its slope within ±warp everywhere
// (beat_warp.h). Without warping (warp 0) a cut may fall within one frame of a beat, and stays
// where it is.

#include <cstdint>
#include <span>
#include <vector>

namespace ks {

/// Allowed cut times of a dance composed on music.
struct MusicCuts {
  /// Times, dance seconds, increasing, at which a cut may fall (beats or bars).
  std::vector<double> times;
  /// Largest relative change of the dance's speed the warp may make, in [0, 0.5] (0: no warp).
  double warp = 0.15;
  /// Every beat, dance seconds, increasing (what the rhythm term matches kinematic beats to).
  std::vector<double> beats;
  /// Weight of the rhythm term: 1 − the Beat Align Score of the segment's own kinematic beats
  /// played from its start to its end (a straight map), so the composer prefers segments that
  /// move in time with the music before the warp does the rest (≥ 0; 0 off).
  double rhythm = 1.0;
};

/// Where a segment's end lands on the music.
struct MusicCutLanding {
  /// Index in MusicCuts::times of the cut time it lands on, or −1 when none is in reach.
  int32_t index = -1;
  /// Warped dance time of the segment's end, seconds (the cut time when on one, else the
  /// unwarped end).
  double time = 0.0;
};

/// The cut time reachable by a segment of `frames` frames (at 30 fps) starting at warped dance
/// time `start`: the one nearest its unwarped end within the window of the header comment (the
/// earlier of two equally near), or index −1 with the unwarped end.
MusicCutLanding land_on_music(const MusicCuts& music, double start, int64_t frames);

/// The Beat Align Score (σ = 0.05 s) of kinematic beats at `frames` (30 fps frames of a segment
/// whose first frame is `first` and which plays `length` frames) played on a straight map from
/// `start` to `end` seconds, against `music.beats`; without kinematic beats, what a beat at a
/// random time scores, σ√(2π) / the mean beat period; 1 with fewer than two music beats.
double segment_rhythm(const MusicCuts& music, std::span<const int32_t> frames, int32_t first,
                      int32_t length, double start, double end);

}  // namespace ks
