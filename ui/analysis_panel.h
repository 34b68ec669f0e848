#pragma once
// The analysis panel: run or cancel the library analysis, choose whether mirrored copies join
// the library, watch each stage's progress with its elapsed and remaining time, and read the
// summary (clips, frames, candidate transitions, stage timings) and the files that were left out.
// The panel only shows and asks; the program runs the analysis.

#include <array>
#include <string_view>

#include "core/analysis/library_analysis.h"
#include "core/io/analysis_cache.h"
#include "ui/panel_layout.h"
#include "ui/stage_timer.h"

namespace ks::ui {

/// Where the analysis is, as the panel tells it.
enum class AnalysisStatus {
  /// No analysis was started.
  not_started,
  /// Looking for a saved analysis of this library.
  checking_cache,
  /// Analysing the library.
  analysing,
  /// Saving the finished analysis for next time.
  saving,
  /// The analysis is ready.
  finished,
  /// The analysis stopped with an error.
  failed,
  /// The user stopped the analysis.
  cancelled,
};

/// What the analysis panel shows this frame.
struct AnalysisView {
  /// Where the analysis is.
  AnalysisStatus status = AnalysisStatus::not_started;
  /// Counters of the current run (read while it runs); nullptr when there is none.
  const AnalysisProgress* progress = nullptr;
  /// Changes with every new run, so the stage clocks start again.
  int run_number = 0;
  /// Seconds the current run has taken, or the last one took.
  double elapsed = 0.0;
  /// The finished analysis, or nullptr.
  const CachedAnalysis* result = nullptr;
  /// True when `result` was loaded from a saved analysis.
  bool from_cache = false;
  /// How long each stage of the finished analysis took; nullptr when it was loaded from a
  /// saved analysis (which keeps no timings).
  const AnalysisTimings* timings = nullptr;
  /// Why the analysis failed, when it did.
  std::string_view message;
  /// A problem with the saved analysis (rebuilt, or not saved), or empty.
  std::string_view cache_note;
  /// Whether the analysis adds a left/right mirrored copy of every clip (the check box).
  bool mirror = false;
};

/// What the user asked for in the panel this frame.
enum class AnalysisAction {
  /// Nothing.
  none,
  /// Analyse the library (again) from its files.
  run,
  /// Stop the running analysis.
  cancel,
  /// Turn the mirrored copies on or off (the opposite of AnalysisView::mirror).
  toggle_mirror,
};

/// The analysis panel, with the clocks that time each stage of the run it watches.
class AnalysisPanel {
 public:
  /// Draws the panel at `rect` (see place_next_panel); `now` is a steady clock in seconds.
  /// Returns what the user asked for.
  AnalysisAction draw(const AnalysisView& view, const Rect& rect, bool relayout, double now);

 private:
  void watch(const AnalysisView& view, double now);

  int run_number_ = -1;
  std::array<StageTimer, 3> timers_;  // load, posture, style
};

}  // namespace ks::ui
