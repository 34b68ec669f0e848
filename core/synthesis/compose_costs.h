#pragma once
// What the composer (policy `compose`, policy_compose.cpp) computes once per run and reads at
// every candidate cut: each style target's distance to every graph node, each clip's own
// velocity-change percentile, the cut terms of a transition, and the dance's memory of what it
// has played and which transitions it has taken. Internal to core/synthesis.

#include <array>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <unordered_map>
#include <vector>

#include "core/analysis/candidates.h"
#include "core/base/result.h"
#include "core/graph/motion_graph.h"
#include "core/synthesis/composition.h"
#include "core/synthesis/policy.h"

namespace ks::policy_detail {

/// One target of the style schedule, with its distance to every graph node.
struct ScheduledTarget {
  /// Name, dance frames and reach of the target (reached filled in by the run).
  TargetReach reach;
  /// Rank distance of each graph node's window to the target, in [0, 1] (0 the closest).
  std::vector<float> rank;
};

/// The run's fixed tables.
class ComposeCosts {
 public:
  /// Builds the tables for a dance starting in `start_clip` (the guide's motions checked by the
  /// caller). Fails when the guide lacks the library's style vectors or a target cannot be scored.
  static Result<ComposeCosts> make(const MotionGraph& graph, const CandidateTable& table,
                                   const PolicyOptions& options, int32_t start_clip);

  /// Index of the target that holds at dance frame `frame` (the last one after the schedule).
  int target_at(int64_t frame) const;
  /// The schedule's targets, in order.
  const std::vector<ScheduledTarget>& targets() const { return targets_; }
  /// The schedule's targets, for filling in their reach.
  std::vector<ScheduledTarget>& targets() { return targets_; }
  /// Last node of the kept run of consecutive frames through `node`.
  int32_t run_end(int32_t node) const { return run_end_[static_cast<size_t>(node)]; }
  /// Whether the style term is weighed (targets are scored).
  bool weighs_style() const { return !targets_.empty(); }
  /// The unweighted cut terms of library entry `entry` leaving node `node`: posture and style
  /// mismatch and velocity change (the last cached per entry).
  void cut_terms(int32_t entry, int32_t node, ComposeCutTerms& terms);

 private:
  ComposeCosts(const MotionGraph& graph, const CandidateTable& table, const PolicyOptions& o)
      : graph_(&graph), table_(&table), options_(&o) {}
  Status score_targets(int32_t start_clip);
  double velocity_jump(int32_t entry, int32_t node) const;

  const MotionGraph* graph_;
  const CandidateTable* table_;
  const PolicyOptions* options_;
  std::vector<ScheduledTarget> targets_;
  std::vector<double> clip_p95_;
  std::vector<float> velocity_;  // per entry; NaN until computed
  std::vector<int32_t> run_end_;
  bool weighs_match_ = false;
  double match_threshold_ = 0.8;
  std::array<double, kStyleComponentCount> match_weights_{};
  double match_weight_sum_ = 1.0;
};

/// A transition as the reuse term compares them: its clips and frames.
struct CutKey {
  /// Source clip.
  int32_t src_clip = 0;
  /// Source frame (the last frame before the cut).
  int32_t src_frame = 0;
  /// Destination clip.
  int32_t dst_clip = 0;
  /// Destination frame (the next segment starts one after it).
  int32_t dst_frame = 0;
  /// Whether both leave and land within `near` frames of each other, between the same clips.
  bool near(const CutKey& o, int frames) const {
    return src_clip == o.src_clip && dst_clip == o.dst_clip &&
           std::abs(src_frame - o.src_frame) <= frames &&
           std::abs(dst_frame - o.dst_frame) <= frames;
  }
};

/// What the committed dance has played and taken, with the dance time of each.
class ComposeMemory {
 public:
  /// An empty memory for a library of clips with these frame counts.
  explicit ComposeMemory(std::span<const int32_t> frame_counts);
  /// Records that `segment` was played from dance frame `start` on.
  void play(const CompositionSegment& segment, int64_t start);
  /// Records that transition `t` was taken at dance frame `time`.
  void take(const CutKey& t, int64_t time);
  /// Dance frame at which (clip, frame) was last played, or kNever.
  int64_t last_played(int32_t clip, int32_t frame) const {
    return played_[static_cast<size_t>(clip)][static_cast<size_t>(frame)];
  }
  /// Recency-weighted earlier uses of a transition like `t` (same clips, both frames within
  /// `near` frames) at dance frame `time`, with time constant `tau` frames.
  double reuse(const CutKey& t, int64_t time, int near, double tau) const;
  /// "Never played".
  static constexpr int64_t kNever = INT64_MIN / 4;

 private:
  struct Use {
    CutKey cut;
    int64_t time;
  };
  std::vector<std::vector<int64_t>> played_;
  std::unordered_map<uint64_t, std::vector<Use>> uses_;
};

/// The replay weight of a frame played `age` dance frames ago, with memory `memory` frames: 1 up
/// to `memory`, then falling linearly to 0 at twice it.
double replay_weight(int64_t age, double memory);

}  // namespace ks::policy_detail
