#pragma once
// A composed dance as plain data (the timeline model): an ordered list of segments of library
// clips joined by transitions, with the editing operations the timeline offers and an undo/redo
// history of snapshots.
//
// Transition semantics (as in motion_graph.h): the transition at cut k comes from candidate row
// (A, i) → (B, j); segment k plays clip A up to and including frame i, and segment k + 1 starts
// at frame j + 1 of clip B. The transition keeps the candidate's alignment (θ, x0, z0), which
// maps B's window onto A's (LMA_SPEC §9.2), so baking needs no candidate table.

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "core/analysis/candidates.h"
#include "core/base/result.h"

namespace ks {

/// A run of consecutive frames of one library clip.
struct CompositionSegment {
  /// Library index of the clip.
  int32_t clip = 0;
  /// First frame played (30 fps frame index of the clip).
  int32_t first = 0;
  /// Last frame played (inclusive, ≥ first).
  int32_t last = 0;
  /// Number of frames the segment plays.
  int32_t length() const { return last - first + 1; }
  /// Whether both play the same frames of the same clip.
  bool operator==(const CompositionSegment&) const = default;
};

/// The cut between two consecutive segments.
struct CompositionTransition {
  /// Candidate table row it came from, or −1 for a transition built by hand.
  int64_t candidate_row = -1;
  /// Source clip (equals the clip of the segment before the cut).
  int32_t src_clip = 0;
  /// Source frame i (equals the last frame of the segment before the cut).
  int32_t src_frame = 0;
  /// Destination clip (equals the clip of the segment after the cut).
  int32_t dst_clip = 0;
  /// Destination frame j; the segment after the cut starts at j + 1.
  int32_t dst_frame = 0;
  /// Rotation about +y (radians) that maps the destination clip onto the source clip.
  double theta = 0.0;
  /// Translation along x of that alignment, metres.
  double x0 = 0.0;
  /// Translation along z of that alignment, metres.
  double z0 = 0.0;
  /// The score the transition was chosen by (P or S; NaN when unknown).
  double score = 0.0;
  /// Whether every field is equal (a NaN score never is).
  bool operator==(const CompositionTransition&) const = default;
};

/// Makes the transition of candidate row `row` of `table` (no range check on `row`).
CompositionTransition transition_from_candidate(const CandidateTable& table, int64_t row,
                                                double score);

/// A composed dance: segments[k] and segments[k + 1] are joined by transitions[k].
struct Composition {
  /// The segments in playing order.
  std::vector<CompositionSegment> segments;
  /// One transition per cut: transitions.size() + 1 == segments.size() (or both empty).
  std::vector<CompositionTransition> transitions;

  /// Number of frames the dance plays.
  int64_t frame_count() const;
  /// True when there is no segment.
  bool empty() const { return segments.empty(); }
  /// Whether both have equal segments and transitions.
  bool operator==(const Composition&) const = default;
};

/// Checks a composition against the library's frame counts: clips in range, frames inside the
/// clips, first ≤ last, one transition per cut, and each transition consistent with the
/// segments around it (source = last frame before the cut, destination + 1 = first after it).
Status validate_composition(const Composition& composition, std::span<const int32_t> frame_counts);

/// Where a frame of the composed dance comes from.
struct CompositionLocation {
  /// Segment index.
  int32_t segment = -1;
  /// Library clip.
  int32_t clip = -1;
  /// Frame of that clip.
  int32_t frame = -1;
};

/// The source of dance frame `frame` (0-based); segment −1 when out of range. O(log segments)
/// with `segment_starts` from segment_start_frames().
CompositionLocation locate_frame(const Composition& composition,
                                 std::span<const int64_t> segment_starts, int64_t frame);

/// Dance frame at which each segment starts (prefix sums of the lengths, plus the total).
std::vector<int64_t> segment_start_frames(const Composition& composition);

/// Editing with undo/redo. Every successful edit stores the previous state; a failed edit
/// changes nothing. All edits validate against the library's frame counts.
class CompositionEditor {
 public:
  /// Starts with an empty dance for a library of clips with these frame counts; at most
  /// `history_limit` undo steps are kept (oldest dropped first; at least 1).
  explicit CompositionEditor(std::vector<int32_t> frame_counts, int history_limit = 200);

  /// The current dance.
  const Composition& composition() const { return current_; }

  /// Replaces the whole dance (e.g. a freshly generated one).
  Status set(Composition composition);
  /// Starts an empty dance with one segment.
  Status start(const CompositionSegment& segment);
  /// Ends the last segment at the transition's source frame and appends a segment of the
  /// destination clip from dst_frame + 1 to `last_frame`.
  Status append(const CompositionTransition& transition, int32_t last_frame);
  /// Keeps the first `segment_count` segments (≥ 1) and drops the rest.
  Status truncate(int32_t segment_count);
  /// Replaces the transition at cut k (between segments k and k + 1) by `transition`, which
  /// must leave segment k's clip at or after segment k's first frame; everything after the cut
  /// is dropped and one segment from dst_frame + 1 to `last_frame` follows. Regenerating the
  /// rest is then a policy's extend() inside edit().
  Status replace_transition(int32_t cut, const CompositionTransition& transition,
                            int32_t last_frame);
  /// Runs an arbitrary edit (e.g. "replace the cut, then let the policy continue") as one undo
  /// step: `change` works on a copy, which is kept only if it and validation succeed.
  Status edit(const std::function<Status(Composition&)>& change);

  /// True when there is a state to go back to.
  bool can_undo() const { return !undo_.empty(); }
  /// True when an undone state can be restored.
  bool can_redo() const { return !redo_.empty(); }
  /// Goes back one edit; false when there is nothing to undo.
  bool undo();
  /// Restores the last undone edit; false when there is nothing to redo.
  bool redo();

  /// The undo snapshots, oldest first: undo() goes back to undo_history().back().
  const std::vector<Composition>& undo_history() const { return undo_; }
  /// The redo snapshots: redo() restores redo_history().back().
  const std::vector<Composition>& redo_history() const { return redo_; }
  /// Replaces the dance and its whole history (e.g. from a saved project). Every state is
  /// validated against the library's frame counts; on error nothing changes. An undo history
  /// longer than the limit keeps its newest steps.
  Status restore(Composition current, std::vector<Composition> undo, std::vector<Composition> redo);

 private:
  Status commit(Composition next);

  std::vector<int32_t> frame_counts_;
  size_t history_limit_ = 200;
  Composition current_;
  std::vector<Composition> undo_;
  std::vector<Composition> redo_;
};

}  // namespace ks
