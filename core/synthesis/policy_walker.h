#pragma once
// What every policy of policy.h shares (internal to core/synthesis): the walk state (the dance
// being extended, the random stream, visit counts, counters, the minimum segment rule), the
// candidate gathering of the guided policies and the fallbacks' bookkeeping. The selection rules
// live in
// policy_greedy.cpp (highest, random, example) and policy_global.cpp (the beam search).

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/analysis/candidates.h"
#include "core/base/result.h"
#include "core/graph/motion_graph.h"
#include "core/synthesis/composition.h"
#include "core/synthesis/policy.h"
#include "core/synthesis/seeded_random.h"
#include "core/synthesis/segment_rule.h"

namespace ks::policy_detail {

/// One possible transition: a library entry of the graph leaving graph node `node`.
struct Choice {
  /// Library entry of the transition, or −1 for none.
  int32_t entry = -1;
  /// Graph node the transition leaves from.
  int32_t node = -1;
  /// Ranking score of the entry (P or S, see MotionGraph::score).
  float score = 0.0f;
  /// Whether this names a transition.
  bool valid() const { return entry >= 0; }
};

/// Keeps the better of two choices; on equal scores the one found first (earlier frame, then
/// table order), so the result does not depend on anything but the data.
inline void keep_best(Choice& best, int32_t entry, int32_t node, float score) {
  if (!best.valid() || score > best.score) best = {entry, node, score};
}

/// Where a guided policy's candidates came from (which counter a transition bumps).
enum class Source {
  /// The look-ahead window from the forced frame (or the first later frame with one).
  scheduled,
  /// The latest frame of the kept run with a usable transition, before the forced frame.
  early,
  /// Every other-clip target was recent.
  recent_fallback,
  /// No other clip was reachable: a transition inside the clip.
  same_clip_fallback,
};

/// Bumps the counter of `stats` that a transition from `source` counts in.
void count_source(Source source, PolicyStats& stats);

/// The frames one step of the walk works on: the kept run of the last segment, the first frame
/// a transition may leave from and the frame the schedule forces a transition at.
struct StepFrames {
  /// Clip of the last segment.
  int32_t clip = 0;
  /// Graph node of the segment's first frame.
  int32_t first = 0;
  /// First graph node a transition may leave from (first + min_segment − 1).
  int32_t earliest = 0;
  /// Last graph node of the segment's kept run.
  int32_t run_end = 0;
  /// Graph node of the scheduled transition (may lie past run_end).
  int32_t forced = 0;
};

/// The state of one walk: the dance being extended, its random stream (seeded from the seed and
/// the number of segments), how often each candidate row was taken, and the run's counters.
class Walker {
 public:
  /// A walk that extends `dance` (which must outlive it) on `graph`.
  Walker(const MotionGraph& graph, const CandidateTable& table, const PolicyOptions& options,
         Composition& dance);

  /// Starts an empty dance: the configured start, the frame most like the example's first
  /// window (example, and global with an example), or a random frame, among the frames where a
  /// segment may start.
  Status start();
  /// Checks that the dance's last segment starts where a segment may start (to extend it).
  Status check_continuation() const;
  /// Draws the next interval and returns the frames of the step out of the last segment.
  StepFrames begin_step();
  /// The frames of a step out of a segment of `clip` starting at graph node `first`, forced
  /// `interval` frames in.
  StepFrames step_frames(int32_t clip, int32_t first, int interval) const;
  /// Appends transition `choice` out of the last segment (which then ends at its source frame).
  void commit_choice(const Choice& choice);
  /// The error of a walk with no transition out of `clip`'s kept run ending at node `run_end`.
  Error dead_end(int32_t clip, int32_t run_end) const;
  /// Ends the last segment max(interval, min_segment) frames in (or at the end of its kept run).
  void finish();

  /// Last node of the kept run of consecutive frames that starts at node v.
  int32_t run_end(int32_t v) const;
  /// Whether `clip` is among the clips of the last avoid_recent segments.
  bool recent(int32_t clip) const;
  /// Whether kept transition `entry`, taken from graph node `from` of the last segment, lands
  /// where the dance played within the novelty memory: a (clip, frame) of the first min_segment
  /// frames its segment plays was played at most options.novelty_memory dance frames before
  /// `from` (always false with the memory off).
  bool stale(int32_t entry, int32_t from) const;
  /// How many times the dance has taken candidate row `row`.
  int visits(int64_t row) const;
  /// Whether kept transition `entry` may be taken at all (it lands where a segment may start).
  bool admissible(int32_t entry) const { return rule_.can_take(entry); }
  /// Whether kept transition `entry` out of a segment of `clip` is a candidate of the schedule:
  /// admissible, and into another clip unless options.same_clip.
  bool candidate(int32_t entry, int32_t clip) const {
    return admissible(entry) && (options_.same_clip || graph_.library->dst_clip[entry] != clip);
  }
  /// The minimum segment rule of this walk.
  const SegmentRule& rule() const { return rule_; }

  /// The graph walked.
  const MotionGraph& graph() const { return graph_; }
  /// The candidate table the graph was built from.
  const CandidateTable& table() const { return table_; }
  /// The policy's options.
  const PolicyOptions& options() const { return options_; }
  /// The dance so far.
  const Composition& dance() const { return dance_; }
  /// The dance's last segment, for a policy that ends it itself.
  CompositionSegment& last_segment() { return dance_.segments.back(); }
  /// Dance frame at which the last segment starts.
  int64_t dance_start() const { return dance_start_; }
  /// Length of the next interval between transitions, drawn from the walk's stream.
  int draw_interval();
  /// The walk's random stream.
  SeededRandom& random() { return random_; }

  /// Counters of this run.
  PolicyStats stats;
  /// Candidates of the current step (reused from step to step).
  std::vector<Choice> candidates;
  /// Candidates of the current step skipped by the anti-cycle rule.
  std::vector<Choice> recent_candidates;
  /// Weights of the random policy's candidates.
  std::vector<double> candidate_weights;

 private:
  int32_t first_kept(int32_t clip) const;
  int32_t first_start(int32_t clip) const;
  Error cannot_start(int32_t clip, int32_t frame) const;
  Result<int32_t> start_clip();
  Status start_like_example(int32_t& clip, int32_t& frame);

  const MotionGraph& graph_;
  const CandidateTable& table_;
  const PolicyOptions& options_;
  Composition& dance_;
  SeededRandom random_;
  SegmentRule rule_;
  std::unordered_map<int64_t, int> visits_;
  int64_t dance_start_ = 0;
  // With the novelty memory on: the dance frame each graph node was last played at (segments
  // before the last one), or kNeverPlayed.
  std::vector<int64_t> played_at_;
  void remember(const CompositionSegment& segment, int64_t dance_start);
};

/// The candidates of one forced transition of a guided policy, out of the kept run
/// frames.earliest … frames.run_end of frames.clip: the usable (candidate, not recent)
/// transitions of frames forced … forced + lookahead − 1; else of the first later frame of the
/// run that has one; else highest's fallbacks (latest frame with a usable one, latest with a
/// candidate, latest with any admissible one). `recent_out` receives the candidates skipped by
/// the anti-cycle rule in the same frames (for the skip counter). False at a dead end.
template <class Recent>
bool gather(const Walker& walker, const StepFrames& frames, const Recent& recent,
            std::vector<Choice>& out, std::vector<Choice>& recent_out, Source& source) {
  out.clear();
  recent_out.clear();
  source = Source::scheduled;
  const MotionGraph& graph = walker.graph();
  const int32_t clip = frames.clip, v0 = frames.earliest, e = frames.run_end;
  auto usable_at = [&](int32_t v) {
    graph.for_each_transition(v, [&](int32_t k) {
      if (!walker.candidate(k, clip)) return;
      (recent(graph.library->dst_clip[k]) ? recent_out : out).push_back({k, v, 0.0f});
    });
  };
  const int32_t from = std::max(frames.forced, v0);
  const int32_t last =
      static_cast<int32_t>(std::min<int64_t>(e, int64_t{from} + walker.options().lookahead - 1));
  for (int32_t v = from; v <= last; ++v) usable_at(v);
  for (int32_t v = last + 1; v <= e && out.empty(); ++v) {
    recent_out.clear();
    usable_at(v);
  }
  if (!out.empty()) return true;
  recent_out.clear();
  for (int32_t v = e; v >= v0 && out.empty(); --v) usable_at(v);
  recent_out.clear();
  if (!out.empty()) {
    source = Source::early;
    return true;
  }
  for (int32_t v = e; v >= v0 && out.empty(); --v) {
    graph.for_each_transition(v, [&](int32_t k) {
      if (walker.candidate(k, clip)) out.push_back({k, v, 0.0f});
    });
  }
  if (!out.empty()) {
    source = Source::recent_fallback;
    return true;
  }
  for (int32_t v = e; v >= v0 && out.empty(); --v) {
    graph.for_each_transition(v, [&](int32_t k) {
      if (walker.admissible(k)) out.push_back({k, v, 0.0f});
    });
  }
  source = Source::same_clip_fallback;
  return !out.empty();
}

/// One transition of highest or random out of the last segment.
Status step_greedy(Walker& walker);
/// One transition of example out of the last segment.
Status step_example(Walker& walker);
/// The global beam search over `transitions` transitions; appends the best dance found.
Status run_global(Walker& walker, int transitions);
/// The composer's `transitions` transitions (policy_compose.cpp).
Status run_compose(Walker& walker, int transitions);

}  // namespace ks::policy_detail
