#include "ui/transition_alternatives.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace ks::ui {

std::vector<TransitionAlternative> rank_alternatives(const MotionGraph& graph,
                                                     const AlternativeQuery& q) {
  std::vector<TransitionAlternative> out;
  if (!graph.library || q.src_clip < 0 || q.src_clip >= graph.clip_count() || q.window < 0) {
    return out;
  }
  const GraphLibrary& lib = *graph.library;
  const auto alternative = [&](int32_t k, int32_t f) {
    TransitionAlternative a;
    a.entry = k;
    a.row = lib.row[static_cast<size_t>(k)];
    a.src_frame = f;
    a.dst_clip = lib.dst_clip[static_cast<size_t>(k)];
    // The entry continues at destination frame j + 1.
    a.dst_frame = graph.node_frame(lib.next_node[static_cast<size_t>(k)]) - 1;
    a.score = graph.score(k);
    a.current = a.row == q.current_row;
    return a;
  };
  const int32_t from = std::max(q.earliest_frame, q.src_frame - q.window);
  const int32_t to = q.src_frame + q.window;
  for (int32_t f = from; f <= to; ++f) {
    const int32_t v = graph.node(q.src_clip, f);
    if (v < 0) continue;
    graph.for_each_transition(v, [&](int32_t k) { out.push_back(alternative(k, f)); });
  }
  // The current transition, from every candidate of its source frame, kept or not.
  const bool listed = std::any_of(out.begin(), out.end(), [](const auto& a) { return a.current; });
  const int32_t v = graph.node(q.src_clip, q.src_frame);
  if (!listed && v >= 0) {
    for (int32_t k = lib.row_begin[v]; k < lib.row_begin[v + 1]; ++k) {
      if (lib.row[static_cast<size_t>(k)] != q.current_row) continue;
      out.push_back(alternative(k, q.src_frame));
      out.back().kept = false;
      break;
    }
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

std::string describe_terms(const ComposeCutTerms& t) {
  char line[256];
  std::snprintf(line, sizeof line,
                "style %.2f, replay %.2f, reuse %.2f, cut %.2f, velocity %.2f, length %.2f",
                t.style, t.replay, t.reuse, t.cut, t.velocity, t.length);
  std::string out = line;
  if (t.long_replay) out += ", long replay";
  if (t.must > 0.0) {
    std::snprintf(line, sizeof line, ", %.0f cuts to a must", t.must);
    out += line;
  }
  std::snprintf(line, sizeof line, ": cost %.2f", t.total);
  return out + line;
}

}  // namespace ks::ui
