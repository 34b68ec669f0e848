// Steps 3 and 4 of a graph rebuild: the reduced graph compressed into segments, and its
// strongly connected components, of which the cyclic one with the most frames is kept.

#include "core/graph/motion_graph.h"

namespace ks {

// A new segment starts at each clip's first node, where a transition lands, and after a frame
// a transition leaves. Transitions leave a segment from its last node; all of a segment's edges
// come from one clip, hence one chunk, in the same order whatever the chunking.
void MotionGraphBuilder::build_segments() {
  const GraphLibrary& lib = *library_;
  const int32_t clips = static_cast<int32_t>(lib.frame_counts.size());
  const int32_t nodes = lib.clip_node_begin[clips];
  const int32_t* node_clip = lib.node_clip.data();
  starts_.assign(static_cast<size_t>(nodes) + 1, 0);
  for (int32_t c = 0; c < clips; ++c) starts_[lib.clip_node_begin[c]] = 1;
  starts_[nodes] = 1;
  for (const Chunk& ch : chunks_) {
    for (size_t e = 0; e < ch.reduced; ++e) {
      starts_[ch.src[e] + 1] = 1;
      starts_[ch.next[e]] = 1;
    }
  }
  seg_of_node_.resize(nodes);
  seg_first_.clear();
  for (int32_t v = 0; v < nodes; ++v) {
    if (starts_[v]) seg_first_.push_back(v);
    seg_of_node_[v] = static_cast<int32_t>(seg_first_.size()) - 1;
  }
  const int32_t segments = static_cast<int32_t>(seg_first_.size());
  seg_first_.push_back(nodes);  // sentinel: segment s covers seg_first_[s] … seg_first_[s+1]−1
  seg_next_.resize(segments);
  for (int32_t s = 0; s < segments; ++s) {
    const int32_t after = seg_first_[s + 1];
    seg_next_[s] = after < nodes && node_clip[after] == node_clip[after - 1] ? s + 1 : -1;
  }
  seg_begin_.assign(static_cast<size_t>(segments) + 1, 0);
  for (const Chunk& ch : chunks_) {
    for (size_t e = 0; e < ch.reduced; ++e) ++seg_begin_[seg_of_node_[ch.src[e]] + 1];
  }
  for (int32_t s = 0; s < segments; ++s) seg_begin_[s + 1] += seg_begin_[s];
  seg_fill_.assign(seg_begin_.begin(), seg_begin_.end() - 1);
  seg_targets_.resize(reduced_total_);
  for (const Chunk& ch : chunks_) {
    for (size_t e = 0; e < ch.reduced; ++e) {
      seg_targets_[seg_fill_[seg_of_node_[ch.src[e]]]++] = seg_of_node_[ch.next[e]];
    }
  }
}

// The cyclic component with the most frames (the first found on a tie), or −1; `cyclic`
// receives the number of cyclic components.
int32_t MotionGraphBuilder::largest_component(int64_t& cyclic) {
  const int32_t segments = static_cast<int32_t>(seg_first_.size()) - 1;
  const CsrGraphView view{segments, seg_begin_, seg_targets_, seg_next_};
  strongly_connected_components(view, scc_, scc_scratch_);
  comp_frames_.assign(scc_.count(), 0);
  for (int32_t s = 0; s < segments; ++s) {
    comp_frames_[scc_.component[s]] += seg_first_[s + 1] - seg_first_[s];
  }
  int32_t best = -1;
  cyclic = 0;
  for (int32_t c = 0; c < scc_.count(); ++c) {
    if (!scc_.cyclic[c]) continue;
    ++cyclic;
    if (best < 0 || comp_frames_[c] > comp_frames_[best]) best = c;
  }
  return best;
}

}  // namespace ks
