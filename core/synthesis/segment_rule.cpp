#include "core/synthesis/segment_rule.h"

#include <algorithm>

namespace ks {

namespace {

// The fixed point's working arrays, one value per graph node.
struct RuleState {
  std::vector<int32_t> run_first;  // first node of the node's kept run
  std::vector<int32_t> exits;      // kept transitions from the node into startable nodes
  std::vector<int32_t>
      last_exit;  // per run (at its first node): last node with exits, or first − 1
  std::vector<int32_t> dropped;  // worklist of nodes that can no longer start a segment
};

// Marks every kept node of an allowed clip as a start, finds the runs and counts each node's
// transitions into starts.
void initial_state(const MotionGraph& graph, const std::vector<bool>& allowed,
                   std::vector<uint8_t>& start, RuleState& s) {
  const GraphLibrary& lib = *graph.library;
  const int32_t n = graph.node_count();
  s.run_first.assign(n, -1);
  s.exits.assign(n, 0);
  s.last_exit.assign(n, -1);
  for (int32_t v = 0; v < n; ++v) {
    if (!graph.node_kept[v]) continue;
    const bool continues =
        v > 0 && graph.node_kept[v - 1] && lib.node_clip[v - 1] == lib.node_clip[v];
    s.run_first[v] = continues ? s.run_first[v - 1] : v;
    const size_t clip = static_cast<size_t>(lib.node_clip[v]);
    start[v] = allowed.empty() || (clip < allowed.size() && allowed[clip]) ? 1 : 0;
  }
  for (int32_t v = 0; v < n; ++v) {
    if (!graph.node_kept[v]) continue;
    graph.for_each_transition(v, [&](int32_t k) { s.exits[v] += start[lib.next_node[k]]; });
    const int32_t r = s.run_first[v];
    if (r == v) s.last_exit[r] = r - 1;
    if (s.exits[v] > 0) s.last_exit[r] = v;
  }
}

// Drops the starts of run r (first node r) past the last one that can still reach its run's
// last usable exit (last_exit − m + 1), from node `to` down.
void drop_tail(int32_t r, int32_t to, int min_segment, std::vector<uint8_t>& start, RuleState& s) {
  const int32_t threshold = s.last_exit[r] - min_segment + 1;
  for (int32_t u = to; u > threshold && u >= r; --u) {
    if (!start[u]) continue;
    start[u] = 0;
    s.dropped.push_back(u);
  }
}

}  // namespace

SegmentRule::SegmentRule(const MotionGraph& graph, int min_segment,
                         const std::vector<bool>& allowed)
    : graph_(graph), min_segment_(std::max(min_segment, 1)) {
  const GraphLibrary& lib = *graph.library;
  const int32_t n = graph.node_count();
  start_.assign(n, 0);
  RuleState s;
  initial_state(graph, allowed, start_, s);
  for (int32_t v = n - 1; v >= 0; --v) {
    const bool run_last =
        graph.node_kept[v] && (v + 1 == n || s.run_first[v + 1] != s.run_first[v]);
    if (run_last) drop_tail(s.run_first[v], v, min_segment_, start_, s);
  }
  while (!s.dropped.empty()) {
    const int32_t w = s.dropped.back();
    s.dropped.pop_back();
    for (int32_t i = lib.in_begin[w]; i < lib.in_begin[w + 1]; ++i) {
      const int32_t v = lib.in_src[i];
      if (!graph.node_kept[v] || !graph.entry_kept(lib.in_entry[i])) continue;
      if (--s.exits[v] > 0) continue;
      const int32_t r = s.run_first[v];
      if (s.last_exit[r] != v) continue;
      // The run's last usable exit is gone: find the one before it and drop what it cannot reach.
      int32_t last = v - 1;
      while (last >= r && s.exits[last] == 0) --last;
      s.last_exit[r] = last;
      drop_tail(r, v - min_segment_ + 1, min_segment_, start_, s);
    }
  }
  any_ = std::find(start_.begin(), start_.end(), uint8_t{1}) != start_.end();
}

}  // namespace ks
