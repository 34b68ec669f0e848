#pragma once
// The minimum segment length of policy.h as a property of a built graph: the nodes a segment may
// start at, so that it plays at least min_segment frames and can then leave, by a transition, for
// another such node (and so on for ever), and the transitions a walk may take under that rule.
//
// A segment starting at node w of a kept run w0 … w1 may leave from nodes w + m − 1 … w1 (m the
// minimum length). It may start at w when one of those nodes has a kept transition into an
// allowed clip landing on a node where a segment may start. That is a greatest fixed point: every
// kept node of an allowed clip starts as a candidate, and nodes whose runs lose their last usable
// exit are dropped until nothing changes (a worklist over the transitions landing on each dropped
// node, O(nodes + transitions)). Within a run the nodes that may start a segment are a prefix:
// w qualifies when w ≤ L − m + 1, L the run's last node with a usable exit.
//
// With m = 1 and every clip allowed this is every kept node: in the graph's strongly connected
// component every run's last node has a kept transition.

#include <cstdint>
#include <span>
#include <vector>

#include "core/graph/motion_graph.h"

namespace ks {

/// Where segments may start and which transitions a walk may take, under a minimum segment length
/// and a set of allowed clips.
class SegmentRule {
 public:
  /// The rule of `graph` for segments of at least `min_segment` frames (≥ 1) in the clips whose
  /// flag in `allowed` is set (empty: every clip). The graph must outlive the rule.
  SegmentRule(const MotionGraph& graph, int min_segment, const std::vector<bool>& allowed = {});

  /// Whether a segment may start at graph node `node`.
  bool can_start(int32_t node) const { return node >= 0 && start_[node] != 0; }
  /// Whether kept transition `entry` (a library entry that for_each_transition reports) lands
  /// where a segment may start.
  bool can_take(int32_t entry) const { return can_start(graph_.library->next_node[entry]); }
  /// The first node a transition may leave from in a segment that starts at node `first`.
  int32_t earliest_exit(int32_t first) const { return first + min_segment_ - 1; }
  /// The minimum segment length, frames.
  int min_segment() const { return min_segment_; }
  /// Whether any node may start a segment.
  bool any() const { return any_; }
  /// One flag per graph node: whether a segment may start there.
  std::span<const uint8_t> start_nodes() const { return start_; }

 private:
  const MotionGraph& graph_;
  int min_segment_ = 1;
  bool any_ = false;
  std::vector<uint8_t> start_;
};

}  // namespace ks
