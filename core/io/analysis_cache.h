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

/// The cached part of a LibraryAnalysis (clips are re-read from their files when needed).
struct CachedAnalysis {
  /// Key of the inputs and parameters this analysis was made from (see analysis_key).
  uint64_t key = 0;
  /// The analysed clips, in candidate index order.
  std::vector<LibraryClip> clips;
  /// The candidate table.
  CandidateTable candidates;
  /// Frozen LMA z-score statistics.
  ZScoreStats style_stats;
  /// Posture distance range over all window pairs, m².
  double distance_min = 0.0, distance_max = 0.0;
  /// Ordered window pairs compared.
  int64_t window_pairs = 0;
  /// Stage timings of the run that made it.
  AnalysisTimings seconds;
  /// Per-file problems reported by that run.
  std::vector<std::string> warnings;
};

/// Version of the file layout and of the analysis maths; bump it when either changes.
inline constexpr uint32_t kAnalysisCacheVersion = 1;

/// The key of an analysis: hashes the contents of every file `inputs` expand to (in order) and
/// the parameters that change results. Fails when an input cannot be read.
Result<uint64_t> analysis_key(const std::vector<std::string>& inputs,
                              const LibraryAnalysisOptions& options);

/// Serialises an analysis with its key.
std::string encode_analysis(const LibraryAnalysis& analysis, uint64_t key);

/// Parses a cache file's bytes; an Error says what is wrong (not a cache, other version,
/// truncated, corrupt). `name` is used in messages.
Result<CachedAnalysis> decode_analysis(std::string_view bytes, const std::string& name);

/// Writes the cache atomically.
Status save_analysis(const std::string& path, const LibraryAnalysis& analysis, uint64_t key);

/// Reads and checks a cache file.
Result<CachedAnalysis> load_analysis(const std::string& path);

}  // namespace ks
