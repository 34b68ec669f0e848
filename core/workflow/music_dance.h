#pragma once
// Composing a dance on a piece of music, as both front ends do it (`kinesphere-cli synth
// --music`, `eval --music`): the track's beats in the chosen section, a dance by the composer
// (policy compose) that lasts as long as the section with its cuts on beats or bars, and its
// beat-synchronous time map (core/synthesis/beat_warp.h) from the baked dance's kinematic beats.
//
// Dance time 0 is the section's start; every time below is dance seconds unless it says track.

#include <optional>
#include <vector>

#include "core/analysis/candidates.h"
#include "core/audio/audio_track.h"
#include "core/audio/music_beats.h"
#include "core/base/result.h"
#include "core/graph/motion_graph.h"
#include "core/io/analysed_library.h"
#include "core/synthesis/beat_warp.h"
#include "core/synthesis/composition.h"
#include "core/synthesis/music_cuts.h"
#include "core/synthesis/policy.h"
#include "core/synthesis/transition_blend.h"

namespace ks {

/// Where the cuts of a dance on music may fall.
enum class CutOn {
  /// On any beat.
  beats,
  /// On the first beat of a bar.
  bars,
};

/// What the user chose about the music.
struct MusicDanceOptions {
  /// Tempo override, meter and downbeat (music_beats.h).
  MusicBeatOptions beats;
  /// Start of the section danced, track seconds (≥ 0).
  double section_start = 0.0;
  /// End of the section, track seconds (nothing: the track's end).
  std::optional<double> section_end;
  /// Beats or bars.
  CutOn cut_on = CutOn::beats;
  /// Largest relative change of the dance's speed, in [0, 0.5] (0: no warp).
  double warp = 0.15;
  /// Weight of the composer's rhythm term (MusicCuts::rhythm).
  double rhythm = 1.0;
};

/// The music as a dance is composed on it.
struct MusicTiming {
  /// The grid of the whole track.
  MusicBeats beats;
  /// Length of the track, seconds.
  double track_seconds = 0.0;
  /// The section, track seconds.
  double start = 0.0, end = 0.0;
  /// Beats within the section, dance seconds.
  std::vector<double> section_beats;
  /// Bars (downbeats) within the section, dance seconds.
  std::vector<double> section_bars;
  /// The cut times the composer is given (the beats or the bars) and the warp.
  MusicCuts cuts;
  /// Length of the section, seconds.
  double seconds() const { return end - start; }
};

/// The beats of `track` in the section asked. Fails with music_beats' message, for a section
/// outside the track or shorter than a second, a warp outside [0, 0.5], or a section holding
/// fewer than two cut times.
Result<MusicTiming> music_timing(const AudioTrack& track, const MusicDanceOptions& options);

/// A dance composed on music.
struct MusicDance {
  /// The dance, at its own (unwarped) timing.
  Composition composition;
  /// What the composer counted (cut_music_times: where each cut is played).
  PolicyStats stats;
  /// The dance baked and blended at its own timing.
  Clip baked;
  /// The time map from its own timing to the played one.
  TimeWarp warp;
  /// The kinematic beats the warp moved onto music beats.
  std::vector<TimePair> matched;
  /// Kinematic beats of the baked dance at its own timing, seconds.
  std::vector<double> kinematic;
  /// Each cut's time at the dance's own timing, seconds.
  std::vector<double> cut_source_times;
  /// Each cut's played time, seconds.
  std::vector<double> cut_times;
};

/// Composes on `timing` with `policy` (which must be compose; its music is set here) a dance
/// lasting the section (the last segment plays on, at its own speed, to the section's end or as
/// far as its clip goes), bakes it with `blend` and makes its time map. `library` must hold its
/// motions and joint maps.
Result<MusicDance> compose_to_music(const MotionGraph& graph, const AnalysedLibrary& library,
                                    PolicyOptions policy, const MusicTiming& timing,
                                    const BlendOptions& blend);

/// The dance as it is played: the baked dance through its time map.
Clip played_dance(const MusicDance& dance);

}  // namespace ks
