#pragma once
// The analysis cache (.ksa): everything the graph, synthesis and evaluation need from a library
// analysis, so they never recompute it. A versioned header carries a key — a hash of the input
// files' contents and of every analysis parameter — and a checksum of the payload; a stale,
// truncated or corrupt file is reported as such and must be rebuilt, never trusted.

#include <string>
#include <vector>

#include "core/analysis/library_analysis.h"
#include "core/base/result.h"

namespace ks {

/// What an analysis was made from: the inputs as given and every parameter that changes results.
struct AnalysisRecipe {
  /// BVH files and folders, as given.
  std::vector<std::string> inputs;
  /// Posture floor.
  double min_posture = 0.5;
  /// Candidates kept per source frame (0: every local minimum, as in caches made before the
  /// budget).
  int candidates_per_frame = 0;
  /// Whether the style stage ran.
  bool style = true;
  /// Metres per file unit, 0 for automatic.
  double scale = 0.0;
  /// Up axis of the files.
  UpAxis up = UpAxis::y;
  /// Joint map corrections.
  JointMapOverrides overrides;
  /// Whether mirrored copies of the clips follow them.
  bool mirror = false;
};

/// The recipe of analysing `inputs` with `options`.
AnalysisRecipe make_recipe(const std::vector<std::string>& inputs,
                           const LibraryAnalysisOptions& options);
/// The analysis options a recipe stands for (no pool, progress or cancel flag).
LibraryAnalysisOptions recipe_options(const AnalysisRecipe& recipe);

/// The cached part of a LibraryAnalysis (clips are re-read from their files when needed).
struct CachedAnalysis {
  /// Key of the inputs and parameters this analysis was made from (see analysis_key).
  uint64_t key = 0;
  /// The inputs and parameters themselves, so freshness can be checked later.
  AnalysisRecipe recipe;
  /// The analysed clips, in candidate index order (a mirrored copy is rebuilt from its file).
  std::vector<LibraryClip> clips;
  /// The candidate table.
  CandidateTable candidates;
  /// Frozen LMA z-score statistics.
  ZScoreStats style_stats;
  /// Posture distance range over all window pairs, m².
  double distance_min = 0.0, distance_max = 0.0;
  /// Ordered window pairs compared.
  int64_t window_pairs = 0;
  /// Per-file problems reported by that run.
  std::vector<std::string> warnings;
};

/// The most frames a library's analysis may hold in all: 10 million, about 92 hours at 30 fps,
/// 23 times the largest library measured (docs/PERFORMANCE.md). A cache claiming more is refused
/// before a graph sized by its frames is allocated.
inline constexpr int64_t kMaxLibraryFrames = 10'000'000;

/// Version of the file layout written; bump it when the layout changes. Version 2 files (before
/// mirrored copies) and version 3 files (before the candidate budget) are still read.
inline constexpr uint32_t kAnalysisCacheVersion = 4;
/// The oldest layout still read.
inline constexpr uint32_t kOldestAnalysisCacheVersion = 2;
/// Version of the analysis maths, hashed into every key: bump it when the analysis computes
/// something else, which makes every cache stale.
inline constexpr uint32_t kAnalysisMathsVersion = 2;

/// The key of an analysis: hashes the recipe's parameters and the contents of every file its
/// inputs expand to, in order (a missing or unreadable input is hashed as such, so it changes the
/// key too). Computed before analysing, so a file edited during the run makes the cache stale.
uint64_t analysis_key(const AnalysisRecipe& recipe);

/// Serialises an analysis with its recipe and key. Deterministic: the same analysis gives the
/// same bytes (timings are not stored).
std::string encode_analysis(const LibraryAnalysis& analysis, const AnalysisRecipe& recipe,
                            uint64_t key);

/// Parses a cache file's bytes; an Error says what is wrong (not a cache, other version,
/// truncated, corrupt). `name` is used in messages.
Result<CachedAnalysis> decode_analysis(std::string_view bytes, const std::string& name);

/// Writes the cache atomically.
Status save_analysis(const std::string& path, const LibraryAnalysis& analysis,
                     const AnalysisRecipe& recipe, uint64_t key);

/// Reads and checks a cache file (layout and checksum; see is_fresh for staleness).
Result<CachedAnalysis> load_analysis(const std::string& path);

/// True when the files the cache was made from are unchanged (its key matches its recipe now).
bool is_fresh(const CachedAnalysis& cached);

/// The error of the stale cache at `path`: "PATH: stale analysis: its BVH files or folders
/// changed since it was made (run analyze again)", and why, when an input is missing: "; its
/// input X is gone (moved, renamed or deleted?)", or for a relative input, that it is read
/// relative to the folder the analysis ran in.
Error stale_analysis_error(const std::string& path, const AnalysisRecipe& recipe);

/// load_analysis, then an Error when the cache is stale (stale_analysis_error).
Result<CachedAnalysis> load_fresh_analysis(const std::string& path);

}  // namespace ks
