#include "ui/transition_alternatives.h"

#include <algorithm>
#include <cstdlib>

namespace ks::ui {

std::vector<TransitionAlternative> rank_alternatives(const MotionGraph& graph,
                                                     const AlternativeQuery& q) {
  std::vector<TransitionAlternative> out;
  if (!graph.library || q.src_clip < 0 || q.src_clip >= graph.clip_count() || q.window < 0) {
    return out;
  }
  const GraphLibrary& lib = *graph.library;
  const int32_t from = std::max(q.earliest_frame, q.src_frame - q.window);
  const int32_t to = q.src_frame + q.window;
  for (int32_t f = from; f <= to; ++f) {
    const int32_t v = graph.node(q.src_clip, f);
    if (v < 0) continue;
    graph.for_each_transition(v, [&](int32_t k) {
      TransitionAlternative a;
      a.entry = k;
      a.row = lib.row[static_cast<size_t>(k)];
      a.src_frame = f;
      a.dst_clip = lib.dst_clip[static_cast<size_t>(k)];
      // The entry continues at destination frame j + 1.
      a.dst_frame = graph.node_frame(lib.next_node[static_cast<size_t>(k)]) - 1;
      a.score = graph.score(k);
      a.current = a.row == q.current_row;
      out.push_back(a);
    });
  }
  std::stable_sort(out.begin(), out.end(),
                   [&](const TransitionAlternative& a, const TransitionAlternative& b) {
                     if (a.score != b.score) return a.score > b.score;
                     const int32_t da = std::abs(a.src_frame - q.src_frame);
                     const int32_t db = std::abs(b.src_frame - q.src_frame);
                     if (da != db) return da < db;
                     return a.entry < b.entry;
                   });
  if (q.limit > 0 && out.size() > q.limit) {
    // The current transition stays in the list even when it is not among the best.
    const auto current = std::find_if(out.begin() + static_cast<std::ptrdiff_t>(q.limit), out.end(),
                                      [](const auto& a) { return a.current; });
    if (current != out.end()) out[q.limit - 1] = *current;
    out.resize(q.limit);
  }
  return out;
}

}  // namespace ks::ui
