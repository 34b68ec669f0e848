#include "core/synthesis/policy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <vector>

namespace ks {

namespace {

// One possible transition: a library entry of the graph leaving node `node`.
struct Choice {
  int32_t entry = -1;
  int32_t node = -1;
  float score = 0.0f;
  bool valid() const { return entry >= 0; }
};

// Keeps the better of two choices; on equal scores the one found first (earlier frame, then
// table order), so the result does not depend on anything but the data.
void keep_best(Choice& best, int32_t entry, int32_t node, float score) {
  if (!best.valid() || score > best.score) best = {entry, node, score};
}

// Mixes the seed with the number of segments so that each extension point has its own stream.
uint64_t stream_seed(uint64_t seed, size_t segments) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ull * (static_cast<uint64_t>(segments) + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Where a guided policy's candidates came from (which counter a transition bumps).
enum class Source { scheduled, early, recent_fallback, same_clip_fallback };

// The candidates of one forced transition of a guided policy, out of the kept run v0 … e of
// `clip`: the usable (other clip, not recent) transitions of frames forced … forced +
// lookahead − 1; else of the first later frame of the run that has one; else highest's
// fallbacks (latest frame with a usable one, latest with another clip, latest with any).
// `recent_out` receives the other-clip targets skipped by the anti-cycle rule in the same
// frames (for the skip counter). False at a dead end.
template <class Recent>
bool gather(const MotionGraph& g, int32_t clip, int32_t v0, int32_t e, int32_t forced,
            int lookahead, const Recent& recent, std::vector<Choice>& out,
            std::vector<Choice>& recent_out, Source& source) {
  out.clear();
  recent_out.clear();
  source = Source::scheduled;
  auto usable_at = [&](int32_t v) {
    g.for_each_transition(v, [&](int32_t k) {
      const int32_t c = g.library->dst_clip[k];
      if (c == clip) return;
      (recent(c) ? recent_out : out).push_back({k, v, 0.0f});
    });
  };
  const int32_t from = std::max(forced, v0);
  const int32_t last = static_cast<int32_t>(std::min<int64_t>(e, int64_t{from} + lookahead - 1));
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
    g.for_each_transition(v, [&](int32_t k) {
      if (g.library->dst_clip[k] != clip) out.push_back({k, v, 0.0f});
    });
  }
  if (!out.empty()) {
    source = Source::recent_fallback;
    return true;
  }
  for (int32_t v = e; v >= v0 && out.empty(); --v) {
    g.for_each_transition(v, [&](int32_t k) { out.push_back({k, v, 0.0f}); });
  }
  source = Source::same_clip_fallback;
  return !out.empty();
}

void count_source(Source source, PolicyStats& stats) {
  if (source == Source::early) ++stats.early_takes;
  if (source == Source::recent_fallback) ++stats.recent_fallbacks;
  if (source == Source::same_clip_fallback) ++stats.same_clip_fallbacks;
}

// Checks that the guide has what the policy and the graph's method read.
Status check_guide(const MotionGraph& g, const PolicyOptions& o) {
  if (o.kind != PolicyKind::example && o.kind != PolicyKind::global) return Ok{};
  const std::string name = policy_name(o.kind);
  const StyleGuide* guide = o.guide;
  if (!guide) return Error{"policy " + name + ": needs a style guide (library style vectors)"};
  const bool mg = g.params.method == GraphMethod::mg;
  const size_t clips = static_cast<size_t>(g.clip_count());
  const bool need_vectors = o.kind == PolicyKind::global || !mg;
  if (need_vectors && guide->library.size() != clips) {
    return Error{"policy " + name + ": the guide has style vectors for " +
                 std::to_string(guide->library.size()) + " clips, the graph has " +
                 std::to_string(clips)};
  }
  if (o.kind == PolicyKind::example && !guide->has_example()) {
    return Error{"policy example: the guide has no example clip"};
  }
  if (guide->has_example() && need_vectors && !guide->example) {
    return Error{"policy " + name + ": the guide has no style vectors of the example"};
  }
  if (guide->example && guide->example->rows() == 0) {
    return Error{"policy " + name + ": the example is too short for one window"};
  }
  if (o.kind == PolicyKind::example && mg) {
    if (guide->example_motion.frame_count < kWindowLength) {
      return Error{
          "policy example: the example motion is missing or shorter than one 35-frame "
          "window"};
    }
    if (guide->library_motions.size() != clips) {
      return Error{"policy example: mg needs the library motions in the guide"};
    }
    if (!(guide->distance_max > guide->distance_min)) {
      return Error{"policy example: the guide's posture distance range is empty"};
    }
  }
  return Ok{};
}

class Walker {
 public:
  Walker(const MotionGraph& g, const CandidateTable& t, const PolicyOptions& o, Composition& c)
      : g_(g), t_(t), o_(o), c_(c), rng_(stream_seed(o.seed, c.segments.size())) {
    for (const CompositionTransition& tr : c.transitions) ++visits_[tr.candidate_row];
    for (size_t k = 0; k + 1 < c.segments.size(); ++k) dance_start_ += c.segments[k].length();
  }

  Status start() {
    int32_t clip = o_.start_clip;
    if (clip < 0) {
      std::vector<int32_t> clips;
      for (int32_t a = 0; a < g_.clip_count(); ++a) {
        if (first_kept(a) >= 0) clips.push_back(a);
      }
      if (clips.empty()) return Error{"policy: the graph has no kept frame"};
      clip = clips[rng_.below(clips.size())];
    } else if (clip >= g_.clip_count() || first_kept(clip) < 0) {
      return Error{"policy: start clip " + std::to_string(clip) + " has no kept frame"};
    }
    int32_t frame = o_.start_frame;
    const bool follow = o_.kind == PolicyKind::example ||
                        (o_.kind == PolicyKind::global && o_.guide->has_example());
    if (frame < 0 && follow) {
      // The kept frame most like the example's first window (within the start clip if given).
      const int ex = o_.guide->example_frame(0);
      double best = -std::numeric_limits<double>::infinity();
      const int32_t c0 = o_.start_clip < 0 ? 0 : o_.start_clip;
      const int32_t c1 = o_.start_clip < 0 ? g_.clip_count() : o_.start_clip + 1;
      for (int32_t v = g_.library->clip_node_begin[c0]; v < g_.library->clip_node_begin[c1]; ++v) {
        if (!g_.node_kept[v]) continue;
        Result<double> s =
            example_similarity(*o_.guide, g_.params, ex, g_.node_clip(v), g_.node_frame(v));
        if (!s) return s.error();
        if (*s > best) {
          best = *s;
          clip = g_.node_clip(v);
          frame = g_.node_frame(v);
        }
      }
    }
    if (frame < 0) {
      std::vector<int32_t> frames;
      const GraphLibrary& lib = *g_.library;
      for (int32_t v = lib.clip_node_begin[clip]; v < lib.clip_node_begin[clip + 1]; ++v) {
        if (g_.node_kept[v]) frames.push_back(g_.node_frame(v));
      }
      frame = frames[rng_.below(frames.size())];
    } else if (!g_.kept(clip, frame)) {
      return Error{"policy: start frame " + std::to_string(frame) + " of clip " +
                   std::to_string(clip) + " is not in the graph"};
    }
    c_.segments.push_back({clip, frame, frame});
    dance_start_ = 0;
    return Ok{};
  }

  // Example: one transition out of the last segment, chosen by similarity to the example.
  Status step_example() {
    CompositionSegment& seg = c_.segments.back();
    const int32_t v0 = g_.node(seg.clip, seg.first);
    const int32_t e = run_end(v0);
    const int32_t forced =
        v0 + static_cast<int32_t>(rng_.between(o_.min_interval, o_.max_interval)) - 1;
    Source source;
    if (!gather(
            g_, seg.clip, v0, e, forced, o_.lookahead, [&](int32_t c) { return recent(c); },
            options_, recent_, source)) {
      return dead_end(seg.clip, e);
    }
    // Scores every option against the example window at its own dance frame.
    auto score = [&](const Choice& ch, int& ex) -> Result<double> {
      ex = o_.guide->example_frame(dance_start_ + (g_.node_frame(ch.node) - seg.first));
      const int32_t row = g_.library->row[ch.entry];
      return example_similarity(*o_.guide, g_.params, ex, t_.dst_clip[row], t_.dst_frame[row]);
    };
    size_t best = 0;
    double best_score = -std::numeric_limits<double>::infinity();
    int best_ex = -1;
    for (size_t i = 0; i < options_.size(); ++i) {
      int ex = -1;
      Result<double> s = score(options_[i], ex);
      if (!s) return s.error();
      if (*s > best_score) {
        best_score = *s;
        best = i;
        best_ex = ex;
      }
    }
    for (const Choice& ch : recent_) {
      int ex = -1;
      Result<double> s = score(ch, ex);
      if (!s) return s.error();
      if (*s > best_score) {
        ++stats.recent_skips;
        break;
      }
    }
    count_source(source, stats);
    stats.example_frames.push_back(best_ex);
    stats.guide_scores.push_back(best_score);
    commit_choice(options_[best]);
    return Ok{};
  }

  // Global: the beam search over `transitions` transitions; appends the best dance found.
  Status run_global(int transitions);

  // Takes one transition out of the last segment.
  Status step() {
    CompositionSegment& seg = c_.segments.back();
    const int32_t v0 = g_.node(seg.clip, seg.first);
    const int32_t e = run_end(v0);
    const int32_t forced =
        v0 + static_cast<int32_t>(rng_.between(o_.min_interval, o_.max_interval)) - 1;
    Choice take;
    if (o_.kind == PolicyKind::highest) {
      for (int32_t v = std::max(forced, v0); v <= e && !take.valid(); ++v) {
        Choice usable, other;
        g_.for_each_transition(v, [&](int32_t k) {
          const int32_t clip = g_.library->dst_clip[k];
          if (clip == seg.clip) return;
          const float s = g_.score(k);
          keep_best(other, k, v, s);
          if (!recent(clip)) keep_best(usable, k, v, s);
        });
        if (usable.valid()) {
          take = usable;
          if (other.score > usable.score) ++stats.recent_skips;
        }
      }
    } else {
      const int32_t last = std::min<int64_t>(e, int64_t{std::max(forced, v0)} + o_.lookahead - 1);
      std::vector<Choice>& options = options_;
      std::vector<double>& weights = weights_;
      options.clear();
      weights.clear();
      for (int32_t v = std::max(forced, v0); v <= last; ++v) {
        g_.for_each_transition(v, [&](int32_t k) {
          const int32_t clip = g_.library->dst_clip[k];
          if (clip == seg.clip || recent(clip)) return;
          options.push_back({k, v, g_.score(k)});
          const auto it = visits_.find(g_.library->row[k]);
          weights.push_back(1.0 / (1.0 + (it == visits_.end() ? 0 : it->second)));
        });
      }
      if (!options.empty()) {
        double total = 0.0;
        for (double w : weights) total += w;
        double x = rng_.unit() * total;
        size_t i = 0;
        while (i + 1 < options.size() && x >= weights[i]) x -= weights[i++];
        take = options[i];
      }
    }
    if (!take.valid()) {
      // Fallbacks: play as long as the kept run allows, i.e. take the best transition of the
      // latest frame (searching back from the end of the run) that has a usable one; failing
      // that, the latest frame with any other-clip target; then any transition at all.
      Choice usable, other, any;
      for (int32_t v = e; v >= v0 && !usable.valid(); --v) {
        Choice u, o, a;
        g_.for_each_transition(v, [&](int32_t k) {
          const int32_t clip = g_.library->dst_clip[k];
          const float s = g_.score(k);
          keep_best(a, k, v, s);
          if (clip == seg.clip) return;
          keep_best(o, k, v, s);
          if (!recent(clip)) keep_best(u, k, v, s);
        });
        if (u.valid()) usable = u;
        if (!other.valid() && o.valid()) other = o;
        if (!any.valid() && a.valid()) any = a;
      }
      if (usable.valid()) {
        take = usable;
        ++stats.early_takes;
      } else if (other.valid()) {
        take = other;
        ++stats.recent_fallbacks;
      } else if (any.valid()) {
        take = any;
        ++stats.same_clip_fallbacks;
      } else {
        return dead_end(seg.clip, e);
      }
    }
    commit_choice(take);
    return Ok{};
  }

  // Appends transition `ch` out of the last segment (which then ends at ch's source frame).
  void commit_choice(const Choice& ch) {
    CompositionSegment& seg = c_.segments.back();
    const int32_t row = g_.library->row[ch.entry];
    CompositionTransition tr = transition_from_candidate(t_, row, g_.score(ch.entry));
    seg.last = g_.node_frame(ch.node);
    dance_start_ += seg.length();
    c_.transitions.push_back(tr);
    c_.segments.push_back({tr.dst_clip, tr.dst_frame + 1, tr.dst_frame + 1});
    ++visits_[row];
    ++stats.transitions;
  }

  Error dead_end(int32_t clip, int32_t e) const {
    return Error{"policy: dead end at clip " + std::to_string(clip) + " frame " +
                 std::to_string(g_.node_frame(e)) + " (the graph is not pruned?)"};
  }

  // Ends the last segment one interval in (or at the end of its kept run).
  void finish() {
    CompositionSegment& seg = c_.segments.back();
    const int32_t v0 = g_.node(seg.clip, seg.first);
    const int32_t e = run_end(v0);
    const int32_t length = static_cast<int32_t>(rng_.between(o_.min_interval, o_.max_interval));
    seg.last = g_.node_frame(std::min(e, v0 + length - 1));
  }

  PolicyStats stats;

 private:
  int32_t first_kept(int32_t clip) const {
    const GraphLibrary& lib = *g_.library;
    for (int32_t v = lib.clip_node_begin[clip]; v < lib.clip_node_begin[clip + 1]; ++v) {
      if (g_.node_kept[v]) return v;
    }
    return -1;
  }

  // Last node of the kept run of consecutive frames that starts at v.
  int32_t run_end(int32_t v) const {
    const int32_t end = g_.library->clip_node_begin[g_.node_clip(v) + 1];
    while (v + 1 < end && g_.node_kept[v + 1]) ++v;
    return v;
  }

  // Whether `clip` is among the clips of the last avoid_recent segments.
  bool recent(int32_t clip) const {
    const size_t n = c_.segments.size();
    const size_t k = std::min<size_t>(n, static_cast<size_t>(o_.avoid_recent));
    for (size_t i = n - k; i < n; ++i) {
      if (c_.segments[i].clip == clip) return true;
    }
    return false;
  }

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

  // Whether `clip` is among the last avoid_recent segments of the dance ending in state `i`.
  bool beam_recent(const std::vector<BeamState>& states, int32_t i, int32_t clip) const {
    int k = o_.avoid_recent;
    for (; k > 0 && i >= 0; --k, i = states[i].parent) {
      if (states[i].clip == clip) return true;
    }
    // Past the root (the composition's last segment): its earlier segments.
    for (size_t s = c_.segments.size() - 1; k > 0 && s-- > 0; --k) {
      if (c_.segments[s].clip == clip) return true;
    }
    return false;
  }

  const MotionGraph& g_;
  const CandidateTable& t_;
  const PolicyOptions& o_;
  Composition& c_;
  SeededRandom rng_;
  std::unordered_map<int64_t, int> visits_;
  std::vector<Choice> options_;
  std::vector<Choice> recent_;
  std::vector<double> weights_;
  // Dance frame at which the last segment starts.
  int64_t dance_start_ = 0;
};

Status Walker::run_global(int transitions) {
  const StyleGuide& guide = *o_.guide;
  const StyleWeights weights = guide_weights(g_.params);
  const bool follow = guide.has_example();
  const CompositionSegment& start = c_.segments.front();
  const StyleVectors& start_vectors = guide.library[start.clip];
  // Without an example the reference is fixed, so the drift of an entry is computed once.
  std::vector<double> drift_cache(follow ? 0 : g_.library->row.size(),
                                  std::numeric_limits<double>::quiet_NaN());
  auto similarity = [&](int32_t entry, int ex) -> Result<double> {
    const int32_t row = g_.library->row[entry];
    const StyleVectors& dst = guide.library[t_.dst_clip[row]];
    if (follow) {
      return guide_style_similarity(guide, weights, *guide.example, ex, dst, t_.dst_frame[row]);
    }
    if (std::isnan(drift_cache[entry])) {
      Result<double> s = guide_style_similarity(guide, weights, start_vectors, start.first, dst,
                                                t_.dst_frame[row]);
      if (!s) return s.error();
      drift_cache[entry] = *s;
    }
    return drift_cache[entry];
  };

  std::vector<BeamState> states;
  {
    BeamState root;
    const CompositionSegment& seg = c_.segments.back();
    root.clip = seg.clip;
    root.v0 = g_.node(seg.clip, seg.first);
    root.dance_start = dance_start_;
    states.push_back(root);
  }
  std::vector<int32_t> beam = {0};
  struct Child {
    BeamState state;
    std::vector<int64_t> key;  // what decides the future: start node, dance frame, recent clips
    size_t order = 0;          // generation order, the tie-breaker
  };
  std::vector<Child> children;
  std::vector<int32_t> recent_clips;
  for (int depth = 0; depth < transitions; ++depth) {
    const int length = static_cast<int>(rng_.between(o_.min_interval, o_.max_interval));
    children.clear();
    for (int32_t b : beam) {
      const BeamState& st = states[b];
      const int32_t e = run_end(st.v0);
      Source source;
      if (!gather(
              g_, st.clip, st.v0, e, st.v0 + length - 1, o_.lookahead,
              [&](int32_t c) { return beam_recent(states, b, c); }, options_, recent_, source)) {
        continue;  // this partial dance dies; the others go on
      }
      // The clips the child's anti-cycle rule will look at (its own is pushed per child).
      recent_clips.clear();
      int32_t i = b;
      for (int k = 1; k < o_.avoid_recent && i >= 0; ++k, i = states[i].parent) {
        recent_clips.push_back(states[i].clip);
      }
      for (size_t s = c_.segments.size() - 1;
           i < 0 && static_cast<int>(recent_clips.size()) + 1 < o_.avoid_recent && s-- > 0;) {
        recent_clips.push_back(c_.segments[s].clip);
      }
      // One child per destination clip: its cheapest option (the earliest on ties). Timing
      // variants of one move would otherwise crowd the beam out (every frame of the look-ahead
      // offers the same clips), leaving it as short-sighted as a greedy walk.
      const size_t first_child = children.size();
      for (const Choice& ch : options_) {
        const int64_t dance_frame = st.dance_start + (ch.node - st.v0);
        const int ex = follow ? guide.example_frame(dance_frame) : -1;
        Result<double> s = similarity(ch.entry, ex);
        if (!s) return s.error();
        Child child;
        BeamState& n = child.state;
        n.parent = b;
        n.entry = ch.entry;
        n.src = ch.node;
        n.clip = g_.library->dst_clip[ch.entry];
        n.v0 = g_.library->next_node[ch.entry];
        n.dance_start = dance_frame + 1;
        n.cost = st.cost + (1.0 - *s);
        n.example_frame = ex;
        n.score = *s;
        n.skips = st.skips;
        n.early = st.early + (source == Source::early);
        n.recent_fallbacks = st.recent_fallbacks + (source == Source::recent_fallback);
        n.same_fallbacks = st.same_fallbacks + (source == Source::same_clip_fallback);
        auto same_clip = std::find_if(children.begin() + first_child, children.end(),
                                      [&](const Child& x) { return x.state.clip == n.clip; });
        if (same_clip != children.end()) {
          if (n.cost < same_clip->state.cost) same_clip->state = n;
          continue;
        }
        child.order = children.size();
        children.push_back(std::move(child));
      }
      for (size_t k = first_child; k < children.size(); ++k) {
        const BeamState& n = children[k].state;
        children[k].key = {n.v0, n.dance_start, n.clip};
        children[k].key.insert(children[k].key.end(), recent_clips.begin(), recent_clips.end());
      }
    }
    if (children.empty()) {
      const BeamState& st = states[beam.front()];
      return dead_end(st.clip, run_end(st.v0));
    }
    // Merge states with the same future (keep the cheaper, then the earlier), then keep the
    // beam_width cheapest.
    std::vector<size_t> idx(children.size());
    for (size_t k = 0; k < idx.size(); ++k) idx[k] = k;
    std::sort(idx.begin(), idx.end(), [&](size_t x, size_t y) {
      const Child &a = children[x], &c = children[y];
      if (a.key != c.key) return a.key < c.key;
      if (a.state.cost != c.state.cost) return a.state.cost < c.state.cost;
      return a.order < c.order;
    });
    std::vector<size_t> kept;
    for (size_t k = 0; k < idx.size(); ++k) {
      if (k == 0 || children[idx[k]].key != children[idx[k - 1]].key) kept.push_back(idx[k]);
    }
    std::sort(kept.begin(), kept.end(), [&](size_t x, size_t y) {
      const Child &a = children[x], &c = children[y];
      if (a.state.cost != c.state.cost) return a.state.cost < c.state.cost;
      return a.order < c.order;
    });
    if (kept.size() > static_cast<size_t>(o_.beam_width)) kept.resize(o_.beam_width);
    beam.clear();
    for (size_t k : kept) {
      beam.push_back(static_cast<int32_t>(states.size()));
      states.push_back(children[k].state);
    }
  }
  // Best final state (the beam is sorted by cost, ties by generation order); replay its path.
  std::vector<int32_t> path;
  for (int32_t i = beam.front(); i > 0; i = states[i].parent) path.push_back(i);
  std::reverse(path.begin(), path.end());
  for (int32_t i : path) {
    const BeamState& st = states[i];
    commit_choice({st.entry, st.src, 0.0f});
    if (follow) stats.example_frames.push_back(st.example_frame);
    stats.guide_scores.push_back(st.score);
  }
  if (!path.empty()) {
    const BeamState& last = states[path.back()];
    stats.total_drift = last.cost;
    stats.recent_skips = last.skips;
    stats.early_takes = last.early;
    stats.recent_fallbacks = last.recent_fallbacks;
    stats.same_clip_fallbacks = last.same_fallbacks;
  }
  return Ok{};
}

}  // namespace

const char* policy_name(PolicyKind kind) {
  switch (kind) {
    case PolicyKind::highest:
      return "highest";
    case PolicyKind::random:
      return "random";
    case PolicyKind::example:
      return "example";
    case PolicyKind::global:
      return "global";
  }
  return "?";
}

Result<PolicyKind> parse_policy(const std::string& name) {
  for (PolicyKind k :
       {PolicyKind::highest, PolicyKind::random, PolicyKind::example, PolicyKind::global}) {
    if (name == policy_name(k)) return k;
  }
  return Error{"unknown policy '" + name + "' (expected highest, random, example or global)"};
}

Status validate_policy_options(const PolicyOptions& o) {
  if (o.kind != PolicyKind::highest && o.kind != PolicyKind::random &&
      o.kind != PolicyKind::example && o.kind != PolicyKind::global) {
    return Error{"policy: unknown selection rule"};
  }
  if (o.beam_width < 1) return Error{"policy: beam_width must be >= 1"};
  if ((o.kind == PolicyKind::example || o.kind == PolicyKind::global) && !o.guide) {
    return Error{std::string("policy ") + policy_name(o.kind) +
                 ": needs a style guide (library style vectors" +
                 (o.kind == PolicyKind::example ? " and an example clip)" : ")")};
  }
  if (o.min_interval < 1 || o.max_interval < o.min_interval) {
    return Error{"policy: intervals must satisfy 1 <= min <= max"};
  }
  if (o.avoid_recent < 0) return Error{"policy: avoid_recent must be >= 0"};
  if (o.lookahead < 1) return Error{"policy: lookahead must be >= 1"};
  if (o.start_frame >= 0 && o.start_clip < 0) {
    return Error{"policy: a start frame needs a start clip"};
  }
  return Ok{};
}

Status extend_composition(const MotionGraph& graph, const CandidateTable& table,
                          const PolicyOptions& options, int transitions, Composition& composition,
                          PolicyStats* stats) {
  if (Status s = validate_policy_options(options); !s) return s;
  if (transitions < 0) return Error{"policy: negative number of transitions"};
  if (!graph.library) return Error{"policy: the graph was never built"};
  if (static_cast<int64_t>(table.size()) != graph.stats.candidates) {
    return Error{"policy: the candidate table is not the one the graph was built from"};
  }
  if (Status s = validate_composition(composition, graph.library->frame_counts); !s) return s;
  if (Status s = check_guide(graph, options); !s) return s;
  Composition next = composition;
  Walker walker(graph, table, options, next);
  if (next.segments.empty()) {
    if (Status s = walker.start(); !s) return s;
  } else if (!graph.kept(next.segments.back().clip, next.segments.back().first)) {
    return Error{"policy: the composition does not end on a frame of the graph"};
  }
  if (options.kind == PolicyKind::global) {
    if (Status s = walker.run_global(transitions); !s) return s;
  } else {
    for (int n = 0; n < transitions; ++n) {
      Status s = options.kind == PolicyKind::example ? walker.step_example() : walker.step();
      if (!s) return s;
    }
  }
  walker.finish();
  if (stats) *stats = walker.stats;
  composition = std::move(next);
  return Ok{};
}

Result<Composition> compose(const MotionGraph& graph, const CandidateTable& table,
                            const PolicyOptions& options, int transitions, PolicyStats* stats) {
  Composition c;
  if (Status s = extend_composition(graph, table, options, transitions, c, stats); !s) {
    return s.error();
  }
  return c;
}

}  // namespace ks
