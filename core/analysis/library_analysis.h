#pragma once
// The whole analysis of a library: load every clip (BVH -> metres, y up, 30 fps, joint map),
// forward kinematics to the canonical joints, the posture stage (candidate transitions) and the
// style stage (four LMA similarities at every candidate), with per-stage progress and timings.

#include <string>
#include <vector>

#include "core/analysis/candidates.h"
#include "core/analysis/posture_tiles.h"
#include "core/analysis/style_library.h"
#include "core/base/result.h"
#include "core/jobs/progress.h"
#include "core/motion/canonical_motion.h"
#include "core/motion/clip_loader.h"

namespace ks {

/// Progress of each stage, polled by a UI or a terminal progress bar.
struct AnalysisProgress {
  /// Files loaded of files found.
  StageProgress load;
  /// Posture tiles done of tiles in total.
  StageProgress posture;
  /// Style stage: 0 of 1 until it finishes.
  StageProgress lma;
};

/// What to analyse and how.
struct LibraryAnalysisOptions {
  /// How clips are read (units, up axis, joint map overrides); the frame rate is always 30.
  LoadOptions load;
  /// Local minima with P below this floor are not kept (T_MG can later go down to it).
  double min_posture = 0.5;
  /// Candidate budget: each source frame keeps its best this many local minima by P, so memory
  /// and rebuild time grow linearly with the library's frames (0 keeps every minimum, the
  /// default while the evaluation's figures are those of full tables). 32 keeps 93 % of
  /// Bandai-1's LMA MG edges with half its rows (docs/PERFORMANCE.md).
  int candidates_per_frame = 0;
  /// Whether to run the style (LMA) stage; without it the s_* columns stay NaN.
  bool style = true;
  /// Whether to add, after the clips, a left/right mirrored copy of each (core/motion/mirror.h).
  bool mirror = false;
  /// Pool for every stage; nullptr means shared_thread_pool().
  ThreadPool* pool = nullptr;
  /// Progress counters, or nullptr.
  AnalysisProgress* progress = nullptr;
  /// Checked between work items of every stage.
  const CancelFlag* cancel = nullptr;
};

/// One analysed clip, as the rest of the program refers to it.
struct LibraryClip {
  /// The file it was read from.
  std::string path;
  /// Display name (file name without extension; "NAME (mirror)" for a mirrored copy).
  std::string name;
  /// Frames at 30 fps.
  int frames = 0;
  /// Frame rate of the file.
  double source_fps = 0.0;
  /// Metres per file unit used.
  double scale = 1.0;
  /// True when this entry is the mirrored copy of the clip read from `path`.
  bool mirror = false;
};

/// Wall-clock seconds per stage.
struct AnalysisTimings {
  /// Reading, resampling and forward kinematics.
  double load = 0.0;
  /// The posture stage.
  double posture = 0.0;
  /// The style (LMA) stage, features and candidate similarities.
  double lma = 0.0;
  /// Everything.
  double total = 0.0;
  /// Instruction set the posture kernels ran with (core/base/cpu_isa.h).
  Isa posture_isa = Isa::baseline;
};

/// The result of analysing a library.
struct LibraryAnalysis {
  /// The analysed clips; candidate clip indices refer to this order.
  std::vector<LibraryClip> clips;
  /// The loaded clips (30 fps, metres), same order, for playback, synthesis and export.
  std::vector<Clip> motions;
  /// Canonical joint positions of every clip, same order.
  std::vector<CanonicalMotion> canonical;
  /// Candidate transitions with posture and (unless disabled) style columns.
  CandidateTable candidates;
  /// Frozen z-score statistics of the LMA measurements (window_count 0 without style).
  ZScoreStats style_stats;
  /// Smallest and largest posture distance over all window pairs, m².
  double distance_min = 0.0, distance_max = 0.0;
  /// Ordered window pairs compared.
  int64_t window_pairs = 0;
  /// Posture counters (GEMM flops and time, tiles).
  PostureStats posture_stats;
  /// Per-file problems: files that could not be read or were too short (skipped), and warnings.
  std::vector<std::string> warnings;
  /// Stage timings.
  AnalysisTimings seconds;
  /// Total frames of the analysed clips.
  int64_t frame_count() const;
};

/// Analyses the BVH files and folders in `inputs`. Files that cannot be read, cannot be mapped
/// or are shorter than one 35-frame window are skipped with a warning; fails only when no clip
/// is left or the run was cancelled. With `mirror`, the mirrored copies follow the clips in the
/// clips' order (a clip that cannot be mirrored is a warning and has no copy).
Result<LibraryAnalysis> analyze_library(const std::vector<std::string>& inputs,
                                        const LibraryAnalysisOptions& options = {});

}  // namespace ks
