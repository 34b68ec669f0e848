#include "core/graph/motion_graph.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/base/huge_pages.h"

namespace ks {

namespace {

// Valid anchor range of a clip: frames kWindowHalfWidth … N − 1 − kWindowHalfWidth.
int32_t nodes_of_clip(int32_t frames) {
  return anchor_count(frames);
}

static_assert(std::endian::native == std::endian::little, "the pass-byte scan assumes it");

bool in_unit_interval(double x) {
  return std::isfinite(x) && x >= 0.0 && x <= 1.0;
}

}  // namespace

const char* graph_method_name(GraphMethod method) {
  switch (method) {
    case GraphMethod::mg:
      return "mg";
    case GraphMethod::lmamg:
      return "lmamg";
    case GraphMethod::lmamg27:
      return "lmamg27";
  }
  return "?";
}

Result<GraphMethod> parse_graph_method(const std::string& name) {
  for (GraphMethod m : {GraphMethod::mg, GraphMethod::lmamg, GraphMethod::lmamg27}) {
    if (name == graph_method_name(m)) return m;
  }
  return Error{"unknown graph method '" + name + "' (expected mg, lmamg or lmamg27)"};
}

Status validate_graph_params(const GraphParams& p) {
  if (!in_unit_interval(p.t_mg)) return Error{"graph: T_MG must be a number in [0, 1]"};
  if (!in_unit_interval(p.t_lma)) return Error{"graph: T_LMA must be a number in [0, 1]"};
  const double w[4] = {p.w_body, p.w_effort, p.w_shape, p.w_space};
  for (double x : w) {
    if (!std::isfinite(x) || x < 0.0) {
      return Error{"graph: style weights must be finite and non-negative"};
    }
  }
  if (p.method != GraphMethod::mg && p.method != GraphMethod::lmamg &&
      p.method != GraphMethod::lmamg27) {
    return Error{"graph: unknown method"};
  }
  const double used = w[0] + w[1] + w[2] + (p.method == GraphMethod::lmamg27 ? 0.0 : w[3]);
  if (p.method != GraphMethod::mg && !(used > 0.0)) {
    return Error{"graph: the style weights the method uses are all zero"};
  }
  return Ok{};
}

namespace {

// The normalised weights a method uses, in float, with 1 appended so that MG and the LMA
// methods never share a cache key.
void normalised_weights(const GraphParams& p, float key[5]) {
  const double space = p.method == GraphMethod::lmamg27 ? 0.0 : p.w_space;
  const double sum = p.w_body + p.w_effort + p.w_shape + space;
  key[0] = static_cast<float>(p.w_body / sum);
  key[1] = static_cast<float>(p.w_effort / sum);
  key[2] = static_cast<float>(p.w_shape / sum);
  key[3] = static_cast<float>(space / sum);
  key[4] = 1.0f;
}

// Step 1 of a rebuild for entries r0 … r1 − 1: pass[k] = P ≥ T_MG (and S ≥ T_LMA when `style`
// is given) for playable entries, 0 otherwise. Returns the passing count; passing entries with
// nowhere to continue are added to `unplayable`. A function of its own, with unaliased
// pointers, so the loops vectorise.
int64_t apply_thresholds(const float* __restrict posture, const float* __restrict style, float t_mg,
                         float t_lma, const uint8_t* __restrict playable, int32_t r0, int32_t r1,
                         uint8_t* __restrict pass, int64_t& unplayable) {
  int64_t kept_count = 0, dropped = 0;
  if (style) {
    for (int32_t k = r0; k < r1; ++k) {
      const uint8_t raw = (posture[k] >= t_mg) & (style[k] >= t_lma);
      const uint8_t kept = raw & playable[k];
      dropped += raw ^ kept;
      pass[k] = kept;
      kept_count += kept;
    }
  } else {
    for (int32_t k = r0; k < r1; ++k) {
      const uint8_t raw = posture[k] >= t_mg;
      const uint8_t kept = raw & playable[k];
      dropped += raw ^ kept;
      pass[k] = kept;
      kept_count += kept;
    }
  }
  unplayable += dropped;
  return kept_count;
}

}  // namespace

int32_t MotionGraph::clip_count() const {
  return library ? static_cast<int32_t>(library->frame_counts.size()) : 0;
}

int32_t MotionGraph::node_count() const {
  return library ? library->clip_node_begin.back() : 0;
}

int32_t MotionGraph::node(int32_t clip, int32_t frame) const {
  if (clip < 0 || clip >= clip_count()) return -1;
  const int32_t local = frame - kWindowHalfWidth;
  if (local < 0 || local >= nodes_of_clip(library->frame_counts[clip])) return -1;
  return library->clip_node_begin[clip] + local;
}

float MotionGraph::score(int32_t k) const {
  const GraphLibrary& lib = *library;
  if (params.method == GraphMethod::mg) return lib.posture[k];
  // The weighted sum the filter compared with T_LMA, term by term in the same order (the
  // compiler may fuse multiply-adds differently here, which moves at most the last float bit).
  float w[5];
  normalised_weights(params, w);
  const float x[4] = {lib.s_body[k], lib.s_effort[k], lib.s_shape[k], lib.s_space[k]};
  float s = 0.0f;
  for (int c = 0; c < 4; ++c) {
    if (w[c] != 0.0f) s += w[c] * x[c];
  }
  return s;
}

Status MotionGraphBuilder::set_library(const CandidateTable& t,
                                       std::span<const int32_t> frame_counts,
                                       std::span<const int32_t> clip_group) {
  library_.reset();
  if (Status s = validate_candidate_table(t); !s) return s;
  auto lib = std::make_shared<GraphLibrary>();
  const int32_t clips = static_cast<int32_t>(frame_counts.size());
  lib->clip_node_begin.assign(clips + 1, 0);
  for (int32_t c = 0; c < clips; ++c) {
    if (frame_counts[c] < 0) {
      return Error{"graph: clip " + std::to_string(c) + " has a negative frame count"};
    }
    const int64_t total = int64_t{lib->clip_node_begin[c]} + nodes_of_clip(frame_counts[c]);
    if (total > INT32_MAX) return Error{"graph: too many frames for one library"};
    lib->clip_node_begin[c + 1] = static_cast<int32_t>(total);
  }
  const int32_t nodes = lib->clip_node_begin[clips];
  if (t.size() > static_cast<size_t>(INT32_MAX)) return Error{"graph: too many candidates"};
  if (!clip_group.empty() && clip_group.size() != frame_counts.size()) {
    return Error{"graph: " + std::to_string(clip_group.size()) + " clip groups for " +
                 std::to_string(clips) + " clips"};
  }
  auto joined = [&](int32_t r) {
    return clip_group.empty() || clip_group[t.src_clip[r]] == clip_group[t.dst_clip[r]];
  };
  const int32_t rows = static_cast<int32_t>(t.size());

  auto node_of = [&](int32_t clip, int32_t frame) {
    return lib->clip_node_begin[clip] + frame - kWindowHalfWidth;
  };
  auto has_window = [&](int32_t clip, int32_t frame) {
    return frame >= kWindowHalfWidth &&
           frame - kWindowHalfWidth < nodes_of_clip(frame_counts[clip]);
  };
  // Validate every row and count rows per source node (a counting sort by source).
  std::vector<int32_t>& begin = lib->row_begin;
  begin.assign(static_cast<size_t>(nodes) + 1, 0);
  for (int32_t r = 0; r < rows; ++r) {
    const int32_t a = t.src_clip[r], b = t.dst_clip[r];
    if (a < 0 || a >= clips || b < 0 || b >= clips) {
      return Error{"graph: candidate row " + std::to_string(r) + " names a clip outside 0.." +
                   std::to_string(clips - 1)};
    }
    if (!has_window(a, t.src_frame[r]) || !has_window(b, t.dst_frame[r])) {
      return Error{"graph: candidate row " + std::to_string(r) +
                   " names a frame without a full window"};
    }
    if (joined(r)) ++begin[node_of(a, t.src_frame[r]) + 1];
  }
  for (int32_t v = 0; v < nodes; ++v) begin[v + 1] += begin[v];
  const int32_t entries = begin[nodes];
  lib->left_out_rows = rows - entries;

  lib->frame_counts.assign(frame_counts.begin(), frame_counts.end());
  lib->node_clip.resize(nodes);
  for (int32_t c = 0; c < clips; ++c) {
    std::fill(lib->node_clip.begin() + lib->clip_node_begin[c],
              lib->node_clip.begin() + lib->clip_node_begin[c + 1], c);
  }
  resize_on_huge_pages(lib->row, entries);
  resize_on_huge_pages(lib->next_node, entries);
  resize_on_huge_pages(lib->dst_clip, entries);
  resize_on_huge_pages(lib->posture, entries);
  resize_on_huge_pages(lib->s_body, entries);
  resize_on_huge_pages(lib->s_effort, entries);
  resize_on_huge_pages(lib->s_shape, entries);
  resize_on_huge_pages(lib->s_space, entries);
  // Entries of one node in (destination clip, destination frame) order: the table's own order
  // when it is sorted, restored here when it is not, so graphs never depend on row order.
  std::vector<int32_t> order;
  resize_on_huge_pages(order, entries);
  {
    std::vector<int32_t> fill(begin.begin(), begin.end() - 1);
    for (int32_t r = 0; r < rows; ++r) {
      if (joined(r)) order[fill[node_of(t.src_clip[r], t.src_frame[r])]++] = r;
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
  resize_on_huge_pages(entry_node_, entries);
  for (int32_t v = 0; v < nodes; ++v) {
    for (int32_t k = begin[v]; k < begin[v + 1]; ++k) {
      const int32_t r = order[k];
      entry_node_[k] = v;
      lib->row[k] = r;
      const int32_t b = t.dst_clip[r], next = t.dst_frame[r] + 1;
      lib->next_node[k] = has_window(b, next) ? node_of(b, next) : -1;
      lib->dst_clip[k] = b;
      lib->posture[k] = t.posture[r];
      lib->s_body[k] = t.s_body[r];
      lib->s_effort[k] = t.s_effort[r];
      lib->s_shape[k] = t.s_shape[r];
      lib->s_space[k] = t.s_space[r];
    }
  }

  // Reverse index (entries by the node they continue at) and the playable mask.
  lib->in_begin.assign(static_cast<size_t>(nodes) + 1, 0);
  resize_on_huge_pages(playable_, entries);
  for (int32_t k = 0; k < entries; ++k) {
    const int32_t next = lib->next_node[k];
    playable_[k] = next >= 0;
    if (next >= 0) ++lib->in_begin[next + 1];
  }
  for (int32_t v = 0; v < nodes; ++v) lib->in_begin[v + 1] += lib->in_begin[v];
  resize_on_huge_pages(lib->in_entry, lib->in_begin[nodes]);
  resize_on_huge_pages(lib->in_src, lib->in_begin[nodes]);
  std::vector<int32_t> fill(lib->in_begin.begin(), lib->in_begin.end() - 1);
  for (int32_t v = 0; v < nodes; ++v) {
    for (int32_t k = begin[v]; k < begin[v + 1]; ++k) {
      const int32_t next = lib->next_node[k];
      if (next < 0) continue;
      const int32_t q = fill[next]++;
      lib->in_entry[q] = k;
      lib->in_src[q] = v;
    }
  }
  resize_on_huge_pages(style_, entries);
  std::fill(std::begin(style_key_), std::end(style_key_), -1.0f);
  // Chunks of consecutive clips with about equal numbers of entries, two per pool thread.
  const int32_t wanted = pool_ ? 2 * pool_->thread_count() : 1;
  chunk_clip_begin_.assign(1, 0);
  for (int32_t c = 0; c < clips; ++c) {
    const int64_t done = begin[lib->clip_node_begin[c + 1]];
    const int64_t goal =
        static_cast<int64_t>(entries) * static_cast<int64_t>(chunk_clip_begin_.size()) / wanted;
    if (c + 1 < clips && done >= goal && static_cast<int32_t>(chunk_clip_begin_.size()) < wanted) {
      chunk_clip_begin_.push_back(c + 1);
    }
  }
  chunk_clip_begin_.push_back(clips);
  chunks_.resize(chunk_clip_begin_.size() - 1);
  library_ = std::move(lib);
  find_mg_reducible();
  return Ok{};
}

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
  mg_ = MgReducible{};
  mg_chunk_begin_.assign(1, 0);
  size_t chunk = 0;
  for (int32_t c = 0; c < clips; ++c) {
    const int32_t first = lib.clip_node_begin[c], last = lib.clip_node_begin[c + 1];
    const size_t clip_start = mg_.src.size();
    for (int32_t v = last - 1; v >= first; --v) {
      for (int32_t k = lib.row_begin[v]; k < lib.row_begin[v + 1]; ++k) {
        const int32_t next = lib.next_node[k];
        if (next < 0) continue;
        const float dominator = prefix_max(next);
        if (lib.posture[k] > dominator) {
          mg_.src.push_back(v);
          mg_.next.push_back(next);
          mg_.posture.push_back(lib.posture[k]);
          mg_.dominator.push_back(dominator);
          insert(next, lib.posture[k]);
        }
      }
    }
    // Clear what this clip inserted (an entry that did not raise a prefix maximum left none).
    for (size_t e = clip_start; e < mg_.src.size(); ++e) insert(mg_.next[e], kNone);
    if (c + 1 == chunk_clip_begin_[chunk + 1]) {
      mg_chunk_begin_.push_back(static_cast<int32_t>(mg_.src.size()));
      ++chunk;
    }
  }
}

Status MotionGraphBuilder::build(const GraphParams& params, MotionGraph& out) {
  if (!library_) return Error{"graph: no library to build from"};
  if (Status s = validate_graph_params(params); !s) return s;
  const GraphLibrary& lib = *library_;
  const int32_t clips = static_cast<int32_t>(lib.frame_counts.size());
  const int32_t nodes = lib.clip_node_begin[clips];
  const int32_t rows = static_cast<int32_t>(lib.row.size());
  const bool lma = params.method != GraphMethod::mg;

  // Steps 1 and 2 run per chunk of consecutive clips (one chunk without a pool); a chunk owns
  // its entries, so chunks run in parallel and the result does not depend on the chunking.
  float key[5] = {0.0f, 0.0f, 0.0f, 0.0f, 1.0f};
  if (lma) normalised_weights(params, key);
  const bool restyle = lma && !std::equal(std::begin(key), std::end(key), std::begin(style_key_));
  resize_on_huge_pages(out.entry_pass, rows);
  uint8_t* pass = out.entry_pass.data();
  const float t_mg = static_cast<float>(params.t_mg);
  const float t_lma = static_cast<float>(params.t_lma);
  const int32_t* row_begin = lib.row_begin.data();
  auto run_chunk = [&, pass, t_mg, t_lma, row_begin, lma, clips](int64_t item, int) {
    // Everything the loops read is copied into locals (by-value captures and the pointers
    // below): the byte stores into `pass` may alias anything, and values reached through the
    // closure would be reloaded after every store.
    Chunk& ch = chunks_[item];
    const int32_t c0 = chunk_clip_begin_[item], c1 = chunk_clip_begin_[item + 1];
    const int32_t r0 = row_begin[lib.clip_node_begin[c0]];
    const int32_t r1 = row_begin[lib.clip_node_begin[c1]];
    // S per entry, recomputed only when the normalised weights change, in one pass over the
    // four columns. Components with weight 0 add 0 rather than their product, so a NaN there
    // (e.g. SPACE in the 27-feature ablation) does not make S NaN; a NaN in a used component
    // does, and such an entry never passes T_LMA.
    float* style = style_.data();
    if (restyle) {
      const float w0 = key[0], w1 = key[1], w2 = key[2], w3 = key[3];
      const bool u0 = w0 != 0.0f, u1 = w1 != 0.0f, u2 = w2 != 0.0f, u3 = w3 != 0.0f;
      const float *x0 = lib.s_body.data(), *x1 = lib.s_effort.data();
      const float *x2 = lib.s_shape.data(), *x3 = lib.s_space.data();
      for (int32_t k = r0; k < r1; ++k) {
        float sum = 0.0f;
        sum += u0 ? w0 * x0[k] : 0.0f;
        sum += u1 ? w1 * x1[k] : 0.0f;
        sum += u2 ? w2 * x2[k] : 0.0f;
        sum += u3 ? w3 * x3[k] : 0.0f;
        style[k] = sum;
      }
    }
    // 1. Thresholds, in float (the table's precision, so a stored 0.9f passes T = 0.9).
    // Passing entries with nowhere to continue are counted, then dropped.
    int64_t unplayable = 0;
    const int64_t playable = lma ? apply_thresholds(lib.posture.data(), style, t_mg, t_lma,
                                                    playable_.data(), r0, r1, pass, unplayable)
                                 : apply_thresholds(lib.posture.data(), nullptr, t_mg, 0.0f,
                                                    playable_.data(), r0, r1, pass, unplayable);
    ch.playable = playable;
    ch.unplayable = unplayable;

    // 2. The reduction. At most one reduced edge per entry (plus one slot the branch-free
    // loops may write past the last); filled through raw pointers so the loops keep their state
    // in registers.
    const size_t need =
        static_cast<size_t>(lma ? playable : mg_chunk_begin_[item + 1] - mg_chunk_begin_[item]) + 1;
    if (ch.src.size() < need) {
      ch.src.resize(need);
      ch.next.resize(need);
    }
    int32_t* red_src = ch.src.data();
    int32_t* red_next = ch.next.data();
    size_t reduced = 0;
    if (!lma) {
      // Motion Graph: the entries found by find_mg_reducible whose threshold window holds T.
      const int32_t* src = mg_.src.data();
      const int32_t* next = mg_.next.data();
      const float* p = mg_.posture.data();
      const float* dominator = mg_.dominator.data();
      for (int32_t e = mg_chunk_begin_[item]; e < mg_chunk_begin_[item + 1]; ++e) {
        red_src[reduced] = src[e];
        red_next[reduced] = next[e];
        reduced += (p[e] >= t_mg) & (dominator[e] < t_mg);
      }
      ch.reduced = reduced;
      return;
    }
    // LMA methods: the passing entries, in order, then per source clip from its last node
    // backwards: earliest[D] is the earliest node of clip D reached by a transition from a
    // later (or the same) node; a node's entries ascend by destination, so only the first
    // passing entry per destination clip is recorded.
    // Their destinations are gathered here, in ascending order and independent of each other,
    // rather than in the reduction's dependent loop.
    ch.passing.resize(static_cast<size_t>(playable));
    ch.passing_next.resize(static_cast<size_t>(playable));
    int32_t* passing = ch.passing.data();
    int32_t* passing_next = ch.passing_next.data();
    const int32_t* next_node = lib.next_node.data();
    size_t count = 0;
    int32_t k = r0;
    for (; k + 8 <= r1; k += 8) {
      // Eight pass bytes (0 or 1) as one word: one set bit per passing entry, entry k + i at
      // bit 8i on a little-endian machine.
      uint64_t word;
      std::memcpy(&word, pass + k, 8);
      for (; word != 0; word &= word - 1) {
        const int32_t q = k + std::countr_zero(word) / 8;
        passing[count] = q;
        passing_next[count++] = next_node[q];
      }
    }
    for (; k < r1; ++k) {
      if (!pass[k]) continue;
      passing[count] = k;
      passing_next[count++] = next_node[k];
    }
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
  };
  const int64_t chunk_count = static_cast<int64_t>(chunks_.size());
  if (pool_ && chunk_count > 1) {
    pool_->parallel_for(chunk_count, run_chunk);
  } else {
    for (int64_t item = 0; item < chunk_count; ++item) run_chunk(item, 0);
  }
  if (restyle) std::copy(std::begin(key), std::end(key), std::begin(style_key_));
  int64_t playable = 0, unplayable = 0;
  size_t reduced = 0;
  for (const Chunk& ch : chunks_) {
    playable += ch.playable;
    unplayable += ch.unplayable;
    reduced += ch.reduced;
  }
  const int32_t* node_clip = lib.node_clip.data();

  // 3. Segments of the reduced graph: a new one starts at each clip's first node, where a
  // transition lands, and after a frame a transition leaves.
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
  seg_targets_.resize(reduced);
  for (const Chunk& ch : chunks_) {
    for (size_t e = 0; e < ch.reduced; ++e) {
      // Transitions leave a segment from its last node; all of a segment's edges come from one
      // clip, hence one chunk, in the same order whatever the chunking.
      seg_targets_[seg_fill_[seg_of_node_[ch.src[e]]]++] = seg_of_node_[ch.next[e]];
    }
  }

  // 4. Components; keep the cyclic one with the most frames (the first found on a tie).
  const CsrGraphView view{segments, seg_begin_, seg_targets_, seg_next_};
  strongly_connected_components(view, scc_, scc_scratch_);
  comp_frames_.assign(scc_.count(), 0);
  for (int32_t s = 0; s < segments; ++s) {
    comp_frames_[scc_.component[s]] += seg_first_[s + 1] - seg_first_[s];
  }
  int32_t best = -1;
  int64_t cyclic = 0;
  for (int32_t c = 0; c < scc_.count(); ++c) {
    if (!scc_.cyclic[c]) continue;
    ++cyclic;
    if (best < 0 || comp_frames_[c] > comp_frames_[best]) best = c;
  }

  // 5. Output and statistics. Removed transitions: those leaving a removed node plus those
  // entering one, minus those doing both (counted from the removed nodes' own entries).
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
  st.candidates = rows + lib.left_out_rows;
  st.left_out = lib.left_out_rows;
  st.passing = playable + unplayable;
  st.unplayable = unplayable;
  st.transitions_kept = playable - removed;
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
  st.segments = segments;
  st.cyclic_components = cyclic;
  st.coverage = nodes > 0 ? static_cast<double>(st.frames_kept) / nodes : 0.0;
  return Ok{};
}

Result<MotionGraph> build_motion_graph(const CandidateTable& table,
                                       std::span<const int32_t> frame_counts,
                                       const GraphParams& params,
                                       std::span<const int32_t> clip_group) {
  MotionGraphBuilder builder;
  if (Status s = builder.set_library(table, frame_counts, clip_group); !s) return s.error();
  MotionGraph graph;
  if (Status s = builder.build(params, graph); !s) return s.error();
  return graph;
}

}  // namespace ks
