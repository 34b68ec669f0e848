#pragma once
// Policies that walk a built Motion Graph into a Composition. All are seeded and reproducible:
// the same graph, table, options and seed give the same dance on every platform (std::mt19937_64
// is fully specified; the bounded draws below are our own, not the library's distributions).
//
// highest (LMA_SPEC §10.2, [S17] §5.3): start at a random kept frame of a random clip; after
// every 80–100 frames (uniform integer, seeded) take the best kept transition to another clip
// (MG by P, LMA MG by S) out of the forced frame, or, when it has none, out of the first later
// frame that has one (C-43). Anti-cycle rule: targets whose clip is among the clips of the last
// K segments (K = avoid_recent, the current one included) are skipped; the number of forced
// transitions whose best target was skipped is reported. When the clip's kept run ends before a
// usable transition (common with clips shorter than a few intervals), the dance plays as long
// as it can: the best usable transition of the latest frame before the run's end that has one;
// when every other-clip target is recent, the latest other-clip one; as a last resort, a
// transition inside the clip. Each fallback is counted.
//
// random: the same schedule, but among the usable transitions of the next `lookahead` frames
// from the forced frame the choice is random with weight 1 / (1 + times that transition was
// already taken in the dance), so the walk favours less-visited edges. When that window has no
// usable transition, highest's fallbacks apply.
//
// example ([S17] §5.4, LMA_SPEC §10.3, C-44): follows an example clip (style_guide.h). The dance
// starts at the kept library frame whose window is most similar to the example's first window
// (within start_clip when one is given; start_frame, when given, wins). At each forced time the
// candidates are the usable transitions of the `lookahead` frames from the forced frame (with
// lookahead 1, exactly highest's frames: the first frame at or after the forced one that has a
// usable transition), then, when there are none, highest's fallbacks; the one taken is the one
// whose destination window is most similar to the example's window matched with that dance frame
// (StyleGuide::example_frame: dance frame t is example anchor 17 + t): S with the graph's weights
// for the LMA methods, P for mg.
//
// global: a beam search over whole dances with the same schedule (the interval draws are shared
// by every beam state), candidates and anti-cycle rule as example, minimising the accumulated
// style drift Σ (1 − S(reference, destination window)); the reference is the dance's first
// window, or the example's window at the transition's dance frame when the guide has an
// example. Drift is always measured in style space (S with the graph's weights), for mg too.
// Each state expands into one child per destination clip (its cheapest option, the earliest on
// ties), so timing variants of one move do not crowd the beam. States that share their future (same
// segment start, dance frame and last avoid_recent clips) are merged, keeping the cheaper; ties are
// broken by generation order, so the search is deterministic. The start is chosen as for example
// when the guide has an example, else as for highest.
//
// Minimum segment length (every policy; min_segment frames, 30 = 1 s by default): no segment of a
// dance is shorter, the first and the last included. A transition may leave a segment only from a
// frame at least min_segment − 1 frames after the segment's first frame, and may land only where
// a segment may start: on a frame whose kept run plays min_segment frames and then offers such a
// transition again, and so on (segment_rule.h computes these frames once per walk, so a walk that
// started on one never runs into a dead end). The schedule's forced frame, the look-ahead window
// and every fallback above search only those frames and transitions; the last segment plays
// max(interval, min_segment) frames, within its kept run. Starts are drawn among those frames
// too; a start given that is not one, or a graph without any, is an error naming the clip and
// frame or the length to lower. With min_segment 1 every kept frame qualifies and the walks are
// exactly those without the rule.
//
// Novelty memory (highest and random; off unless options.novelty_memory > 0, so the paper's walks
// are unchanged): a transition whose landing, the first min_segment frames the segment it starts
// plays, holds a (clip, frame) the dance played at most novelty_memory dance frames before the
// frame the transition leaves from is avoided as a transition into a recent clip is: highest
// takes the best transition that neither rule avoids (searching later frames for one as above),
// random draws only among those, and when there is none the fallbacks above apply (the latest
// frame of the kept run with one; when every candidate is avoided, the latest frame with any,
// counted as a recent fallback).
// highest counts the better transitions it skipped for the memory alone (novelty_skips). It keeps
// the walk from cutting back into a phrase it has just played, which the anti-cycle rule (by
// clip) cannot see on a library of few clips or with in-clip transitions.
//
// A plan (options.plan) with `allowed` flags restricts every policy: the dance never starts in or
// transitions to a clip the plan excludes (the rule above counts only allowed clips). With
// same_clip set, transitions inside the segment's own clip are candidates like any other (the
// paper's protocol, [S17] §5.3); otherwise they are only the last fallback.
//
// compose (the default of `synth`): a receding-horizon beam search (policy_compose.cpp) that
// minimises the documented objective of compose_options.h: the style distance to the plan's
// target (the start clip's own mean style without a plan), replays of recently played frames,
// reuse of transitions, the posture mismatch and velocity change at each cut, and segment lengths
// far from [min_interval, max_interval]. Segments are min_segment … compose.max_segment frames;
// transitions go to allowed clips (the same clip too: a small library has few others), landing
// where a segment may start under the rule above. It starts as highest does. On mg the style term
// is off unless compose.style_aware is set. It plays the plan's must-appear clips and passages in
// plan order, spread over the dance (compose_must.h), and fails, naming the one, when it cannot.
// On music (options.music) it tracks the warped dance time of every searched segment and places
// each cut on a beat (or bar) within the warp's reach (music_cuts.h).

#include <cstdint>
#include <string>
#include <vector>

#include "core/analysis/candidates.h"
#include "core/base/result.h"
#include "core/graph/motion_graph.h"
#include "core/synthesis/compose_options.h"
#include "core/synthesis/composition.h"
#include "core/synthesis/music_cuts.h"
#include "core/synthesis/plan.h"
#include "core/synthesis/seeded_random.h"
#include "core/synthesis/style_guide.h"

namespace ks {

/// The selection rule.
enum class PolicyKind {
  /// Best-scoring transition at each forced time ([S17] §5.3).
  highest,
  /// Random walk favouring less-visited transitions.
  random,
  /// Follows an example clip: destination most similar to the example's current window.
  example,
  /// Beam search minimising the accumulated style drift of the whole dance.
  global,
  /// The composer: holds the plan's style targets without replaying itself, with smooth cuts.
  compose,
};

/// The policy's name as used on the command line ("highest", "random", "example", "global").
const char* policy_name(PolicyKind kind);
/// Parses a policy name; an Error lists the accepted names.
Result<PolicyKind> parse_policy(const std::string& name);

/// What a policy does.
struct PolicyOptions {
  /// The selection rule.
  PolicyKind kind = PolicyKind::highest;
  /// Seed of the random generator (start frame, intervals, random choices).
  uint64_t seed = 1;
  /// Shortest interval between transitions, frames (≥ 1).
  int min_interval = 80;
  /// Longest interval between transitions, frames (≥ min_interval).
  int max_interval = 100;
  /// K of the anti-cycle rule: targets in the clips of the last K segments are avoided (0 off).
  int avoid_recent = 3;
  /// For random, example and global: how many frames from the forced frame on are candidates
  /// (≥ 1).
  int lookahead = 30;
  /// For global: how many partial dances the beam keeps per transition (≥ 1).
  int beam_width = 16;
  /// Guidance data of example and global (not owned; must outlive the call). Those two policies
  /// fail without it; the others ignore it.
  const StyleGuide* guide = nullptr;
  /// Start clip, or −1 for a random clip with kept frames.
  int32_t start_clip = -1;
  /// Start frame (must be kept), or −1 for a random kept frame of the start clip.
  int32_t start_frame = -1;
  /// Shortest segment of the dance, frames (≥ 1; 30 is one second): see the header comment.
  int min_segment = 30;
  /// Whether transitions inside the segment's own clip are candidates like any other (otherwise
  /// only the last fallback).
  bool same_clip = false;
  /// For highest and random: the novelty memory, dance frames (≥ 0; 0 off): see the header
  /// comment.
  int novelty_memory = 0;
  /// For compose: its objective and search.
  ComposeOptions compose;
  /// The choreographer's plan (not owned; must outlive the call), or null for none; its `allowed`
  /// flags restrict where every policy starts and which clips it enters, and compose follows the
  /// rest of it.
  const ComposePlan* plan = nullptr;
  /// For compose: the music the dance is composed on (not owned; must outlive the call), or null
  /// for none. Each cut then falls on one of its cut times when one is in reach (music_cuts.h),
  /// at a fixed cost of 15 per cut that is not: more than a long replay, less than a must.
  const MusicCuts* music = nullptr;
};

/// Checks the options (intervals, K, lookahead, beam width, minimum segment length, a guide for
/// the guided policies; the start, the plan and the guide's contents are checked against the
/// graph later).
Status validate_policy_options(const PolicyOptions& options);

/// Counters of one policy run.
struct PolicyStats {
  /// Transitions taken.
  int64_t transitions = 0;
  /// Transitions whose best-scoring target was skipped by the anti-cycle rule (example: best by
  /// similarity to the example; not counted by global, which ranks whole dances).
  int64_t recent_skips = 0;
  /// Transitions taken before the forced frame because the clip's kept run ended first (or, for
  /// random, because the look-ahead window had no usable transition).
  int64_t early_takes = 0;
  /// Transitions to a recent clip because no other clip was reachable from the segment (or, with
  /// the novelty memory, to an avoided landing because every candidate was avoided).
  int64_t recent_fallbacks = 0;
  /// For highest: transitions whose best target not in a recent clip was skipped by the novelty
  /// memory.
  int64_t novelty_skips = 0;
  /// Transitions inside the same clip because no other clip was reachable from the segment.
  int64_t same_clip_fallbacks = 0;
  /// For example, and global with an example: the example anchor frame each transition of this
  /// run was matched with (StyleGuide::example_frame of the transition's dance frame), one
  /// per transition in order; empty otherwise.
  std::vector<int32_t> example_frames;
  /// For example and global: per transition of this run, the similarity it was chosen by (example:
  /// S or P to the example window; global: S to the reference window).
  std::vector<double> guide_scores;
  /// For global: accumulated style drift Σ (1 − S) of this run's transitions.
  double total_drift = 0.0;
  /// For compose: transitions whose segment or landing replays a run of more than
  /// compose.long_replay_seconds played within compose.long_replay_window_seconds (when every
  /// path the composer saw did).
  int64_t long_replays = 0;
  /// For compose: the cost terms of each transition of this run, in order.
  std::vector<ComposeCutTerms> cut_terms;
  /// For compose: when each target of the style schedule was reached (one entry per target that
  /// began during this run).
  std::vector<TargetReach> targets;
  /// For compose: the dance frame at which each of the plan's must-appear clips and passages
  /// begins playing, in plan order (the ones this run played).
  std::vector<int64_t> must_starts;
  /// For compose on music: the warped dance time of each cut of this run, seconds, in order (a
  /// music cut time, or the unwarped end of a segment that reached none).
  std::vector<double> cut_music_times;
  /// For compose on music: cuts of this run that reached no music cut time.
  int64_t cuts_off_music = 0;
};

/// Walks `graph` from a start frame and takes `transitions` transitions; the dance ends one
/// interval into the last segment (or at the end of its kept run). `table` is the candidate
/// table the graph was built from (for each transition's alignment).
Result<Composition> compose(const MotionGraph& graph, const CandidateTable& table,
                            const PolicyOptions& options, int transitions,
                            PolicyStats* stats = nullptr);

/// Continues `composition` (whose last segment must start on a kept frame) by `transitions`
/// more transitions; its last segment's end is chosen anew. The random stream is seeded from
/// the seed and the number of segments, so "regenerate from cut k" is reproducible. On error
/// the composition is unchanged.
Status extend_composition(const MotionGraph& graph, const CandidateTable& table,
                          const PolicyOptions& options, int transitions, Composition& composition,
                          PolicyStats* stats = nullptr);

}  // namespace ks
