#include "core/synthesis/compose_must.h"

#include <algorithm>
#include <deque>
#include <string>

namespace ks::policy_detail {
namespace {

// The kept runs of a graph: each node's run's first node, and each run's last node with an
// admissible exit (indexed by the run's first node; first − 1 when it has none).
struct Runs {
  std::vector<int32_t> first, last_exit;
};

Runs kept_runs(const MotionGraph& g, const SegmentRule& rule) {
  const int32_t n = g.node_count();
  Runs r{std::vector<int32_t>(static_cast<size_t>(n), -1),
         std::vector<int32_t>(static_cast<size_t>(n), -1)};
  for (int32_t v = 0; v < n; ++v) {
    if (!g.node_kept[v]) continue;
    const bool continues = v > 0 && g.node_kept[v - 1] && g.node_clip(v - 1) == g.node_clip(v);
    r.first[v] = continues ? r.first[v - 1] : v;
    if (!continues) r.last_exit[v] = v - 1;
    bool exit = false;
    g.for_each_transition(v, [&](int32_t k) { exit = exit || rule.can_take(k); });
    if (exit) r.last_exit[r.first[v]] = v;
  }
  return r;
}

std::string name_of(const PlanMust& m, size_t index) {
  return m.name.empty() ? "must/" + std::to_string(index) : m.name;
}

// Why no segment can play passage `t` whole (it has no entry).
std::string why_not(const MotionGraph& g, const Runs& runs, const MustTarget& t) {
  const int32_t first = g.node(t.must.clip, t.first_played);
  for (int32_t v = first; v <= t.through; ++v) {
    if (!g.node_kept[v] || runs.first[v] != runs.first[first]) {
      return "frame " + std::to_string(g.node_frame(v)) + " is not in the graph";
    }
  }
  if (runs.last_exit[runs.first[first]] < t.through) {
    return "no transition leaves the clip at or after frame " + std::to_string(t.last_played);
  }
  return "no transition lands in the clip at or before frame " + std::to_string(t.first_played) +
         " where a segment may start";
}

// Marks the entries of `t` (hops 0); fails when there are none.
Status mark_entries(const MotionGraph& g, const SegmentRule& rule, const Runs& runs,
                    int max_segment, size_t index, MustTarget& t) {
  const PlanMust& m = t.must;
  const int32_t frames = g.library->frame_counts[static_cast<size_t>(m.clip)];
  const int32_t lo_frame = kWindowHalfWidth, hi_frame = frames - 1 - kWindowHalfWidth;
  const std::string name = name_of(m, index);
  int32_t lo = g.node(m.clip, lo_frame), hi = g.node(m.clip, hi_frame);
  if (m.passage()) {
    t.first_played = std::max(m.first, lo_frame);
    t.last_played = std::min(m.last, hi_frame);
    if (t.first_played > t.last_played) {
      return Error{name + ": the graph plays only frames " + std::to_string(lo_frame) + " to " +
                   std::to_string(hi_frame) + " of the clip (those with a whole window)"};
    }
    t.through = g.node(m.clip, t.last_played);
    hi = g.node(m.clip, t.first_played);
    lo = std::max(lo, hi - max_segment + 1);
  }
  bool any = false;
  for (int32_t u = std::max(lo, 0); hi >= 0 && u <= hi; ++u) {
    if (!rule.can_start(u)) continue;
    const int32_t run = runs.first[u];
    if (t.through >= 0 && (runs.first[t.through] != run || runs.last_exit[run] < t.through)) {
      continue;
    }
    t.hops[u] = 0;
    any = true;
  }
  if (any) return Ok{};
  if (!m.passage())
    return Error{name + ": no segment of the clip can be played at these thresholds"};
  return Error{name + ": no segment can play it whole at these thresholds: " + why_not(g, runs, t)};
}

// Fills hops by a backward search from the entries: a segment starting at u reaches the
// segments its exits u + m − 1 … u + max_segment − 1 (in its run) land on.
void search_back(const MotionGraph& g, const SegmentRule& rule, const Runs& runs, int max_segment,
                 MustTarget& t) {
  const GraphLibrary& lib = *g.library;
  const int32_t n = g.node_count(), m = rule.min_segment();
  // open[u]: the largest node ≤ u still without hops that may start a segment (−1: none), with
  // path compression, so that each node is assigned once.
  std::vector<int32_t> open(static_cast<size_t>(n));
  for (int32_t u = 0; u < n; ++u) open[u] = rule.can_start(u) && !t.entry(u) ? u : u - 1;
  const auto find = [&](int32_t u) {
    int32_t r = u;
    while (r >= 0 && open[r] != r) r = open[r];
    while (u >= 0 && open[u] != u) {
      const int32_t next = open[u];
      open[u] = r;
      u = next;
    }
    return r;
  };
  std::deque<int32_t> queue;
  for (int32_t u = 0; u < n; ++u) {
    if (t.entry(u)) queue.push_back(u);
  }
  while (!queue.empty()) {
    const int32_t w = queue.front();
    queue.pop_front();
    for (int32_t i = lib.in_begin[w]; i < lib.in_begin[w + 1]; ++i) {
      const int32_t v = lib.in_src[i];
      if (!g.node_kept[v] || !g.entry_kept(lib.in_entry[i]) || !rule.can_take(lib.in_entry[i])) {
        continue;
      }
      const int32_t first = std::max(runs.first[v], v - max_segment + 1);
      for (int32_t u = find(v - m + 1); u >= first; u = find(u - 1)) {
        t.hops[u] = t.hops[w] + 1;
        open[u] = u - 1;
        queue.push_back(u);
      }
    }
  }
}

}  // namespace

Result<std::vector<MustTarget>> make_must_targets(const MotionGraph& graph, const SegmentRule& rule,
                                                  const ComposePlan* plan, int max_segment,
                                                  int transitions) {
  std::vector<MustTarget> out;
  if (!plan || plan->must.empty()) return out;
  const Runs runs = kept_runs(graph, rule);
  const int count = static_cast<int>(plan->must.size());
  for (int k = 0; k < count; ++k) {
    MustTarget t;
    t.must = plan->must[static_cast<size_t>(k)];
    t.hops.assign(static_cast<size_t>(graph.node_count()), kUnreachable);
    if (Status s = mark_entries(graph, rule, runs, max_segment, static_cast<size_t>(k), t); !s) {
      return Error{"policy compose: " + s.error().message};
    }
    search_back(graph, rule, runs, max_segment, t);
    // The middle of the must's even share of the run's cuts, one cut early to reach it.
    t.due = std::max(0, static_cast<int>((int64_t{transitions} * (2 * k + 1)) / (2 * count)) - 1);
    out.push_back(std::move(t));
  }
  return out;
}

bool plays_must(const MustTarget& must, int32_t clip, int32_t first, int32_t last) {
  if (clip != must.must.clip) return false;
  return !must.must.passage() || (first <= must.first_played && last >= must.last_played);
}

int musts_played(const std::vector<MustTarget>& musts,
                 std::span<const CompositionSegment> segments) {
  int done = 0;
  for (const CompositionSegment& s : segments) {
    if (done < static_cast<int>(musts.size()) && plays_must(musts[done], s.clip, s.first, s.last)) {
      ++done;
    }
  }
  return done;
}

}  // namespace ks::policy_detail
