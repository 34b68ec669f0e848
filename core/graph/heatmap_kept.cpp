#include "core/graph/heatmap_kept.h"

namespace ks {

std::vector<uint8_t> heatmap_candidates_kept(const PairHeatmap& h, const MotionGraph& graph) {
  std::vector<uint8_t> kept(h.candidates.size(), 0);
  if (!graph.library) return kept;
  const GraphLibrary& lib = *graph.library;
  for (size_t i = 0; i < h.candidates.size(); ++i) {
    const HeatmapCandidate& c = h.candidates[i];
    const int32_t v = graph.node(h.clip_a, c.frame_a);
    if (v < 0 || graph.node_kept[static_cast<size_t>(v)] == 0) continue;
    for (int32_t k = lib.row_begin[static_cast<size_t>(v)];
         k < lib.row_begin[static_cast<size_t>(v) + 1]; ++k) {
      if (lib.row[static_cast<size_t>(k)] == c.row) {
        kept[i] = graph.entry_kept(k) ? 1 : 0;
        break;
      }
    }
  }
  return kept;
}

}  // namespace ks
