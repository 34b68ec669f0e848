// MotionGraphBuilder::set_library: the candidate table validated and copied into the compact,
// source-sorted GraphLibrary every rebuild reads, and the work split into chunks of clips.

#include <algorithm>
#include <string>
#include <vector>

#include "core/base/huge_pages.h"
#include "core/graph/motion_graph.h"

namespace ks {

namespace {

// Where clip frames are in the node numbering, and which rows the library keeps.
struct NodeIndex {
  const GraphLibrary& lib;
  std::span<const int32_t> frame_counts;
  std::span<const int32_t> clip_group;
  const CandidateTable& table;

  // Whether row r joins clips of one group (every row when there are no groups).
  bool joined(int32_t r) const {
    return clip_group.empty() || clip_group[table.src_clip[r]] == clip_group[table.dst_clip[r]];
  }
  // Node of a frame with a window.
  int32_t node_of(int32_t clip, int32_t frame) const {
    return lib.clip_node_begin[clip] + frame - kWindowHalfWidth;
  }
  // Whether a clip frame has a full window.
  bool has_window(int32_t clip, int32_t frame) const {
    return frame >= kWindowHalfWidth && frame - kWindowHalfWidth < anchor_count(frame_counts[clip]);
  }
};

}  // namespace

Status MotionGraphBuilder::set_library(const CandidateTable& t,
                                       std::span<const int32_t> frame_counts,
                                       std::span<const int32_t> clip_group) {
  library_.reset();
  if (Status s = validate_candidate_table(t); !s) return s;
  auto lib = std::make_shared<GraphLibrary>();
  if (Status s = index_rows(t, frame_counts, clip_group, *lib); !s) return s;
  copy_entries(t, clip_group, *lib);
  lib->robust_posture_ref = robust_posture_reference(lib->posture);
  index_arrivals(*lib);
  resize_on_huge_pages(style_, lib->row.size());
  std::fill(std::begin(style_key_), std::end(style_key_), -1.0f);
  plan_chunks(*lib);
  library_ = std::move(lib);
  find_mg_reducible();
  return Ok{};
}

// The node numbering, every row validated, and the rows counted per source node (the first
// pass of a counting sort by source).
Status MotionGraphBuilder::index_rows(const CandidateTable& t,
                                      std::span<const int32_t> frame_counts,
                                      std::span<const int32_t> clip_group, GraphLibrary& lib) {
  const int32_t clips = static_cast<int32_t>(frame_counts.size());
  lib.clip_node_begin.assign(clips + 1, 0);
  for (int32_t c = 0; c < clips; ++c) {
    if (frame_counts[c] < 0) {
      return Error{"graph: clip " + std::to_string(c) + " has a negative frame count"};
    }
    const int64_t total = int64_t{lib.clip_node_begin[c]} + anchor_count(frame_counts[c]);
    if (total > INT32_MAX) return Error{"graph: too many frames for one library"};
    lib.clip_node_begin[c + 1] = static_cast<int32_t>(total);
  }
  const int32_t nodes = lib.clip_node_begin[clips];
  if (t.size() > static_cast<size_t>(INT32_MAX)) return Error{"graph: too many candidates"};
  if (!clip_group.empty() && clip_group.size() != frame_counts.size()) {
    return Error{"graph: " + std::to_string(clip_group.size()) + " clip groups for " +
                 std::to_string(clips) + " clips"};
  }
  const NodeIndex index{lib, frame_counts, clip_group, t};
  const int32_t rows = static_cast<int32_t>(t.size());
  std::vector<int32_t>& begin = lib.row_begin;
  begin.assign(static_cast<size_t>(nodes) + 1, 0);
  for (int32_t r = 0; r < rows; ++r) {
    const int32_t a = t.src_clip[r], b = t.dst_clip[r];
    if (a < 0 || a >= clips || b < 0 || b >= clips) {
      return Error{"graph: candidate row " + std::to_string(r) + " names a clip outside 0.." +
                   std::to_string(clips - 1)};
    }
    if (!index.has_window(a, t.src_frame[r]) || !index.has_window(b, t.dst_frame[r])) {
      return Error{"graph: candidate row " + std::to_string(r) +
                   " names a frame without a full window"};
    }
    if (index.joined(r)) ++begin[index.node_of(a, t.src_frame[r]) + 1];
  }
  for (int32_t v = 0; v < nodes; ++v) begin[v + 1] += begin[v];
  lib.left_out_rows = rows - begin[nodes];
  lib.frame_counts.assign(frame_counts.begin(), frame_counts.end());
  lib.node_clip.resize(nodes);
  for (int32_t c = 0; c < clips; ++c) {
    std::fill(lib.node_clip.begin() + lib.clip_node_begin[c],
              lib.node_clip.begin() + lib.clip_node_begin[c + 1], c);
  }
  return Ok{};
}

// The entry columns, a node's entries in (destination clip, destination frame) order: the
// table's own order when it is sorted, restored here when it is not, so graphs never depend on
// row order.
void MotionGraphBuilder::copy_entries(const CandidateTable& t, std::span<const int32_t> clip_group,
                                      GraphLibrary& lib) {
  const std::span<const int32_t> frame_counts = lib.frame_counts;
  const NodeIndex index{lib, frame_counts, clip_group, t};
  const std::vector<int32_t>& begin = lib.row_begin;
  const int32_t nodes = static_cast<int32_t>(begin.size()) - 1;
  const int32_t entries = begin[nodes];
  const int32_t rows = static_cast<int32_t>(t.size());
  for (std::vector<int32_t>* column : {&lib.row, &lib.next_node, &lib.dst_clip}) {
    resize_on_huge_pages(*column, entries);
  }
  for (std::vector<float>* column :
       {&lib.posture, &lib.s_body, &lib.s_effort, &lib.s_shape, &lib.s_space}) {
    resize_on_huge_pages(*column, entries);
  }
  std::vector<int32_t> order;
  resize_on_huge_pages(order, entries);
  {
    std::vector<int32_t> fill(begin.begin(), begin.end() - 1);
    for (int32_t r = 0; r < rows; ++r) {
      if (index.joined(r)) order[fill[index.node_of(t.src_clip[r], t.src_frame[r])]++] = r;
    }
  }
  auto by_destination = [&](int32_t x, int32_t y) {
    if (t.dst_clip[x] != t.dst_clip[y]) return t.dst_clip[x] < t.dst_clip[y];
    if (t.dst_frame[x] != t.dst_frame[y]) return t.dst_frame[x] < t.dst_frame[y];
    return x < y;
  };
  for (int32_t v = 0; v < nodes; ++v) {
    const auto first = order.begin() + begin[v], last = order.begin() + begin[v + 1];
    if (!std::is_sorted(first, last, by_destination)) std::sort(first, last, by_destination);
  }
  for (int32_t k = 0; k < entries; ++k) {
    const int32_t r = order[k];
    lib.row[k] = r;
    const int32_t b = t.dst_clip[r], next = t.dst_frame[r] + 1;
    lib.next_node[k] = index.has_window(b, next) ? index.node_of(b, next) : -1;
    lib.dst_clip[k] = b;
    lib.posture[k] = t.posture[r];
    lib.s_body[k] = t.s_body[r];
    lib.s_effort[k] = t.s_effort[r];
    lib.s_shape[k] = t.s_shape[r];
    lib.s_space[k] = t.s_space[r];
  }
}

// The reverse index (entries by the node they continue at) and the playable mask.
void MotionGraphBuilder::index_arrivals(GraphLibrary& lib) {
  const std::vector<int32_t>& begin = lib.row_begin;
  const int32_t nodes = static_cast<int32_t>(begin.size()) - 1;
  const int32_t entries = begin[nodes];
  lib.in_begin.assign(static_cast<size_t>(nodes) + 1, 0);
  resize_on_huge_pages(playable_, entries);
  for (int32_t k = 0; k < entries; ++k) {
    const int32_t next = lib.next_node[k];
    playable_[k] = next >= 0;
    if (next >= 0) ++lib.in_begin[next + 1];
  }
  for (int32_t v = 0; v < nodes; ++v) lib.in_begin[v + 1] += lib.in_begin[v];
  resize_on_huge_pages(lib.in_entry, lib.in_begin[nodes]);
  resize_on_huge_pages(lib.in_src, lib.in_begin[nodes]);
  std::vector<int32_t> fill(lib.in_begin.begin(), lib.in_begin.end() - 1);
  for (int32_t v = 0; v < nodes; ++v) {
    for (int32_t k = begin[v]; k < begin[v + 1]; ++k) {
      const int32_t next = lib.next_node[k];
      if (next < 0) continue;
      const int32_t q = fill[next]++;
      lib.in_entry[q] = k;
      lib.in_src[q] = v;
    }
  }
}

// Chunks of consecutive clips with about equal numbers of entries, two per pool thread.
void MotionGraphBuilder::plan_chunks(const GraphLibrary& lib) {
  const int32_t clips = static_cast<int32_t>(lib.frame_counts.size());
  const int64_t entries = static_cast<int64_t>(lib.row.size());
  const int32_t wanted = pool_ ? 2 * pool_->thread_count() : 1;
  chunk_clip_begin_.assign(1, 0);
  for (int32_t c = 0; c < clips; ++c) {
    const int64_t done = lib.row_begin[lib.clip_node_begin[c + 1]];
    const int64_t goal = entries * static_cast<int64_t>(chunk_clip_begin_.size()) / wanted;
    if (c + 1 < clips && done >= goal && static_cast<int32_t>(chunk_clip_begin_.size()) < wanted) {
      chunk_clip_begin_.push_back(c + 1);
    }
  }
  chunk_clip_begin_.push_back(clips);
  chunks_.resize(chunk_clip_begin_.size() - 1);
}

}  // namespace ks
