#pragma once
// The ranked list a choreographer picks from at a cut: the graph's kept transitions out of the
// cut's source frame and the frames near it, best score first (P for the Motion Graph, S for
// the LMA graphs).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/graph/motion_graph.h"
#include "core/synthesis/compose_options.h"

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
  /// Whether the graph as set now keeps it (false only for the current transition, listed even
  /// when the sliders have moved since it was taken).
  bool kept = true;
  /// For the current transition when the composer chose it: why, its cost terms.
  std::optional<ComposeCutTerms> terms;
};

/// The composer's terms of a cut in one line, e.g. "style 0.12, replay 0.00, reuse 0.00, cut 0.31,
/// velocity 0.00, length 0.00: cost 0.28" (with ", long replay" and the cuts still needed to a
/// must when they count).
std::string describe_terms(const ComposeCutTerms& terms);

/// The kept transitions out of frames [max(earliest, src − window), src + window] of the source
/// clip, best score first; equal scores go to the source frame nearest the cut, then to the
/// earlier entry. The current transition (query.current_row) is always listed, within the limit
/// and in its place by score, even when the graph as set now no longer keeps it (then marked
/// not kept). Empty when there is neither a kept transition there nor a current one.
std::vector<TransitionAlternative> rank_alternatives(const MotionGraph& graph,
                                                     const AlternativeQuery& query);

}  // namespace ks::ui
