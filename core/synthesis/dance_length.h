#pragma once
// Dances of a given number of frames: a policy's walk composed long enough, then cut to the frames
// asked without leaving a sliver at its end. core/workflow/dance_duration composes the dances of
// both front ends this way (`synth --seconds`, Generate), and the evaluation its runs of a plan
// with a length in seconds (`eval --plan`).

#include <cstdint>
#include <span>

#include "core/analysis/candidates.h"
#include "core/base/result.h"
#include "core/graph/motion_graph.h"
#include "core/synthesis/composition.h"
#include "core/synthesis/policy.h"

namespace ks {

/// The most transitions one dance may have.
inline constexpr int kMaxDanceTransitions = 1000000;

/// Keeps the first `frames` frames (≥ 1) of a dance: later segments and their cuts are dropped
/// and the last one kept is shortened. A shorter dance is left as it is.
void truncate_composition(Composition& composition, int64_t frames);

/// When the last segment of a dance of several is shorter than `min_segment` frames (as a cut to
/// a number of frames may leave it), drops it and its cut and lets the segment before it play on
/// through its clip for as many frames (nothing needs the graph after the last cut), as far as
/// the clip goes: the dance then ends up to min_segment − 1 frames early. `frame_counts` are the
/// library's.
void end_without_sliver(Composition& composition, int min_segment,
                        std::span<const int32_t> frame_counts);

/// Walks `graph` (built from `table`) with `policy` into a dance of at least `frames` frames (≥ 1;
/// more transitions are taken until it is that long, up to kMaxDanceTransitions), then keeps its
/// first `frames` frames without a sliver at the end (truncate_composition, end_without_sliver).
/// `stats`, when given, receives the policy's counters, the per-transition ones trimmed to the
/// transitions kept. Fails with the policy's errors.
Result<Composition> compose_frames(const MotionGraph& graph, const CandidateTable& table,
                                   const PolicyOptions& policy, int64_t frames,
                                   PolicyStats* stats = nullptr);

}  // namespace ks
