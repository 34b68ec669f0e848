#pragma once
// How well dances composed on music move to it (`eval --music`, and synth's report): the Beat
// Align Score (core/eval/beat_alignment.h, σ = 0.05 s) of the dance as played (warped), of the
// same dance at its own timing, and of the library's own clips played from the section's start
// (the baseline), and the share of cuts within one frame of a cut time.

#include <span>

#include "core/base/result.h"
#include "core/io/analysed_library.h"
#include "core/workflow/music_dance.h"

namespace ks {

/// The music figures of one dance.
struct MusicScores {
  /// BAS of the dance as played.
  double bas = 0.0;
  /// BAS of the same dance at its own (unwarped) timing.
  double bas_unwarped = 0.0;
  /// Share of its cuts within one frame (1/30 s) of a beat (or bar, with cuts on bars).
  double cuts_on_beat_share = 0.0;
  /// Kinematic beats of the dance as played.
  int kinematic_beats = 0;
};

/// The figures of `dance`, composed on `timing` from `library` (its joint maps read).
Result<MusicScores> music_scores(const MusicDance& dance, const MusicTiming& timing,
                                 const AnalysedLibrary& library);

/// The library's baseline: the BAS of all its clips' kinematic beats within the section's length,
/// each clip played from the section's start, pooled over the clips (every beat counts once).
Result<double> library_bas(std::span<const CanonicalMotion> clips, const MusicTiming& timing);

}  // namespace ks
