#pragma once
// Posture analysis of a whole library (LMA_SPEC §9, DESIGN "Analysis at scale"): the Kovar
// window distance D for every window pair of every ordered clip pair (a clip with itself too,
// outside the band |i − j| < 35), without ever holding the N×N matrix, and the local minima of D
// that become candidate transitions.
//
// How: all clips are laid end to end as one sequence of frames. The anchor × anchor grid is cut
// into square tiles; D is symmetric, so only tiles on or above the diagonal are computed and
// the other half is read off them. Per tile, the frame-pair products Σ_joints xx′+zz′, xz′−zx′
// and yy′ are float GEMMs (Eigen, one thread per tile) over coordinates centred per clip and per
// tile block; their 35-frame window sums are running sums in double along the diagonals (tiles
// overlap by the half window plus a one-anchor halo); D follows from the closed form. Minima are
// found per tile on the halo'd block, D_min/D_max are per-tile reductions, and the tiles'
// results are merged in tile order, so nothing depends on the thread count.

#include <cstdint>
#include <optional>
#include <span>

#include "core/analysis/candidates.h"
#include "core/base/cpu_isa.h"
#include "core/base/result.h"
#include "core/jobs/progress.h"
#include "core/jobs/thread_pool.h"

namespace ks {

struct CanonicalMotion;

/// What the library posture analysis does and where it reports.
struct PostureOptions {
  /// Local minima with posture correlation P below this floor are dropped, in [0, 1]. T_MG can
  /// later be lowered live down to this value without re-analysis.
  double min_posture = 0.5;
  /// Anchors per tile side. Results depend on it only through float rounding; 256–1024 perform
  /// alike. Must be in [16, 4096].
  int tile_anchors = 512;
  /// Candidate budget: each source frame keeps only its best this many local minima by P (before
  /// the floor), so the table grows linearly with frames. 0 keeps every minimum. In [0, 4096].
  int candidates_per_frame = 0;
  /// Also return every computed window pair, not only candidates. O(N²) memory: for tests and
  /// diagnostics on small libraries only.
  bool keep_every_pair = false;
  /// Pool that runs the tiles; nullptr means shared_thread_pool().
  ThreadPool* pool = nullptr;
  /// Tile progress (started with the tile count), or nullptr.
  StageProgress* progress = nullptr;
  /// Checked between tiles; when set, the analysis stops and returns a cancelled result.
  const CancelFlag* cancel = nullptr;
  /// Instruction set of the tile kernels; nullopt means default_isa() (the best this CPU runs,
  /// or KS_ISA). A level the CPU cannot run is refused.
  std::optional<Isa> isa;
};

/// Counters and timings of one run, for reports and benchmarks.
struct PostureStats {
  /// Tiles computed.
  int64_t tiles = 0;
  /// Floating-point operations of the frame-pair GEMMs (multiply and add counted separately).
  double gemm_flops = 0.0;
  /// Thread-seconds spent inside the GEMMs, summed over workers.
  double gemm_thread_seconds = 0.0;
  /// Thread-seconds spent in whole tiles, summed over workers.
  double tile_thread_seconds = 0.0;
  /// Wall seconds of the preparation (centring, window sums, packing).
  double prepare_seconds = 0.0;
  /// Wall seconds of the tile loop.
  double tiles_seconds = 0.0;
  /// Wall seconds of the merge (floor, sort, table).
  double merge_seconds = 0.0;
  /// Instruction set the tile kernels ran with.
  Isa isa = Isa::baseline;
};

/// Result of the library posture analysis.
struct PostureAnalysis {
  /// Local minima with P ≥ min_posture (at most candidates_per_frame per source frame), sorted by
  /// (src clip, src frame, dst clip, dst frame); style columns NaN. Empty when cancelled.
  CandidateTable candidates;
  /// With keep_every_pair: every computed ordered window pair (same columns and order), else
  /// empty.
  CandidateTable every_pair;
  /// Smallest D over all computed window pairs, m² (NaN when there is no pair or cancelled).
  double distance_min = 0.0;
  /// Largest D over all computed window pairs, m² (NaN when there is no pair or cancelled).
  double distance_max = 0.0;
  /// Number of ordered window pairs compared (both (A,B) and (B,A) counted).
  int64_t window_pairs = 0;
  /// Number of local minima over all ordered clip pairs, before the floor.
  int64_t local_minima = 0;
  /// True when the cancel flag stopped the run; then nothing else in this struct is meaningful.
  bool cancelled = false;
  /// Counters and timings.
  PostureStats stats;
};

/// Checks a library and options without computing anything: at least one clip, every clip valid
/// for posture windows (validate_posture_motion), options in range.
Status validate_posture_input(std::span<const CanonicalMotion> clips,
                              const PostureOptions& options);

/// Runs the posture analysis over `clips` (indices in the result refer to this order).
///
/// Local minima: cell (i, j) of the grid of ordered clip pair (A, B) is a minimum when its D is
/// below that of its 8-neighbours earlier in raster order (row i − 1, then (i, j − 1)) and not
/// above those later in raster order (LMA_SPEC C-39 for maxima of P, stated for minima of D).
/// Neighbours that are not computed (outside the clips' valid anchors or inside the same-clip
/// band) do not count. The (B, A) grid is the transpose, with its own raster order.
/// P = 1 − (D − D_min)/(D_max − D_min), with P = 1 when D_max = D_min.
Result<PostureAnalysis> analyze_posture(std::span<const CanonicalMotion> clips,
                                        const PostureOptions& options = {});

}  // namespace ks
