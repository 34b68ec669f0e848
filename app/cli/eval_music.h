#pragma once
// kinesphere-cli eval --music TRACK: each method's graph composes `runs` dances on the track
// (policy compose, seeds seed … seed + runs − 1, each lasting the track or its section), and the
// report gives each method's mean Beat Align Score as played (warped), at the dances' own timing,
// the library's own clips played against the same track (the baseline), and the share of cuts
// within one frame of a beat; with the tempo, beat count, length, σ and frame rate.

#include <array>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli/synth_music.h"
#include "core/base/result.h"
#include "core/eval/evaluation.h"
#include "core/io/analysed_library.h"
#include "core/synthesis/policy.h"

namespace ks::cli {

/// One method's figures on the music, means over its runs.
struct MusicMethodFigures {
  /// BAS of the dances as played.
  double bas = 0.0;
  /// BAS of the same dances at their own timing.
  double bas_unwarped = 0.0;
  /// Share of cuts within one frame of a beat (or bar).
  double cuts_on_beat_share = 0.0;
  /// Each run's BAS as played.
  std::vector<double> runs;
};

/// What eval --music measured.
struct EvalMusic {
  /// The track and its section.
  MusicTiming timing;
  /// The baseline: the library's clips against the track.
  double bas_library = 0.0;
  /// Per method, in kEvaluationMethods order (method_count of them).
  std::array<MusicMethodFigures, 3> methods{};
};

/// Composes the runs on every method of `ev` (its graph at `params`, transitions only between
/// clips of one skeleton, as synth walks it) and scores them. `policy` must be compose with its
/// guide set.
Result<EvalMusic> evaluate_music(const MusicRequest& request, const Evaluation& ev,
                                 const AnalysedLibrary& library, const GraphParams& params,
                                 const PolicyOptions& policy, int64_t runs, int64_t seed,
                                 const BlendOptions& blend);

/// The top-level "music" block: track, section, bpm, beats, seconds, sigma, fps, cut_on, warp.
nlohmann::ordered_json eval_music_json(const MusicRequest& request, const EvalMusic& music);

/// A method's "music" block: bas, bas_unwarped, bas_library, cuts_on_beat_share, run_bas.
nlohmann::ordered_json method_music_json(const EvalMusic& music, int method);

}  // namespace ks::cli
