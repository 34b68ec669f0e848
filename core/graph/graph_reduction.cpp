// Step 2 of a graph rebuild: the reduction to the transitions not implied by others (see
// MotionGraphBuilder), per chunk of clips; for the Motion Graph through the entries
// set_library found it can ever keep.

#include <algorithm>
#include <limits>

#include "core/graph/graph_kernels.h"
#include "core/graph/motion_graph.h"

namespace ks {

static_assert(std::endian::native == std::endian::little, "the pass-byte scan assumes it");

// For each playable entry e, in the order the reduction visits a clip's entries (nodes from the
// last, a node's entries in order), the dominator P is the largest P of the entries visited
// before e that land in e's destination clip at or before e's destination. The reduction keeps
// e at threshold T exactly when P(e) ≥ T and no such entry passes, i.e. dominator < T; entries
// with P(e) ≤ dominator are never kept. Prefix maxima per destination clip come from a Fenwick
// tree over that clip's nodes, cleared after each source clip.
void MotionGraphBuilder::find_mg_reducible() {
  const GraphLibrary& lib = *library_;
  const int32_t clips = static_cast<int32_t>(lib.frame_counts.size());
  const int32_t nodes = lib.clip_node_begin[clips];
  constexpr float kNone = -std::numeric_limits<float>::infinity();
  std::vector<float> tree(static_cast<size_t>(nodes), kNone);
  // Position p (0-based) of clip d's tree is tree[clip_node_begin[d] + p − 1] for p ≥ 1 in
  // Fenwick's 1-based numbering.
  auto insert = [&](int32_t next, float value) {
    const int32_t d = lib.node_clip[next], base = lib.clip_node_begin[d];
    const int32_t size = lib.clip_node_begin[d + 1] - base;
    for (int32_t p = next - base + 1; p <= size; p += p & -p)
      tree[base + p - 1] = value == kNone ? kNone : std::max(tree[base + p - 1], value);
  };
  auto prefix_max = [&](int32_t next) {
    const int32_t base = lib.clip_node_begin[lib.node_clip[next]];
    float m = kNone;
    for (int32_t p = next - base + 1; p > 0; p -= p & -p) m = std::max(m, tree[base + p - 1]);
    return m;
  };
  mg_reducible_ = MgReducible{};
  mg_chunk_begin_.assign(1, 0);
  size_t chunk = 0;
  for (int32_t c = 0; c < clips; ++c) {
    const int32_t first = lib.clip_node_begin[c], last = lib.clip_node_begin[c + 1];
    const size_t clip_start = mg_reducible_.src.size();
    for (int32_t v = last - 1; v >= first; --v) {
      for (int32_t k = lib.row_begin[v]; k < lib.row_begin[v + 1]; ++k) {
        const int32_t next = lib.next_node[k];
        if (next < 0) continue;
        const float dominator = prefix_max(next);
        if (lib.posture[k] > dominator) {
          mg_reducible_.src.push_back(v);
          mg_reducible_.next.push_back(next);
          mg_reducible_.posture.push_back(lib.posture[k]);
          mg_reducible_.dominator.push_back(dominator);
          insert(next, lib.posture[k]);
        }
      }
    }
    // Clear what this clip inserted (an entry that did not raise a prefix maximum left none).
    for (size_t e = clip_start; e < mg_reducible_.src.size(); ++e)
      insert(mg_reducible_.next[e], kNone);
    if (c + 1 == chunk_clip_begin_[chunk + 1]) {
      mg_chunk_begin_.push_back(static_cast<int32_t>(mg_reducible_.src.size()));
      ++chunk;
    }
  }
}

namespace {

// Room for `edges` reduced edges (at most one per entry), plus one slot the branch-free loops
// may write past the last.
void reserve_reduced(std::vector<int32_t>& src, std::vector<int32_t>& next, size_t edges) {
  if (src.size() < edges + 1) {
    src.resize(edges + 1);
    next.resize(edges + 1);
  }
}

}  // namespace

void MotionGraphBuilder::reduce_mg_chunk(int64_t item, float t_mg) {
  Chunk& ch = chunks_[item];
  const int32_t e0 = mg_chunk_begin_[item], e1 = mg_chunk_begin_[item + 1];
  reserve_reduced(ch.src, ch.next, static_cast<size_t>(e1 - e0));
  // Filled through raw pointers so the loop keeps its state in registers.
  int32_t* red_src = ch.src.data();
  int32_t* red_next = ch.next.data();
  size_t reduced = 0;
  const int32_t* src = mg_reducible_.src.data();
  const int32_t* next = mg_reducible_.next.data();
  const float* p = mg_reducible_.posture.data();
  const float* dominator = mg_reducible_.dominator.data();
  for (int32_t e = e0; e < e1; ++e) {
    red_src[reduced] = src[e];
    red_next[reduced] = next[e];
    reduced += (p[e] >= t_mg) & (dominator[e] < t_mg);
  }
  ch.reduced = reduced;
}

// The passing entries, in order, then per source clip from its last node backwards:
// earliest[D] is the earliest node of clip D reached by a transition from a later (or the
// same) node; a node's entries ascend by destination, so only the first passing entry per
// destination clip is recorded. The destinations are gathered first, in ascending order and
// independent of each other, rather than in the reduction's dependent loop.
void MotionGraphBuilder::reduce_lma_chunk(int64_t item, const uint8_t* pass) {
  const GraphLibrary& lib = *library_;
  Chunk& ch = chunks_[item];
  const int32_t clips = static_cast<int32_t>(lib.frame_counts.size());
  const int32_t c0 = chunk_clip_begin_[item], c1 = chunk_clip_begin_[item + 1];
  const int32_t* row_begin = lib.row_begin.data();
  const int32_t r0 = row_begin[lib.clip_node_begin[c0]];
  const int32_t r1 = row_begin[lib.clip_node_begin[c1]];
  reserve_reduced(ch.src, ch.next, static_cast<size_t>(ch.playable));
  int32_t* red_src = ch.src.data();
  int32_t* red_next = ch.next.data();
  size_t reduced = 0;
  ch.passing.resize(static_cast<size_t>(ch.playable));
  ch.passing_next.resize(static_cast<size_t>(ch.playable));
  int32_t* passing = ch.passing.data();
  int32_t* passing_next = ch.passing_next.data();
  const size_t count = static_cast<size_t>(graph_detail::graph_kernels(isa_).compact_passing(
      pass, lib.next_node.data(), r0, r1, passing, passing_next));
  ch.earliest.resize(clips);
  int32_t* earliest = ch.earliest.data();
  const int32_t* node_clip = lib.node_clip.data();
  size_t hi = count;  // passing entries of nodes below the current one: passing[0 … hi − 1]
  for (int32_t c = c1 - 1; c >= c0; --c) {
    // Clips in any order: a segment's edges all come from one clip, in the order below.
    std::fill(earliest, earliest + clips, INT32_MAX);
    for (int32_t v = lib.clip_node_begin[c + 1] - 1; v >= lib.clip_node_begin[c]; --v) {
      size_t lo = hi;
      while (lo > 0 && passing[lo - 1] >= row_begin[v]) --lo;
      for (size_t q = lo; q < hi; ++q) {
        const int32_t next = passing_next[q];
        int32_t& b = earliest[node_clip[next]];
        const int32_t take = next < b;
        b = take ? next : b;
        red_src[reduced] = v;
        red_next[reduced] = next;
        reduced += take;
      }
      hi = lo;
    }
  }
  ch.reduced = reduced;
}

}  // namespace ks
