#pragma once
// The plan's must-appear clips and passages (ComposePlan::must) as the composer pursues them
// (policy_compose.cpp; internal to core/synthesis).
//
// A passage must play whole in one segment, so that segment starts on an *entry*: a node where a
// segment may start (segment_rule.h), at or before the passage's first frame, in the kept run
// that holds its last frame, with a usable exit at or after that last frame; it then plays
// through the last frame before it may leave. A must clip's entries are the nodes where a
// segment of the clip may start. The graph plays only frames with a window (17 … N − 18 at
// 30 fps), so a passage reaching outside them is played from the first such frame to the last
// (the frames played are reported).
//
// For each must, `hops` holds the fewest cuts from a segment starting at any node to one starting
// on an entry, counting segments of min_segment … max_segment frames: a backward breadth-first
// search over the transitions landing on each node reached. The composer pursues the musts in
// plan order, each from its due cut on (the run's cuts shared evenly, each must in the middle of
// its share, or earlier when the cuts left would not reach it otherwise), by a cost on hops.

#include <climits>
#include <cstdint>
#include <span>
#include <vector>

#include "core/base/result.h"
#include "core/graph/motion_graph.h"
#include "core/synthesis/composition.h"
#include "core/synthesis/plan.h"
#include "core/synthesis/segment_rule.h"

namespace ks::policy_detail {

/// Hops of a node from which no entry can be reached.
inline constexpr int32_t kUnreachable = INT32_MAX;

/// One must of the plan, as the composer pursues it.
struct MustTarget {
  /// The plan's entry (for messages).
  PlanMust must;
  /// Node of the last frame a segment from an entry must play through (the passage's last frame
  /// with a window), or −1 for a must clip.
  int32_t through = -1;
  /// First and last frame played of a passage (inside the frames with a window).
  int32_t first_played = -1, last_played = -1;
  /// Per graph node: the fewest cuts from a segment starting there to a segment starting on an
  /// entry (0 on an entry, kUnreachable when none can be reached).
  std::vector<int32_t> hops;
  /// Cut of the run (0 the first) from which the composer pursues it.
  int due = 0;

  /// Whether a segment starting at `node` starts on an entry.
  bool entry(int32_t node) const { return hops[static_cast<size_t>(node)] == 0; }
};

/// The plan's musts on `graph` under `rule`, with segments of at most `max_segment` frames, due
/// over a run of `transitions` cuts. Fails, naming the must, when one has no entry in the graph
/// (frames outside the graph, not kept at these thresholds, or no way out after them).
Result<std::vector<MustTarget>> make_must_targets(const MotionGraph& graph, const SegmentRule& rule,
                                                  const ComposePlan* plan, int max_segment,
                                                  int transitions);

/// How many musts, in order, `segments` already play.
int musts_played(const std::vector<MustTarget>& musts,
                 std::span<const CompositionSegment> segments);

/// Whether a segment of `clip` playing frames first … last plays `must`.
bool plays_must(const MustTarget& must, int32_t clip, int32_t first, int32_t last);

}  // namespace ks::policy_detail
