#pragma once
// A progress bar on stderr for long CLI jobs, drawn from a background thread that polls the
// job's atomic counters; silent when stderr is not a terminal.

#include <atomic>
#include <thread>

#include "core/analysis/library_analysis.h"

namespace ks::cli {

/// Draws "load ####  posture ####  lma ##" on stderr until stopped (or destroyed).
class TerminalProgress {
 public:
  /// Starts drawing `progress` when stderr is a terminal and `enabled`.
  TerminalProgress(const AnalysisProgress& progress, bool enabled);
  /// Stops drawing and clears the line.
  ~TerminalProgress();
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

 private:
  void draw() const;

  const AnalysisProgress& progress_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace ks::cli
