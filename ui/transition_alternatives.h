#pragma once
// The ranked list a choreographer picks from at a cut: the graph's kept transitions out of the
// cut's source frame and the frames near it, best score first (P for the Motion Graph, S for
// the LMA graphs).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/graph/motion_graph.h"

namespace ks::ui {

/// Where to look for alternatives at one cut.
struct AlternativeQuery {
  /// Clip the dance leaves at the cut.
  int32_t src_clip = 0;
  /// Frame it leaves from now.
  int32_t src_frame = 0;
  /// Earliest source frame allowed (the first frame of the segment before the cut).
  int32_t earliest_frame = 0;
  /// Frames on either side of src_frame that are searched too (≥ 0).
  int32_t window = 15;
  /// Most alternatives returned (0 means all).
  size_t limit = 30;
  /// Candidate row of the transition the dance takes now (flagged in the list), or −1.
  int64_t current_row = -1;
};

/// One transition the cut could take instead.
struct TransitionAlternative {
  /// Entry of the graph's library (see MotionGraph::for_each_transition).
  int32_t entry = -1;
  /// Row of the candidate table it came from.
  int64_t row = -1;
  /// Frame the dance would leave the source clip at.
  int32_t src_frame = 0;
  /// Clip the dance would continue with.
  int32_t dst_clip = 0;
  /// Destination frame j (the dance continues at j + 1).
  int32_t dst_frame = 0;
  /// The graph's ranking score of the transition (P or S).
  float score = 0.0f;
  /// True for the transition the dance takes now.
  bool current = false;
};

/// The kept transitions out of frames [max(earliest, src − window), src + window] of the source
/// clip, best score first; equal scores go to the source frame nearest the cut, then to the
/// earlier entry. Empty when the graph has no kept node there.
std::vector<TransitionAlternative> rank_alternatives(const MotionGraph& graph,
                                                     const AlternativeQuery& query);

}  // namespace ks::ui
