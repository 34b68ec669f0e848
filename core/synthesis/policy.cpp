#include "core/synthesis/policy.h"

#include <algorithm>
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

class Walker {
 public:
  Walker(const MotionGraph& g, const CandidateTable& t, const PolicyOptions& o, Composition& c)
      : g_(g), t_(t), o_(o), c_(c), rng_(stream_seed(o.seed, c.segments.size())) {
    for (const CompositionTransition& tr : c.transitions) ++visits_[tr.candidate_row];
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
    return Ok{};
  }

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
        return Error{"policy: dead end at clip " + std::to_string(seg.clip) + " frame " +
                     std::to_string(g_.node_frame(e)) + " (the graph is not pruned?)"};
      }
    }
    const int32_t row = g_.library->row[take.entry];
    CompositionTransition tr = transition_from_candidate(t_, row, take.score);
    seg.last = g_.node_frame(take.node);
    c_.transitions.push_back(tr);
    c_.segments.push_back({tr.dst_clip, tr.dst_frame + 1, tr.dst_frame + 1});
    ++visits_[row];
    ++stats.transitions;
    return Ok{};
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

  const MotionGraph& g_;
  const CandidateTable& t_;
  const PolicyOptions& o_;
  Composition& c_;
  SeededRandom rng_;
  std::unordered_map<int64_t, int> visits_;
  std::vector<Choice> options_;
  std::vector<double> weights_;
};

}  // namespace

const char* policy_name(PolicyKind kind) {
  switch (kind) {
    case PolicyKind::highest:
      return "highest";
    case PolicyKind::random:
      return "random";
  }
  return "?";
}

Result<PolicyKind> parse_policy(const std::string& name) {
  for (PolicyKind k : {PolicyKind::highest, PolicyKind::random}) {
    if (name == policy_name(k)) return k;
  }
  return Error{"unknown policy '" + name + "' (expected highest or random)"};
}

Status validate_policy_options(const PolicyOptions& o) {
  if (o.kind != PolicyKind::highest && o.kind != PolicyKind::random) {
    return Error{"policy: unknown selection rule"};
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
  Composition next = composition;
  Walker walker(graph, table, options, next);
  if (next.segments.empty()) {
    if (Status s = walker.start(); !s) return s;
  } else if (!graph.kept(next.segments.back().clip, next.segments.back().first)) {
    return Error{"policy: the composition does not end on a frame of the graph"};
  }
  for (int n = 0; n < transitions; ++n) {
    if (Status s = walker.step(); !s) return s;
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
