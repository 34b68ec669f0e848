#pragma once
// The paper's evaluation figures (LMA_SPEC §10) as pure functions over graphs, compositions and
// label vectors: no file is read here. The command line and the evaluation panel gather the
// inputs (core/eval/style_labels.h, core/eval/label_distance.h) and call these.
//
// Sections: labels and costs, transitions taken by a policy, runs, the graph's edges, edge
// reduction, the common start, by-example divergence, transition smoothness. The repetition
// figures of a dance are in repetition.h.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/base/quantile.h"
#include "core/base/result.h"
#include "core/eval/repetition.h"
#include "core/graph/motion_graph.h"
#include "core/motion/math_types.h"
#include "core/motion/velocity_change.h"
#include "core/synthesis/composition.h"
#include "core/synthesis/policy.h"
#include "core/synthesis/style_guide.h"

namespace ks {

// ---- Labels and costs -------------------------------------------------------------------------

/// The clip labels and label distances every metric below reads.
struct LabelCosts {
  /// Label index of each clip (in [0, label_count)), or −1 for an unlabelled clip.
  std::vector<int32_t> clip_label;
  /// Number of labels.
  int32_t label_count = 0;
  /// distance[a * label_count + b]: cost of a transition from a clip of label a to one of b.
  std::vector<double> distance;

  /// Cost between two labels (both in range).
  double cost(int32_t a, int32_t b) const { return distance[a * label_count + b]; }
};

/// Checks sizes and ranges: labels in [−1, label_count), a label_count² table of finite
/// numbers, and `clip_count` clips.
Status validate_label_costs(const LabelCosts& costs, size_t clip_count);

/// The chance level of a same-label share over ordered pairs of distinct labelled clips:
/// Σ_L n_L (n_L − 1) / (n (n − 1)), n_L the clips of label L and n all labelled clips (0 when
/// n < 2). With 15 styles of equal counts this is about 1/15.
double same_label_chance(const LabelCosts& costs);

// ---- Style drift (label-free; what the `global` policy minimises) ------------------------------

/// The mean over a dance's transitions of 1 − S(first window of the dance, destination window
/// j of the transition), S with `weights` and the guide's correlation options: how far, in
/// style, the dance wanders from where it started. 0 for a dance without transitions. Fails
/// when a clip is outside the guide or a frame has no window.
Result<double> style_drift(const Composition& composition, const StyleGuide& guide,
                           const StyleWeights& weights);

// ---- Transitions taken by a policy (LMA_SPEC §10.2) --------------------------------------------

/// What the transitions of one composition cost.
struct TransitionScore {
  /// Transitions in the composition.
  int64_t transitions = 0;
  /// Transitions whose source and destination clips both have a label (the ones scored).
  int64_t labelled = 0;
  /// Scored transitions between clips of the same label (including within one clip).
  int64_t same_label = 0;
  /// Sum of the label distances of the scored transitions.
  double cost_sum = 0.0;
  /// Distinct clips the dance plays.
  int64_t distinct_clips = 0;
  /// Distinct transitions (by source and destination clip and frame) among the transitions.
  int64_t distinct_transitions = 0;
  /// Scored transitions inside one clip (same label by definition).
  int64_t within_clip = 0;

  /// Mean transition cost C = cost_sum / labelled (0 without scored transitions).
  double cost() const { return labelled > 0 ? cost_sum / labelled : 0.0; }
  /// same_label / labelled (0 without scored transitions).
  double same_label_share() const {
    return labelled > 0 ? static_cast<double>(same_label) / labelled : 0.0;
  }
  /// within_clip / labelled (0 without scored transitions).
  double within_clip_share() const {
    return labelled > 0 ? static_cast<double>(within_clip) / labelled : 0.0;
  }
  /// The same-label share of the scored transitions between two different clips (0 without).
  double cross_clip_same_label_share() const {
    const int64_t cross = labelled - within_clip;
    return cross > 0 ? static_cast<double>(same_label - within_clip) / cross : 0.0;
  }
};

/// Scores every transition of `composition`: cost D(e(src clip), e(dst clip)) (0 within a clip).
TransitionScore score_transitions(const Composition& composition, const LabelCosts& costs);

// ---- Runs -------------------------------------------------------------------------------------

/// Mean and spread of one method over R independent runs.
struct RunSummary {
  /// Number of runs.
  int runs = 0;
  /// Transitions over all runs.
  int64_t transitions = 0;
  /// Mean over runs of each run's mean cost C.
  double cost = 0.0;
  /// Sample standard deviation (divisor R − 1) of the runs' mean costs; 0 for one run.
  double cost_sd = 0.0;
  /// Mean over runs of each run's same-label share.
  double same_label_share = 0.0;
  /// Sample standard deviation of the runs' same-label shares; 0 for one run.
  double same_label_share_sd = 0.0;
  /// Mean over runs of the share of scored transitions inside one clip.
  double within_clip_share = 0.0;
  /// Mean over runs of the same-label share of the scored transitions between different clips.
  double cross_clip_same_label_share = 0.0;
  /// Mean over runs of distinct_transitions / transitions (1: no transition taken twice).
  double distinct_transition_share = 0.0;
  /// Mean over runs of the distinct clips played.
  double distinct_clips = 0.0;
  /// Mean over runs of the share of dance frames that replay a clip frame of the previous minute
  /// (RepetitionScore::repeat_share).
  double repeat_share = 0.0;
  /// Mean over runs of the longest run of such frames, seconds.
  double longest_repeat_s = 0.0;
  /// Mean over runs of the share of segments after the first shorter than kShortSegmentFrames.
  double short_segment_share = 0.0;
};

/// Summarises the runs of one method (an empty span gives zeros); the repetition figures are the
/// means of `repetition` (zeros when it is empty).
RunSummary summarize_runs(std::span<const TransitionScore> runs,
                          std::span<const RepetitionScore> repetition = {});

// ---- The graph's edges (LMA_SPEC §10.5, the paper's Fig. 6; independent of any policy) --------

/// Same-label figures of one label's source clips.
struct LabelEdgeShare {
  /// Kept transitions between different labelled clips that leave clips of this label.
  int64_t edges = 0;
  /// Of those, the ones landing on a clip of the same label.
  int64_t same_label = 0;
  /// Labelled clips of this label.
  int32_t clips = 0;
  /// Chance level (n_L − 1) / (n − 1): the share if destinations were other clips at random.
  double chance = 0.0;
  /// same_label / edges (0 without edges).
  double share() const { return edges > 0 ? static_cast<double>(same_label) / edges : 0.0; }
};

/// Label figures of a built graph's transition edges.
struct EdgeLabelScore {
  /// Kept transition edges (all, including those within a clip).
  int64_t edges = 0;
  /// Kept transition edges between two different clips.
  int64_t cross_clip_edges = 0;
  /// Cross-clip edges whose clips both have a label (the ones scored).
  int64_t labelled = 0;
  /// Scored edges between clips of the same label.
  int64_t same_label = 0;
  /// Sum of the label distances of the scored edges.
  double cost_sum = 0.0;
  /// Chance level of the share for these edges: the mean over scored edges of the source
  /// label's (n_L − 1) / (n − 1).
  double chance = 0.0;
  /// Per label (index = label index).
  std::vector<LabelEdgeShare> per_label;

  /// same_label / labelled (0 without scored edges).
  double same_label_share() const {
    return labelled > 0 ? static_cast<double>(same_label) / labelled : 0.0;
  }
  /// Mean label distance of the scored edges (0 without).
  double cost() const { return labelled > 0 ? cost_sum / labelled : 0.0; }
};

/// Scores the kept transition edges of `graph` between different clips.
EdgeLabelScore score_graph_edges(const MotionGraph& graph, const LabelCosts& costs);

// ---- Edge reduction (LMA_SPEC §10.4) ------------------------------------------------------------

/// 1 − lma_edges / mg_edges: the share of Motion Graph edges that the LMA threshold removes at
/// the same T_MG (0 when mg_edges is 0).
double edge_reduction(int64_t mg_edges, int64_t lma_edges);

/// Transitions of `graph` that pass its thresholds (before the pruning to the largest strongly
/// connected component) leaving the dance frames [first, first + count) of `composition`
/// (C-45: "candidate transitions in one 1000-frame stretch"); frames past the end are ignored.
int64_t transitions_along(const MotionGraph& graph, const Composition& composition, int64_t first,
                          int64_t count);

// ---- The common start (LMA_SPEC §10.2: "run MG and LMA MG from the same start") ---------------

/// A start frame of a walk.
struct StartFrame {
  /// Library clip.
  int32_t clip = -1;
  /// Frame of that clip.
  int32_t frame = -1;
};

/// A seeded random frame that every graph of `graphs` kept: a uniformly drawn clip among those
/// with such a frame, then a uniform frame of it. With `policy`, the frame must also be one where
/// a segment of that policy may start in every graph (its minimum segment length and plan, see
/// segment_rule.h). When `policy` names a start clip, the frame is drawn in that clip (and is its
/// start frame when one is given, as a plan's start gives them). All graphs must come from one
/// library. Fails when no frame qualifies in all of them.
Result<StartFrame> common_start(std::span<const MotionGraph* const> graphs, uint64_t seed,
                                const PolicyOptions* policy = nullptr);

// ---- By-example divergence (LMA_SPEC §10.3) -----------------------------------------------------

/// The expected label of the example over time: label[i] from dance frame start_frame[i] until
/// the next entry (start_frame ascending, the first 0).
struct LabelSchedule {
  /// Dance frame from which each entry holds.
  std::vector<int64_t> start_frame;
  /// Label index (into the library's labels) of each entry.
  std::vector<int32_t> label;

  /// The label expected at dance frame `frame` (−1 when the schedule is empty).
  int32_t at(int64_t frame) const;
};

/// Checks a schedule: non-empty, first entry at 0, strictly ascending frames, labels in range.
Status validate_label_schedule(const LabelSchedule& schedule, int32_t label_count);

/// Parses a schedule "label@frame,label@frame,…" (e.g. "relaxed@0,sad@900"), frames at 30 fps
/// from the start of the example, labels matched case-insensitively against `label_names`
/// (the library's labels); an entry without "@frame" holds from frame 0. The result is
/// validated (validate_label_schedule); errors quote the bad entry.
Result<LabelSchedule> parse_label_schedule(const std::string& text,
                                           const std::vector<std::string>& label_names);

/// Mean over transitions of D(expected label at the cut, label of the destination clip); the
/// cut's time is the example frame the `example` policy matched the cut with:
/// guide.example_frame of the dance frame the transition leaves from (the last frame before the
/// cut). Transitions into unlabelled clips are skipped; `scored` (optional) receives how many
/// were scored. 0 without any.
double example_divergence(const Composition& composition, const LabelCosts& costs,
                          const LabelSchedule& schedule, const StyleGuide& guide,
                          int64_t* scored = nullptr);

// ---- Transition smoothness --------------------------------------------------------------------

/// World positions of a composition's dance: each segment's frames placed by
/// segment_placements, and the first `blend_window` frames after each cut lerped from the
/// source clip's continuation with Kovar's weight (blend_weight), as bake_composition blends
/// (it slerps joint rotations; this lerps the resulting positions). `clip_positions[c]` is clip
/// c's frame-major positions with `joints` per frame. The composition must be valid.
std::vector<Vec3> dance_positions(const Composition& composition,
                                  std::span<const std::vector<Vec3>> clip_positions, int joints,
                                  int blend_window);

/// The largest velocity change at each cut of a dance: the max of `dance_changes` (from
/// velocity_changes of the dance) over frames cut − 1 … cut + blend_window, the frames the cut
/// and its blend touch, cut being the dance frame each destination segment starts at.
std::vector<double> transition_jumps(const Composition& composition,
                                     std::span<const double> dance_changes, int blend_window);

/// The largest of each run of `width` consecutive values (one per start, values.size() − width + 1
/// of them; none when there are fewer values): what a per-cut maximum over `width` frames would
/// be inside a clip, so cuts can be compared with stretches of clips of the same length.
std::vector<double> window_maxima(std::span<const double> values, int width);

/// Smoothness of the transitions of one or more dances against the clips they come from.
struct SmoothnessScore {
  /// Cuts scored.
  int64_t transitions = 0;
  /// Median of the per-cut largest velocity change, m/s.
  double median = 0.0;
  /// 95th percentile of the per-cut largest velocity change, m/s.
  double p95 = 0.0;
  /// Largest per-cut velocity change, m/s.
  double max = 0.0;
  /// 95th percentile of the per-frame velocity change inside the source clips, m/s.
  double clip_p95 = 0.0;
  /// Share of cuts whose largest velocity change exceeds clip_p95.
  double share_above_clip_p95 = 0.0;
  /// 95th percentile of the largest velocity change over stretches of clips as long as a cut's
  /// stretch (window_maxima of the clips' changes), m/s; 0 when not given.
  double clip_window_p95 = 0.0;
  /// Share of cuts whose largest velocity change exceeds clip_window_p95 (about 0.05 when cuts
  /// are as smooth as the clips).
  double share_above_clip_window_p95 = 0.0;
};

/// Summarises per-cut jumps against the clips' per-frame velocity changes and, when given, their
/// maxima over stretches as long as the cuts' (all m/s).
SmoothnessScore score_smoothness(std::span<const double> transition_jumps,
                                 std::span<const double> clip_changes,
                                 std::span<const double> clip_window_maxima = {});

}  // namespace ks
