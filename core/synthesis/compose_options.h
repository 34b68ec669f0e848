#pragma once
// The objective of the `compose` policy (policy.h) and its search settings, as plain values.
//
// At each cut the composer pays, for the segment just played and the transition that ends it:
//   style     × the style distance of the destination window to the plan's current target: its
//               rank among all library windows by S to the target (0 the closest, 1 the
//               farthest), so the term means the same on any library whatever the spread of S;
//               S of the styles as they are, or of movement-normalised ones (`style_target`);
//   replay    × the share of the segment's frames, and of the first min_segment frames the cut
//               lands on, that replay (clip, frame)s the dance already played, each weighted by
//               how recently: 1 within `memory_seconds`, falling linearly to 0 over the next
//               `memory_seconds`;
//   reuse     × the times this transition, or one leaving and landing within
//               `reuse_frames` of it, was already taken, each weighted by
//               exp(−Δt / reuse_memory_seconds) of the dance time since;
//   cut       × (1 − P) / (1 − T_MG): the posture mismatch at the cut, 0 for a perfect match and
//               1 at the threshold;
//   match     × (1 − S) / (1 − T_LMA): the style mismatch at the cut, S between the two windows
//               the transition joins (the LMA graphs' own criterion), 0 for a perfect match and
//               1 at the threshold; off on mg unless style_aware (then with T_LMA's default);
//   velocity  × how far the largest velocity change at the cut (the frames either side of it,
//               the destination placed by the transition's alignment) exceeds the source clip's
//               own 95th percentile p: 0 up to p, 1 − p / jump above it (½ at twice p);
//   and a fixed 10 when the segment, or the min_segment frames it lands on, holds a run of more
//   than `long_replay_seconds` played within the last `long_replay_window_seconds` (a phrase the
//   viewer sees again): more than any mix of the other terms, so only an unavoidable one is taken,
//   and counted (PolicyStats::long_replays);
//   length    × how far the segment's length lies outside [min_interval, max_interval], as a
//               share of that bound (so segments stay near the three seconds the app promises
//               unless every nearer cut would replay);
//   and a fixed 20 per cut still needed to reach the plan's next must-appear clip or passage
//   while it is being pursued (compose_must.h): a hard constraint, so it outweighs everything
//   else, long replays included.
// The defaults weigh the farthest style at 1 and the three cut terms at half (a rough cut is
// worse than a plain one but better than a loop); a replayed segment and a reused transition
// weigh 2: the smallest of the novelty weights 1, 2 and 4 at which the composer on Bandai-1's
// LMA MG takes ≥ 90 % distinct transitions and replays ≤ 5 % of its frames within a minute. They
// were chosen on those label-free figures, never on a library's style labels.

#include <cstdint>
#include <string>

namespace ks {

/// Weights of the composer's cost terms (each ≥ 0).
struct ComposeWeights {
  /// Style distance of the destination to the plan's target (rank of S).
  double style = 1.0;
  /// Replayed share of the segment (recency-weighted).
  double replay = 2.0;
  /// Earlier uses of the same (or a nearby) transition (recency-weighted).
  double reuse = 2.0;
  /// Posture mismatch at the cut, (1 − P) / (1 − T_MG).
  double cut = 0.5;
  /// Style mismatch at the cut, (1 − S) / (1 − T_LMA).
  double match = 0.5;
  /// Velocity change at the cut beyond the source clip's 95th percentile (1 − p95 / change).
  double velocity = 0.5;
  /// Segment length outside [min_interval, max_interval], as a share of the bound.
  double length = 0.2;
  /// Whether both weigh every term alike.
  bool operator==(const ComposeWeights&) const = default;
};

/// What the style term measures the distance to a target in.
enum class StyleTargetSpace {
  /// S between the target's mean style and each window's style vectors (LMA_SPEC §8 as is).
  mean,
  /// S between movement-normalised styles (core/analysis/style_residual.h): the target's and
  /// each window's style with the mean style of its clip's K nearest clips subtracted, so that
  /// the target is the quality that sets its clip apart from clips that move like it.
  residual,
};

/// The option's name on the command line and in reports ("mean", "residual").
inline const char* style_target_name(StyleTargetSpace space) {
  return space == StyleTargetSpace::residual ? "residual" : "mean";
}

/// The composer's search and memory.
struct ComposeOptions {
  /// Weights of the objective.
  ComposeWeights weights;
  /// Replays of frames played less than this long ago count fully, seconds (> 0); the weight
  /// then falls linearly to 0 over the same time again.
  double memory_seconds = 60.0;
  /// Time constant of the reuse weight, seconds (> 0).
  double reuse_memory_seconds = 600.0;
  /// Transitions whose source and destination frames both lie within this many frames of an
  /// earlier one's (same clips) count as a reuse of it (≥ 0).
  int reuse_frames = 5;
  /// A replayed run longer than this, seconds, counts as a long replay (> 0).
  double long_replay_seconds = 2.0;
  /// ... when its frames were played within this many seconds (> 0).
  double long_replay_window_seconds = 30.0;
  /// Cuts searched ahead before the first of them is kept (≥ 1).
  int horizon = 3;
  /// Longest segment, frames (≥ max_interval).
  int max_segment = 300;
  /// On a posture-only graph (mg), weigh style too. Off by default, so MG stays the paper's
  /// posture-only baseline.
  bool style_aware = false;
  /// A target counts as reached once a cut lands on a window among this share of the library's
  /// windows closest to it (in (0, 1]).
  double reach_share = 0.1;
  /// What the style term and the reach of a target are measured in: movement-normalised by
  /// default (its K is a fixed rule, and on Bandai-1 it keeps every label-free figure within the
  /// composer's bounds, docs/EVALUATION.md); `mean` is the composer before it.
  StyleTargetSpace style_target = StyleTargetSpace::residual;
  /// Whether both search the same way.
  bool operator==(const ComposeOptions&) const = default;
};

/// The cost terms of one cut, unweighted (what the alternatives table and reports show).
struct ComposeCutTerms {
  /// Rank distance of the destination window to the target, in [0, 1].
  double style = 0.0;
  /// Recency-weighted replayed share of the segment before the cut, in [0, 1].
  double replay = 0.0;
  /// Recency-weighted count of earlier uses of the transition.
  double reuse = 0.0;
  /// (1 − P) / (1 − T_MG).
  double cut = 0.0;
  /// (1 − S) / (1 − T_LMA), S of the two windows the transition joins (0 when not weighed).
  double match = 0.0;
  /// Velocity change beyond the source clip's 95th percentile, 1 − p95 / change, in [0, 1).
  double velocity = 0.0;
  /// Segment length outside [min_interval, max_interval], as a share of the bound.
  double length = 0.0;
  /// Whether the segment or its landing replays a long run played shortly before.
  bool long_replay = false;
  /// Cuts still needed from the destination to the plan's next must-appear clip or passage, when
  /// the composer is pursuing one (0 otherwise).
  double must = 0.0;
  /// On music: 1 when the cut reaches no music cut time (music_cuts.h), 0 otherwise.
  double beat = 0.0;
  /// On music: 1 − the Beat Align Score of the segment's kinematic beats on its straight map.
  double rhythm = 0.0;
  /// The weighted sum the composer minimised (over its horizon, this cut's share).
  double total = 0.0;
};

/// When the dance reached one target of the style schedule.
struct TargetReach {
  /// The target's name (StyleTarget::name).
  std::string name;
  /// Dance frame from which the target holds.
  int64_t begin = 0;
  /// Dance frames it holds.
  int64_t frames = 0;
  /// Dance frame of the first cut landing among the windows closest to it, or −1 if none did.
  int64_t reached = -1;
  /// Whether it was reached within the first quarter of its time.
  bool on_time() const { return reached >= 0 && reached - begin <= frames / 4; }
};

}  // namespace ks
