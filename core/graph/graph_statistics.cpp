// Step 5 of a graph rebuild: which nodes the graph keeps, and what it kept and removed.

#include "core/graph/motion_graph.h"

namespace ks {

// Removed transitions: those leaving a removed node plus those entering one, minus those doing
// both (counted from the removed nodes' own entries).
void MotionGraphBuilder::write_graph(const GraphParams& params, const uint8_t* pass, int32_t best,
                                     int64_t cyclic, MotionGraph& out) const {
  const GraphLibrary& lib = *library_;
  const int32_t clips = static_cast<int32_t>(lib.frame_counts.size());
  const int32_t nodes = lib.clip_node_begin[clips];
  const int32_t* row_begin = lib.row_begin.data();
  out.library = library_;
  out.params = params;
  out.node_kept.resize(nodes);
  for (int32_t v = 0; v < nodes; ++v) {
    out.node_kept[v] = best >= 0 && scc_.component[seg_of_node_[v]] == best;
  }
  int64_t removed = 0;
  for (int32_t v = 0; v < nodes; ++v) {
    if (out.node_kept[v]) continue;
    for (int32_t k = row_begin[v]; k < row_begin[v + 1]; ++k) removed += pass[k];
    for (int32_t q = lib.in_begin[v]; q < lib.in_begin[v + 1]; ++q) {
      // Entries from removed nodes were counted above.
      removed += pass[lib.in_entry[q]] && out.node_kept[lib.in_src[q]];
    }
  }
  GraphStats& st = out.stats;
  st = GraphStats{};
  st.candidates = static_cast<int64_t>(lib.row.size()) + lib.left_out_rows;
  st.left_out = lib.left_out_rows;
  st.passing = playable_total_ + unplayable_total_;
  st.unplayable = unplayable_total_;
  st.transitions_kept = playable_total_ - removed;
  st.transitions_removed = removed;
  for (int32_t c = 0; c < clips; ++c) {
    st.frames_total += lib.frame_counts[c];
    const int32_t b = lib.clip_node_begin[c], e = lib.clip_node_begin[c + 1];
    if (e > b) st.continuity_edges += e - b - 1;
    for (int32_t v = b; v + 1 < e; ++v)
      st.continuity_kept += out.node_kept[v] & out.node_kept[v + 1];
  }
  st.frames_valid = nodes;
  st.frames_kept = best >= 0 ? comp_frames_[best] : 0;
  st.frames_removed = st.frames_valid - st.frames_kept;
  st.segments = static_cast<int64_t>(seg_first_.size()) - 1;
  st.cyclic_components = cyclic;
  st.coverage = nodes > 0 ? static_cast<double>(st.frames_kept) / nodes : 0.0;
}

}  // namespace ks
