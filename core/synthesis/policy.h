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

#include <cstdint>
#include <string>

#include "core/analysis/candidates.h"
#include "core/base/result.h"
#include "core/graph/motion_graph.h"
#include "core/synthesis/composition.h"
#include "core/synthesis/seeded_random.h"

namespace ks {

/// The selection rule.
enum class PolicyKind {
  /// Best-scoring transition at each forced time ([S17] §5.3).
  highest,
  /// Random walk favouring less-visited transitions.
  random,
};

/// The policy's name as used on the command line ("highest", "random").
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
  /// For random: how many frames from the forced frame on are candidates (≥ 1).
  int lookahead = 30;
  /// Start clip, or −1 for a random clip with kept frames.
  int32_t start_clip = -1;
  /// Start frame (must be kept), or −1 for a random kept frame of the start clip.
  int32_t start_frame = -1;
};

/// Checks the options (intervals, K, lookahead; the start is checked against the graph later).
Status validate_policy_options(const PolicyOptions& options);

/// Counters of one policy run.
struct PolicyStats {
  /// Transitions taken.
  int64_t transitions = 0;
  /// Transitions whose best-scoring target was skipped by the anti-cycle rule.
  int64_t recent_skips = 0;
  /// Transitions taken before the forced frame because the clip's kept run ended first (or, for
  /// random, because the look-ahead window had no usable transition).
  int64_t early_takes = 0;
  /// Transitions to a recent clip because no other clip was reachable from the segment.
  int64_t recent_fallbacks = 0;
  /// Transitions inside the same clip because no other clip was reachable from the segment.
  int64_t same_clip_fallbacks = 0;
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
