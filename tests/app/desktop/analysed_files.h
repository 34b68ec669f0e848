#pragma once
// A fresh analysis of clip files, kept as the desktop program keeps one (the part a saved analysis
// holds), for the controller tests that start from an analysis instead of an analysis job.

#include <doctest/doctest.h>

#include <memory>
#include <string>
#include <vector>

#include "core/analysis/library_analysis.h"
#include "core/io/analysis_cache.h"

namespace ks::test {

/// The analysis of some files and the canonical motions it computed (in its clips' order).
struct AnalysedFiles {
  std::shared_ptr<const CachedAnalysis> analysis;
  std::vector<CanonicalMotion> canonical;
};

/// Analyses `files` with the default options (the test fails when that does not succeed).
inline AnalysedFiles analyse_files(const std::vector<std::string>& files) {
  Result<LibraryAnalysis> result = analyze_library(files);
  REQUIRE_MESSAGE(result.ok(), (result.ok() ? "" : result.error().message));
  auto cached = std::make_shared<CachedAnalysis>();
  cached->clips = result->clips;
  cached->candidates = result->candidates;
  cached->recipe = make_recipe(files, {});
  cached->style_stats = result->style_stats;
  cached->distance_min = result->distance_min;
  cached->distance_max = result->distance_max;
  return {cached, result->canonical};
}

}  // namespace ks::test
