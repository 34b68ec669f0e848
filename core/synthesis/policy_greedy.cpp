// The greedy policies of policy.h: highest, random and example each choose one transition at a
// time, at the scheduled frame, out of the last segment.

#include <algorithm>
#include <limits>
#include <vector>

#include "core/synthesis/policy_walker.h"
#include "core/synthesis/style_guide.h"

namespace ks::policy_detail {

namespace {

// Highest: the best usable transition (neither into a recent clip nor, with the novelty memory,
// onto frames just played) of the first frame at or after the forced one (and the earliest one
// the segment may leave from) that has one; counts a skip when a recent target scored better,
// and a novelty skip when a target the memory avoids did.
Choice highest_choice(Walker& walker, const StepFrames& f) {
  const MotionGraph& graph = walker.graph();
  Choice take;
  for (int32_t v = std::max(f.forced, f.earliest); v <= f.run_end && !take.valid(); ++v) {
    Choice usable, other, new_clip;
    graph.for_each_transition(v, [&](int32_t k) {
      if (!walker.candidate(k, f.clip)) return;
      const float s = graph.score(k);
      keep_best(other, k, v, s);
      if (walker.recent(graph.library->dst_clip[k])) return;
      keep_best(new_clip, k, v, s);
      if (!walker.stale(k, v)) keep_best(usable, k, v, s);
    });
    if (usable.valid()) {
      take = usable;
      if (other.score > new_clip.score) ++walker.stats.recent_skips;
      if (new_clip.score > usable.score) ++walker.stats.novelty_skips;
    }
  }
  return take;
}

// Random: among the usable transitions of the look-ahead window, one drawn with weight
// 1 / (1 + times it was already taken); none when the window has no usable transition.
Choice random_choice(Walker& walker, const StepFrames& f) {
  const MotionGraph& graph = walker.graph();
  const int32_t from = std::max(f.forced, f.earliest);
  const int32_t last = std::min<int64_t>(f.run_end, int64_t{from} + walker.options().lookahead - 1);
  std::vector<Choice>& options = walker.candidates;
  std::vector<double>& weights = walker.candidate_weights;
  options.clear();
  weights.clear();
  for (int32_t v = from; v <= last; ++v) {
    graph.for_each_transition(v, [&](int32_t k) {
      if (!walker.candidate(k, f.clip) || walker.recent(graph.library->dst_clip[k])) return;
      if (walker.stale(k, v)) return;
      options.push_back({k, v, graph.score(k)});
      weights.push_back(1.0 / (1.0 + walker.visits(graph.library->row[k])));
    });
  }
  if (options.empty()) return {};
  double total = 0.0;
  for (double w : weights) total += w;
  double x = walker.random().unit() * total;
  size_t i = 0;
  while (i + 1 < options.size() && x >= weights[i]) x -= weights[i++];
  return options[i];
}

// Fallbacks: play as long as the kept run allows, i.e. take the best transition of the latest
// frame (searching back from the end of the run to the earliest frame the segment may leave
// from) that has a usable one (neither recent nor, with the novelty memory, stale); failing that,
// the latest frame with any candidate (recent, stale or not); then any admissible transition at
// all.
Status fallback_choice(Walker& walker, const StepFrames& f, Choice& take) {
  const MotionGraph& graph = walker.graph();
  Choice usable, other, any;
  for (int32_t v = f.run_end; v >= f.earliest && !usable.valid(); --v) {
    Choice u, o, a;
    graph.for_each_transition(v, [&](int32_t k) {
      if (!walker.admissible(k)) return;
      const float s = graph.score(k);
      keep_best(a, k, v, s);
      if (!walker.candidate(k, f.clip)) return;
      keep_best(o, k, v, s);
      if (!walker.recent(graph.library->dst_clip[k]) && !walker.stale(k, v)) keep_best(u, k, v, s);
    });
    if (u.valid()) usable = u;
    if (!other.valid() && o.valid()) other = o;
    if (!any.valid() && a.valid()) any = a;
  }
  if (usable.valid()) {
    take = usable;
    ++walker.stats.early_takes;
  } else if (other.valid()) {
    take = other;
    ++walker.stats.recent_fallbacks;
  } else if (any.valid()) {
    take = any;
    ++walker.stats.same_clip_fallbacks;
  } else {
    return walker.dead_end(f.clip, f.run_end);
  }
  return Ok{};
}

}  // namespace

Status step_greedy(Walker& walker) {
  const StepFrames f = walker.begin_step();
  Choice take = walker.options().kind == PolicyKind::highest ? highest_choice(walker, f)
                                                             : random_choice(walker, f);
  if (!take.valid()) {
    if (Status s = fallback_choice(walker, f, take); !s) return s;
  }
  walker.commit_choice(take);
  return Ok{};
}

Status step_example(Walker& walker) {
  const StepFrames f = walker.begin_step();
  const PolicyOptions& o = walker.options();
  Source source;
  if (!gather(
          walker, f, [&](int32_t c) { return walker.recent(c); }, walker.candidates,
          walker.recent_candidates, source)) {
    return walker.dead_end(f.clip, f.run_end);
  }
  // Scores every option against the example window at its own dance frame.
  const MotionGraph& graph = walker.graph();
  const CandidateTable& table = walker.table();
  const int32_t seg_first = walker.dance().segments.back().first;
  auto score = [&](const Choice& ch, int& ex) -> Result<double> {
    ex = o.guide->example_frame(walker.dance_start() + (graph.node_frame(ch.node) - seg_first));
    const int32_t row = graph.library->row[ch.entry];
    return example_similarity(*o.guide, graph.params, ex, table.dst_clip[row],
                              table.dst_frame[row]);
  };
  size_t best = 0;
  double best_score = -std::numeric_limits<double>::infinity();
  int best_ex = -1;
  for (size_t i = 0; i < walker.candidates.size(); ++i) {
    int ex = -1;
    Result<double> s = score(walker.candidates[i], ex);
    if (!s) return s.error();
    if (*s > best_score) {
      best_score = *s;
      best = i;
      best_ex = ex;
    }
  }
  for (const Choice& ch : walker.recent_candidates) {
    int ex = -1;
    Result<double> s = score(ch, ex);
    if (!s) return s.error();
    if (*s > best_score) {
      ++walker.stats.recent_skips;
      break;
    }
  }
  count_source(source, walker.stats);
  walker.stats.example_frames.push_back(best_ex);
  walker.stats.guide_scores.push_back(best_score);
  walker.commit_choice(walker.candidates[best]);
  return Ok{};
}

}  // namespace ks::policy_detail
