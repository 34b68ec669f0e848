// The global policy of policy.h: a beam search over whole dances minimising the accumulated
// style drift Σ (1 − S(reference, destination window)).

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/synthesis/policy_walker.h"
#include "core/synthesis/style_guide.h"

namespace ks::policy_detail {

namespace {

// A partial dance of the beam: its last segment, how it was entered, and what it cost.
struct BeamState {
  int32_t parent = -1;  // state it continues (−1: the composition's last segment)
  int32_t entry = -1;   // library entry taken out of the parent's segment
  int32_t src = -1;     // graph node that transition left from
  int32_t clip = 0;     // clip of this state's segment
  int32_t v0 = 0;       // graph node of the segment's first frame
  int64_t dance_start = 0;
  double cost = 0.0;  // accumulated drift
  int32_t example_frame = -1;
  double score = 0.0;  // S to the reference of the entering transition
  int64_t skips = 0, early = 0, recent_fallbacks = 0, same_fallbacks = 0;
};

// A candidate state of the next beam.
struct Child {
  BeamState state;
  std::vector<int64_t> key;  // what decides the future: start node, dance frame, recent clips
  size_t order = 0;          // generation order, the tie-breaker
};

// The style similarity that a transition's drift is measured by: to the example's window at
// the transition's dance frame, or, without an example, to the dance's first window (then
// fixed, so computed once per entry).
class DriftReference {
 public:
  explicit DriftReference(const Walker& walker)
      : walker_(walker),
        guide_(*walker.options().guide),
        weights_(guide_weights(walker.graph().params)),
        follow_(guide_.has_example()),
        start_(walker.dance().segments.front()),
        cache_(follow_ ? 0 : walker.graph().library->row.size(),
               std::numeric_limits<double>::quiet_NaN()) {}

  // Whether the reference follows an example.
  bool follows_example() const { return follow_; }

  // S of library entry `entry`'s destination window to the reference (example anchor ex).
  Result<double> similarity(int32_t entry, int ex) {
    const CandidateTable& table = walker_.table();
    const int32_t row = walker_.graph().library->row[entry];
    const StyleVectors& dst = guide_.library[table.dst_clip[row]];
    if (follow_) {
      return guide_style_similarity(guide_, weights_, *guide_.example, ex, dst,
                                    table.dst_frame[row]);
    }
    if (std::isnan(cache_[entry])) {
      Result<double> s = guide_style_similarity(guide_, weights_, guide_.library[start_.clip],
                                                start_.first, dst, table.dst_frame[row]);
      if (!s) return s.error();
      cache_[entry] = *s;
    }
    return cache_[entry];
  }

 private:
  const Walker& walker_;
  const StyleGuide& guide_;
  const StyleWeights weights_;
  const bool follow_;
  const CompositionSegment start_;
  std::vector<double> cache_;
};

class BeamSearch {
 public:
  explicit BeamSearch(Walker& walker) : walker_(walker), reference_(walker) {}

  Status run(int transitions) {
    const CompositionSegment& seg = walker_.dance().segments.back();
    BeamState root;
    root.clip = seg.clip;
    root.v0 = walker_.graph().node(seg.clip, seg.first);
    root.dance_start = walker_.dance_start();
    states_.push_back(root);
    beam_ = {0};
    for (int depth = 0; depth < transitions; ++depth) {
      const int length = walker_.draw_interval();
      children_.clear();
      for (int32_t b : beam_) {
        if (Status s = expand(b, length); !s) return s;
      }
      if (children_.empty()) {
        const BeamState& st = states_[beam_.front()];
        return walker_.dead_end(st.clip, walker_.run_end(st.v0));
      }
      select();
    }
    replay();
    return Ok{};
  }

 private:
  // Whether `clip` is among the last avoid_recent segments of the dance ending in state `i`.
  bool recent(int32_t i, int32_t clip) const {
    int k = walker_.options().avoid_recent;
    for (; k > 0 && i >= 0; --k, i = states_[i].parent) {
      if (states_[i].clip == clip) return true;
    }
    // Past the root (the composition's last segment): its earlier segments.
    const std::vector<CompositionSegment>& segments = walker_.dance().segments;
    for (size_t s = segments.size() - 1; k > 0 && s-- > 0; --k) {
      if (segments[s].clip == clip) return true;
    }
    return false;
  }

  // The clips a child of state b's anti-cycle rule will look at (its own is pushed per child).
  void collect_recent_clips(int32_t b) {
    const int avoid = walker_.options().avoid_recent;
    recent_clips_.clear();
    int32_t i = b;
    for (int k = 1; k < avoid && i >= 0; ++k, i = states_[i].parent) {
      recent_clips_.push_back(states_[i].clip);
    }
    const std::vector<CompositionSegment>& segments = walker_.dance().segments;
    for (size_t s = segments.size() - 1;
         i < 0 && static_cast<int>(recent_clips_.size()) + 1 < avoid && s-- > 0;) {
      recent_clips_.push_back(segments[s].clip);
    }
  }

  // The state entered by option `ch` out of state b.
  Result<BeamState> child_of(int32_t b, const Choice& ch, Source source) {
    const BeamState& st = states_[b];
    const GraphLibrary& lib = *walker_.graph().library;
    const int64_t dance_frame = st.dance_start + (ch.node - st.v0);
    const int ex =
        reference_.follows_example() ? walker_.options().guide->example_frame(dance_frame) : -1;
    Result<double> s = reference_.similarity(ch.entry, ex);
    if (!s) return s.error();
    BeamState n;
    n.parent = b;
    n.entry = ch.entry;
    n.src = ch.node;
    n.clip = lib.dst_clip[ch.entry];
    n.v0 = lib.next_node[ch.entry];
    n.dance_start = dance_frame + 1;
    n.cost = st.cost + (1.0 - *s);
    n.example_frame = ex;
    n.score = *s;
    n.skips = st.skips;
    n.early = st.early + (source == Source::early);
    n.recent_fallbacks = st.recent_fallbacks + (source == Source::recent_fallback);
    n.same_fallbacks = st.same_fallbacks + (source == Source::same_clip_fallback);
    return n;
  }

  // Adds the children of state b: one per destination clip, its cheapest option (the earliest
  // on ties). Timing variants of one move would otherwise crowd the beam out (every frame of
  // the look-ahead offers the same clips), leaving it as short-sighted as a greedy walk. A
  // state without options dies; the others go on.
  Status expand(int32_t b, int length) {
    const BeamState& st = states_[b];
    const StepFrames frames = walker_.step_frames(st.clip, st.v0, length);
    Source source;
    if (!gather(
            walker_, frames, [&](int32_t c) { return recent(b, c); }, walker_.candidates,
            walker_.recent_candidates, source)) {
      return Ok{};
    }
    collect_recent_clips(b);
    const size_t first_child = children_.size();
    for (const Choice& ch : walker_.candidates) {
      Result<BeamState> n = child_of(b, ch, source);
      if (!n) return n.error();
      auto same_clip = std::find_if(children_.begin() + first_child, children_.end(),
                                    [&](const Child& x) { return x.state.clip == n->clip; });
      if (same_clip != children_.end()) {
        if (n->cost < same_clip->state.cost) same_clip->state = *n;
        continue;
      }
      children_.push_back({*n, {}, children_.size()});
    }
    for (size_t k = first_child; k < children_.size(); ++k) {
      const BeamState& n = children_[k].state;
      children_[k].key = {n.v0, n.dance_start, n.clip};
      children_[k].key.insert(children_[k].key.end(), recent_clips_.begin(), recent_clips_.end());
    }
    return Ok{};
  }

  // Merges children with the same future (keeping the cheaper, then the earlier), then makes
  // the beam_width cheapest the next beam.
  void select() {
    std::vector<size_t> idx(children_.size());
    for (size_t k = 0; k < idx.size(); ++k) idx[k] = k;
    std::sort(idx.begin(), idx.end(), [&](size_t x, size_t y) {
      const Child &a = children_[x], &c = children_[y];
      if (a.key != c.key) return a.key < c.key;
      if (a.state.cost != c.state.cost) return a.state.cost < c.state.cost;
      return a.order < c.order;
    });
    std::vector<size_t> kept;
    for (size_t k = 0; k < idx.size(); ++k) {
      if (k == 0 || children_[idx[k]].key != children_[idx[k - 1]].key) kept.push_back(idx[k]);
    }
    std::sort(kept.begin(), kept.end(), [&](size_t x, size_t y) {
      const Child &a = children_[x], &c = children_[y];
      if (a.state.cost != c.state.cost) return a.state.cost < c.state.cost;
      return a.order < c.order;
    });
    const size_t width = static_cast<size_t>(walker_.options().beam_width);
    if (kept.size() > width) kept.resize(width);
    beam_.clear();
    for (size_t k : kept) {
      beam_.push_back(static_cast<int32_t>(states_.size()));
      states_.push_back(children_[k].state);
    }
  }

  // Appends the best final state's path (the beam is sorted by cost, ties by generation order)
  // to the dance, with its counters.
  void replay() {
    std::vector<int32_t> path;
    for (int32_t i = beam_.front(); i > 0; i = states_[i].parent) path.push_back(i);
    std::reverse(path.begin(), path.end());
    PolicyStats& stats = walker_.stats;
    for (int32_t i : path) {
      const BeamState& st = states_[i];
      walker_.commit_choice({st.entry, st.src, 0.0f});
      if (reference_.follows_example()) stats.example_frames.push_back(st.example_frame);
      stats.guide_scores.push_back(st.score);
    }
    if (path.empty()) return;
    const BeamState& last = states_[path.back()];
    stats.total_drift = last.cost;
    stats.recent_skips = last.skips;
    stats.early_takes = last.early;
    stats.recent_fallbacks = last.recent_fallbacks;
    stats.same_clip_fallbacks = last.same_fallbacks;
  }

  Walker& walker_;
  DriftReference reference_;
  std::vector<BeamState> states_;
  std::vector<int32_t> beam_;
  std::vector<Child> children_;
  std::vector<int32_t> recent_clips_;
};

}  // namespace

Status run_global(Walker& walker, int transitions) {
  return BeamSearch(walker).run(transitions);
}

}  // namespace ks::policy_detail
