#pragma once
// An analysed library opened for graphs, synthesis, evaluation and export: a fresh analysis
// cache (.ksa) plus, on request, its clips read again from their files with the recipe's load
// options (the cache stores no motion), a mirrored copy mirrored again from its file. A clip
// whose file no longer gives the analysed frame count makes the whole library stale, so graph
// indices always match the motion.

#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/io/analysis_cache.h"
#include "core/jobs/thread_pool.h"
#include "core/motion/canonical_motion.h"
#include "core/motion/clip.h"
#include "core/motion/joint_map.h"

namespace ks {

/// What to read besides the cache.
struct OpenLibraryOptions {
  /// Also read the clips (motions and canonical joints); needed to bake, export, or score
  /// examples, not to build graphs or walk them.
  bool load_motions = true;
  /// Pool the clips are read on; nullptr means shared_thread_pool().
  ThreadPool* pool = nullptr;
};

/// The opened library. Clip index c means the same clip everywhere below.
struct AnalysedLibrary {
  /// Where the cache was read from.
  std::string path;
  /// The cache: clips, candidate table, frozen style statistics, recipe.
  CachedAnalysis analysis;
  /// Frames at 30 fps of each clip (the graph builder's input).
  std::vector<int32_t> frame_counts;
  /// Loaded clips, 30 fps, metres, y up (empty unless load_motions).
  std::vector<Clip> motions;
  /// Canonical joints of each clip (empty unless load_motions).
  std::vector<CanonicalMotion> canonical;
  /// Joint map of each clip (empty unless load_motions): how a dance baked from them finds its
  /// canonical joints.
  std::vector<JointMap> maps;
};

/// Reads a cache, refuses it when stale, and reads its clips when asked. Errors name the file;
/// a stale cache names an input that is gone, or a relative input missing from the working
/// folder (the inputs are read as given, relative to the folder the analysis ran in); see
/// stale_analysis_error.
Result<AnalysedLibrary> open_analysed_library(const std::string& path,
                                              const OpenLibraryOptions& options = {});

}  // namespace ks
