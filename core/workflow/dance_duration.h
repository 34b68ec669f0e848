#pragma once
// Composing a dance of a given length on a built graph: a number of transitions, or a number of
// seconds at 30 fps (composed long enough, then cut to that many frames). Both front ends ask for
// dances this way: `kinesphere-cli synth --transitions N | --seconds S` and the desktop
// program's Generate.

#include <cstdint>
#include <optional>
#include <span>

#include "core/analysis/candidates.h"
#include "core/base/result.h"
#include "core/graph/motion_graph.h"
#include "core/synthesis/composition.h"
#include "core/synthesis/dance_length.h"
#include "core/synthesis/policy.h"

namespace ks {

/// The longest dance, in seconds (a day).
inline constexpr double kMaxDanceSeconds = 24.0 * 3600.0;

/// How long a dance is and how it is walked.
struct DanceDurationOptions {
  /// The policy walking the graph (its guide, when it needs one, must outlive the call).
  PolicyOptions policy;
  /// Transitions of the dance, 0 … kMaxDanceTransitions (0: one segment); used when `seconds`
  /// is not set.
  int transitions = 10;
  /// The dance's length in seconds at 30 fps, > 0 and at most kMaxDanceSeconds; when set, the
  /// dance is composed long enough, then cut to round(seconds × 30) frames (at least one; see
  /// end_without_sliver for a cut that would leave a short last segment).
  std::optional<double> seconds;
};

/// A composed dance with what the policy counted while making it.
struct ComposedDance {
  /// The dance.
  Composition composition;
  /// The policy's counters; the per-transition ones follow the transitions kept.
  PolicyStats stats;
};

/// The frames of a dance of `seconds` seconds at 30 fps: round(seconds × 30), at least one.
int64_t dance_frames(double seconds);

/// Walks `graph` (built from `table`) with the policy for the duration asked. Fails on a duration
/// out of range (no transitions below 0 or above the maximum, no seconds ≤ 0 or above a day) and
/// with the policy's errors.
Result<ComposedDance> compose_for_duration(const MotionGraph& graph, const CandidateTable& table,
                                           const DanceDurationOptions& options);

}  // namespace ks
