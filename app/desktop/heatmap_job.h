#pragma once
// The similarity map of two clips as the desktop program computes it: on a background thread
// (which hands the blocks to a thread pool), so the window never waits. The UI thread starts a
// run when the panel's clip pickers change, reads its progress every frame, and calls poll() to
// take over a finished map. A new start() cancels the run still going. Weight sliders do not
// start a run: reweight() updates S of the map in hand (milliseconds).

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "app/desktop/background_run.h"
#include "core/analysis/pair_heatmap.h"
#include "core/analysis/style_library.h"
#include "core/io/analysis_cache.h"
#include "core/motion/clip_loader.h"

namespace ks::desktop {

/// What a run computes: copies of everything it reads, so the library may change meanwhile.
struct HeatmapRequest {
  /// Library (analysis) index of the clip the transitions leave (rows).
  int32_t clip_a = 0;
  /// Library index of the clip the transitions go to (columns).
  int32_t clip_b = 0;
  /// Clip A as loaded (30 fps, metres) and its joint map.
  Clip motion_a;
  /// Canonical joint map of clip A.
  JointMap map_a;
  /// Clip B as loaded.
  Clip motion_b;
  /// Canonical joint map of clip B.
  JointMap map_b;
  /// The library's frozen LMA statistics; window_count 0 (no style stage) gives a map of P only.
  ZScoreStats style_stats;
  /// Feature and correlation choices; the defaults are the library analysis's.
  StyleLibraryOptions style;
  /// Weights of S (the graph sliders').
  StyleWeights weights;
  /// Posture distance range of the library, m².
  double distance_min = 0.0;
  /// Largest posture distance of the library, m².
  double distance_max = 0.0;
  /// Candidates from A to B (pair_candidates of the table the graphs are built from).
  std::vector<HeatmapCandidate> candidates;
  /// Largest number of cells along each side.
  int max_cells = kHeatmapDefaultCells;
  /// Pool for the blocks; nullptr means shared_thread_pool() (a run waits while another loop,
  /// e.g. a library analysis, holds that pool).
  ThreadPool* pool = nullptr;
};

/// Builds the request for analysed clips `clip_a` → `clip_b`: finds the two loaded clips by
/// file path (`clips[i]` was read from `paths[i]`), copies them, and takes the library's
/// statistics and range from `analysis` and the candidates from `table` (the table the graphs
/// are built from; its rows are what a preview names). Fails when an index is out of range or
/// an analysed clip is not loaded with the analysed length.
Result<HeatmapRequest> make_heatmap_request(const CachedAnalysis& analysis,
                                            const CandidateTable& table,
                                            std::span<const LoadedClip> clips,
                                            std::span<const std::string> paths, int32_t clip_a,
                                            int32_t clip_b, const StyleWeights& weights);

/// Where the job is.
enum class HeatmapJobState {
  /// Nothing was started yet.
  idle,
  /// A run is working.
  running,
  /// The last run produced a map (see HeatmapJob::heatmap).
  finished,
  /// The last run failed (see HeatmapJob::message).
  failed,
  /// The last run was cancelled before it finished.
  cancelled,
};

/// The background computation of similarity maps. Every member is called from the UI thread.
class HeatmapJob : private BackgroundRun<PairHeatmap, HeatmapJobState> {
 public:
  /// Starts a run of `request`; a run still going is cancelled and left to end on its own
  /// (poll() joins it), so this never waits. The last finished map stays until the new one is
  /// ready.
  void start(HeatmapRequest request);

  /// The last finished map, or nullptr. Its clip_a / clip_b say which pair it shows.
  const PairHeatmap* heatmap() const { return result(); }
  /// Recomputes S of the map in hand for new weights (a slider moved); later runs should be
  /// started with the same weights.
  void reweight(const StyleWeights& weights);

  /// Cancels (never waits), joins ended runs every frame (poll, true when a run ended), waits
  /// up to some seconds for the current run (tests, screenshots), and says where the job is, how
  /// far the running run is (0 to 1) and why the last run failed; see BackgroundRun. Destroying
  /// the job cancels every run and waits for its thread.
  using BackgroundRun::cancel;
  using BackgroundRun::message;
  using BackgroundRun::poll;
  using BackgroundRun::progress;
  using BackgroundRun::state;
  using BackgroundRun::wait;
};

}  // namespace ks::desktop
