#pragma once
// kinesphere-cli analyze, as its three steps: the options it reads, the report its run makes (the
// whole analysis of a library, saved as a .ksa cache file) and the printing of that report as
// JSON or as two lines of text.

#include <string>
#include <vector>

#include "app/cli/command_steps.h"
#include "core/analysis/library_analysis.h"

namespace ks::cli {

/// What `analyze` was asked to do.
struct AnalyzeOptions {
  /// The BVH files and folders of the library.
  std::vector<std::string> inputs;
  /// Path of the cache file written (.ksa).
  std::string output;
  /// How the library is read and analysed (the run sets the progress).
  LibraryAnalysisOptions analysis;
  /// Threads of the shared pool (0: leave it as it is).
  int threads = 0;
  /// Print JSON instead of text (and draw no progress bar).
  bool json = false;
};

/// What `analyze` computed and saved.
struct AnalyzeReport {
  /// The analysis, as saved.
  LibraryAnalysis analysis;
  /// Threads of the shared pool that ran it.
  int threads = 0;
  /// Peak resident memory of the process once the cache was saved, MB.
  double peak_rss_mb = 0.0;
  /// Seconds spent on the inputs' key (reading and hashing every input file) before analysing.
  double key_seconds = 0.0;
  /// Seconds spent writing the cache (encoding, writing, syncing, renaming).
  double save_seconds = 0.0;
  /// Seconds from the process's start until the cache was saved (process_age_seconds).
  double process_seconds = 0.0;
};

/// Reads the arguments of `analyze`; a failure is a usage error (exit 2) or an unreadable joint
/// map file (exit 1).
Outcome<AnalyzeOptions> parse_analyze_options(const Args& args);

/// Analyses the library with a progress bar on stderr, prints its warnings and saves the cache.
Outcome<AnalyzeReport> run_analyze(const AnalyzeOptions& options);

/// Prints the report on stdout: one JSON object, or counts and stage timings for people.
void print_analyze(const AnalyzeOptions& options, const AnalyzeReport& report);

}  // namespace ks::cli
