#pragma once
// The Motion Graph (Kovar et al. 2002) and the LMA Motion Graph (Aristidou et al. 2017, LMA_SPEC
// §9.4–9.5), rebuilt from the candidate table whenever a threshold or weight changes.
//
// Sections: parameters, the graph, statistics, the builder.
//
// Nodes are the frames with a full posture window (17 ≤ f ≤ N − 18 at 30 fps). Edges are clip
// continuity, frame f → f + 1 of the same clip, and transitions. A candidate row (clip A, frame
// i) → (clip B, frame j) says the windows around A_i and B_j match, so after playing A_i the
// dance goes on with B_{j+1}, exactly as it would after B_j: the transition is the graph edge
// (A, i) → (B, j + 1). A row whose j is B's last valid anchor has no node to continue at and is
// counted as unplayable.
//
// The graph is pruned to its largest strongly connected component (counted in frames, among
// components with a cycle), so a walk never reaches a dead end. The search runs on a
// compressed graph of segments, maximal runs of one clip that transitions leave only at their
// last frame and enter only at their first; every frame of a segment is in the segment's
// component.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/analysis/candidates.h"
#include "core/analysis/posture_distance.h"
#include "core/analysis/style_options.h"
#include "core/base/cpu_isa.h"
#include "core/base/result.h"
#include "core/graph/posture_scale.h"
#include "core/graph/strongly_connected.h"
#include "core/jobs/thread_pool.h"

namespace ks {

/// Which graph the thresholds build (LMA_SPEC §9.4, §9.5, C-35).
enum class GraphMethod {
  /// Motion Graph: a candidate is an edge when P ≥ T_MG; transitions are ranked by P.
  mg,
  /// LMA Motion Graph: additionally S ≥ T_LMA with all four components; ranked by S.
  lmamg,
  /// The 27-feature ablation "LMA MG*": as lmamg with the SPACE term dropped and the BODY,
  /// EFFORT and SHAPE weights renormalised (1/3 each with the default weights).
  lmamg27,
};

/// The method's name as used on the command line ("mg", "lmamg", "lmamg27").
const char* graph_method_name(GraphMethod method);
/// Parses a method name; an Error lists the accepted names.
Result<GraphMethod> parse_graph_method(const std::string& name);

/// The slider values a graph is built with.
struct GraphParams {
  /// Posture threshold T_MG in [0, 1]: candidates with P ≥ T_MG are Motion Graph edges.
  double t_mg = 0.9;
  /// Style threshold T_LMA in [0, 1]: LMA methods also need S ≥ T_LMA.
  double t_lma = 0.8;
  /// Weights of BODY, EFFORT, SHAPE and SPACE in S (each ≥ 0; SPACE ignored by lmamg27).
  StyleWeights weights;
  /// Which graph to build.
  GraphMethod method = GraphMethod::lmamg;
  /// Which normalisation of P t_mg is stated in (posture_scale.h); the paper's by default.
  PostureNormalisation posture_norm = PostureNormalisation::paper;

  /// Whether both build the same graph from the same library (every field equal).
  bool operator==(const GraphParams&) const = default;
};

/// The weights `params.method` uses: the user's, with SPACE set to 0 for lmamg27 (the
/// 27-feature ablation drops it and renormalises the rest).
StyleWeights used_style_weights(const GraphParams& params);

/// Checks that the parameters can be stored: thresholds finite and in [0, 1], weights finite,
/// non-negative and with a finite sum, a known method. All weights at 0 is a valid setting to keep
/// (a project saves it); only building an LMA graph from it fails.
Status validate_graph_ranges(const GraphParams& params);

/// Checks that a graph can be built from the parameters: validate_graph_ranges, and for the LMA
/// methods a positive sum of the weights the method uses.
Status validate_graph_params(const GraphParams& params);

/// What a rebuild kept and removed.
struct GraphStats {
  /// Rows of the candidate table.
  int64_t candidates = 0;
  /// Rows left out because they join clips of different groups (see set_library).
  int64_t left_out = 0;
  /// Rows that pass the thresholds of the method (the edges before pruning).
  int64_t passing = 0;
  /// Passing rows whose destination is the last valid anchor of its clip (no frame with a
  /// window to continue at), left out of the graph.
  int64_t unplayable = 0;
  /// Transition edges inside the largest strongly connected component.
  int64_t transitions_kept = 0;
  /// Playable passing rows removed by the pruning.
  int64_t transitions_removed = 0;
  /// Continuity edges f → f + 1 between frames with windows, before pruning.
  int64_t continuity_edges = 0;
  /// Continuity edges inside the largest strongly connected component.
  int64_t continuity_kept = 0;
  /// Frames of all clips, with or without a window.
  int64_t frames_total = 0;
  /// Frames with a full window (the nodes before pruning).
  int64_t frames_valid = 0;
  /// Frames inside the largest strongly connected component.
  int64_t frames_kept = 0;
  /// Frames with a window removed by the pruning.
  int64_t frames_removed = 0;
  /// Segments of the compressed graph the components were searched on.
  int64_t segments = 0;
  /// Strongly connected components that contain a cycle.
  int64_t cyclic_components = 0;
  /// frames_kept / frames_valid (0 when there is no valid frame).
  double coverage = 0.0;
};

/// What the thresholds read from an analysed library, validated and sorted by source frame
/// once (MotionGraphBuilder::set_library) and shared, read-only, by every graph built from it.
struct GraphLibrary {
  /// Frames of each clip of the library.
  std::vector<int32_t> frame_counts;
  /// Candidate rows left out because they join clips of different groups (see set_library).
  int64_t left_out_rows = 0;
  /// Node of the first valid frame of each clip, plus the node count at the end; clip c's
  /// frame f is node clip_node_begin[c] + f − kWindowHalfWidth.
  std::vector<int32_t> clip_node_begin;
  /// Clip of each node.
  std::vector<int32_t> node_clip;
  /// Rows leaving node v are entries row_begin[v] … row_begin[v + 1] − 1 of the arrays below.
  std::vector<int32_t> row_begin;
  /// Candidate table row of each entry; a node's entries ascend by destination clip and frame.
  std::vector<int32_t> row;
  /// Node each entry continues at (destination frame + 1), or −1 when that frame has no window.
  std::vector<int32_t> next_node;
  /// Destination clip of each entry.
  std::vector<int32_t> dst_clip;
  /// Entries landing on node w (next_node == w) are in_entry[in_begin[w]] … [in_begin[w+1] − 1].
  std::vector<int32_t> in_begin;
  /// Entry indices grouped by the node they continue at.
  std::vector<int32_t> in_entry;
  /// Source node of each in_entry element.
  std::vector<int32_t> in_src;
  /// Posture correlation P of each entry.
  std::vector<float> posture;
  /// BODY similarity of each entry.
  std::vector<float> s_body;
  /// EFFORT similarity of each entry.
  std::vector<float> s_effort;
  /// SHAPE similarity of each entry.
  std::vector<float> s_shape;
  /// SPACE similarity of each entry.
  std::vector<float> s_space;
  /// P_ref of the robust posture normalisation over the entries (robust_posture_reference).
  double robust_posture_ref = 1.0;
};

/// The paper-P threshold a graph built with `params` from `library` applies: t_mg itself, or
/// its robust equivalent (paper_posture_threshold).
double applied_posture_threshold(const GraphParams& params, const GraphLibrary& library);

/// A built graph: which frames and transitions a walk may use. The transitions are not copied
/// out: a kept transition is an entry of the shared library that passed the thresholds and
/// joins two kept nodes (see for_each_transition), so a rebuild writes one byte per candidate.
struct MotionGraph {
  /// The library the graph was built from (shared with the builder and other graphs).
  std::shared_ptr<const GraphLibrary> library;
  /// The parameters it was built with.
  GraphParams params;
  /// Whether each library entry passed the thresholds (and has a node to continue at).
  std::vector<uint8_t> entry_pass;
  /// Whether each node survived the pruning.
  std::vector<uint8_t> node_kept;
  /// What the rebuild kept and removed.
  GraphStats stats;

  /// Number of clips.
  int32_t clip_count() const;
  /// Number of nodes (frames with a window) before pruning.
  int32_t node_count() const;
  /// Node of a clip frame, or −1 when the clip or frame is out of range or has no window.
  int32_t node(int32_t clip, int32_t frame) const;
  /// Clip of a node.
  int32_t node_clip(int32_t node) const { return library->node_clip[node]; }
  /// Frame of a node inside its clip.
  int32_t node_frame(int32_t node) const {
    return node - library->clip_node_begin[node_clip(node)] + kWindowHalfWidth;
  }
  /// Whether a clip frame is a kept node.
  bool kept(int32_t clip, int32_t frame) const {
    const int32_t v = node(clip, frame);
    return v >= 0 && node_kept[v] != 0;
  }
  /// Whether library entry k is a kept transition (its source node must be kept too).
  bool entry_kept(int32_t k) const {
    return entry_pass[k] != 0 && node_kept[library->next_node[k]] != 0;
  }
  /// Ranking score of library entry k under the graph's method: P for mg, S for the others.
  float score(int32_t k) const;
  /// Calls f(entry) for every kept transition leaving node v (none when v is not kept).
  template <class F>
  void for_each_transition(int32_t v, F&& f) const {
    if (!node_kept[v]) return;
    for (int32_t k = library->row_begin[v]; k < library->row_begin[v + 1]; ++k) {
      if (entry_kept(k)) f(k);
    }
  }
};

/// Builds graphs from one analysed library again and again. set_library validates the table
/// once and keeps a compact copy of what the thresholds read, sorted by source frame; build()
/// then filters, reduces, segments and searches, reusing every buffer (its own and the
/// output's), so a slider change allocates nothing once the buffers have grown.
///
/// Reduction: within one clip every frame reaches the later ones, so a transition (s → t)
/// between clips C and D is implied by another (s′ → t′) with s′ ≥ s and t′ ≤ t. Only the
/// transitions not implied this way (a staircase per clip pair) enter the segment graph; the
/// reachability, hence the components, is the same. For the Motion Graph, whose filter is one
/// threshold on P, set_library finds for every entry the largest P among the entries that
/// would imply it; an entry enters the reduction only for thresholds between that P and its
/// own, so a rebuild visits those few entries instead of all of them. The LMA methods pass few
/// entries, and their reduction visits only the ones that pass.
class MotionGraphBuilder {
 public:
  /// A builder that runs the filter and reduction on `pool` (nullptr: on the calling thread
  /// only). The graph is the same either way. A pool runs one loop at a time, so a rebuild on a
  /// pool that is busy with an analysis waits for it: give interactive rebuilds an idle pool.
  explicit MotionGraphBuilder(ThreadPool* pool = nullptr) : pool_(pool) {}
  /// Validates and copies the library: every row names clips in range and frames with a full
  /// window. Rows may come in any order. With `clip_group` (one number per clip), rows between
  /// clips of different groups are left out, e.g. between skeletons a dance cannot blend (see
  /// skeleton_groups); entries keep their row numbers in `table`. On error the builder keeps no
  /// library.
  Status set_library(const CandidateTable& table, std::span<const int32_t> frame_counts,
                     std::span<const int32_t> clip_group = {});
  /// True once set_library succeeded.
  bool has_library() const { return library_ != nullptr; }
  /// Rebuilds `out` for `params`. Fails on invalid parameters or without a library.
  Status build(const GraphParams& params, MotionGraph& out);
  /// Runs the rebuild's threshold and compaction loops with the kernels of `isa` instead of
  /// default_isa() (for tests and benchmarks); the graph is the same. False, and no change, when
  /// this CPU cannot run them.
  bool set_isa(Isa isa);
  /// The instruction set of the rebuild's kernels.
  Isa isa() const { return isa_; }

 private:
  // What one chunk of clips found in steps 1 and 2 of build().
  struct Chunk {
    std::vector<int32_t> earliest;
    std::vector<int32_t> passing;
    std::vector<int32_t> passing_next;
    std::vector<int32_t> src;
    std::vector<int32_t> next;
    size_t reduced = 0;
    int64_t playable = 0;
    int64_t unplayable = 0;
  };
  // The entries a Motion Graph reduction can ever keep (see set_library), in the order the
  // reduction visits them; chunk i owns elements mg_chunk_begin_[i] … mg_chunk_begin_[i+1] − 1.
  struct MgReducible {
    std::vector<int32_t> src;
    std::vector<int32_t> next;
    std::vector<float> posture;
    std::vector<float> dominator;
  };
  // What every chunk of one rebuild reads; the loops copy it into locals, because the byte
  // stores into `pass` may alias anything and values reached through memory would be reloaded
  // after every store.
  struct RebuildPass {
    uint8_t* pass = nullptr;                        // the output's entry_pass
    float key[5] = {0.0f, 0.0f, 0.0f, 0.0f, 1.0f};  // normalised weights of S (see style_key_)
    float t_mg = 0.0f;
    float t_lma = 0.0f;
    bool lma = false;
    bool restyle = false;  // S must be recomputed for new weights
  };

  // set_library's stages (graph_library.cpp).
  Status index_rows(const CandidateTable& table, std::span<const int32_t> frame_counts,
                    std::span<const int32_t> clip_group, GraphLibrary& lib);
  void copy_entries(const CandidateTable& table, std::span<const int32_t> clip_group,
                    GraphLibrary& lib);
  void index_arrivals(GraphLibrary& lib);
  void plan_chunks(const GraphLibrary& lib);
  // Step 1 (graph_thresholds.cpp): S for new weights and the threshold filter of one chunk.
  RebuildPass prepare_pass(const GraphParams& params, uint8_t* pass) const;
  void threshold_chunk(int64_t item, const RebuildPass& rebuild);
  // Step 2 (graph_reduction.cpp): the reductions, and what the MG one can ever keep.
  void find_mg_reducible();
  void reduce_mg_chunk(int64_t item, float t_mg);
  void reduce_lma_chunk(int64_t item, const uint8_t* pass);
  // Steps 3 and 4 (graph_components.cpp): segments, and the largest cyclic component.
  void build_segments();
  int32_t largest_component(int64_t& cyclic);
  // Step 5 (graph_statistics.cpp): kept nodes and statistics.
  void write_graph(const GraphParams& params, const uint8_t* pass, int32_t best, int64_t cyclic,
                   MotionGraph& out) const;

  ThreadPool* pool_ = nullptr;
  Isa isa_ = default_isa();
  std::shared_ptr<GraphLibrary> library_;
  std::vector<int32_t> chunk_clip_begin_;
  std::vector<Chunk> chunks_;
  MgReducible mg_reducible_;
  std::vector<int32_t> mg_chunk_begin_;
  // 1 for entries with a node to continue at, 0 for unplayable ones.
  std::vector<uint8_t> playable_;
  // S of every entry for the weights in style_key_ (recomputed only when the weights change).
  std::vector<float> style_;
  float style_key_[5] = {-1.0f, -1.0f, -1.0f, -1.0f, -1.0f};
  // Totals of the last rebuild's chunks.
  int64_t playable_total_ = 0;
  int64_t unplayable_total_ = 0;
  size_t reduced_total_ = 0;
  // Scratch of build().
  std::vector<uint8_t> starts_;
  std::vector<int32_t> seg_of_node_;
  std::vector<int32_t> seg_first_;
  std::vector<int32_t> seg_begin_;
  std::vector<int32_t> seg_targets_;
  std::vector<int32_t> seg_fill_;
  std::vector<int32_t> seg_next_;
  std::vector<int64_t> comp_frames_;
  SccResult scc_;
  SccScratch scc_scratch_;
};

/// One-off convenience: validates, builds and returns a graph (tests, command-line tools).
Result<MotionGraph> build_motion_graph(const CandidateTable& table,
                                       std::span<const int32_t> frame_counts,
                                       const GraphParams& params,
                                       std::span<const int32_t> clip_group = {});

}  // namespace ks
