#pragma once
// The library analysis as the desktop program runs it: on a background thread (which hands the
// work to the core thread pool), so the window never waits for it. The UI thread starts a run,
// reads its progress counters every frame, may cancel it, and calls poll() to swap in what a
// finished run produced. A run first looks for a saved analysis of the same inputs and
// parameters and loads it instead of analysing; otherwise it analyses and saves the result.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/desktop/background_run.h"
#include "core/analysis/library_analysis.h"
#include "core/io/analysis_cache.h"

namespace ks::desktop {

/// What a run analyses and where it keeps the saved analysis.
struct AnalysisRequest {
  /// BVH files and folders, as the library was given them.
  std::vector<std::string> inputs;
  /// Analysis parameters; the pool, progress and cancel fields are set by the job.
  LibraryAnalysisOptions options;
  /// Folder of saved analyses; empty means nothing is loaded or saved.
  std::string cache_folder;
  /// When false the library is analysed again even if a saved analysis exists (and the saved
  /// one is replaced).
  bool use_cache = true;
};

/// Where the job is.
enum class AnalysisState {
  /// Nothing was started yet.
  idle,
  /// A run is working (see AnalysisJob::step).
  running,
  /// The last run produced an analysis (see AnalysisJob::result).
  finished,
  /// The last run stopped with an error (see AnalysisJob::message).
  failed,
  /// The last run was cancelled before it finished.
  cancelled,
};

/// What a running run is doing.
enum class AnalysisStep {
  /// Hashing the inputs and reading a saved analysis, if there is one.
  checking_cache,
  /// Analysing the library.
  analysing,
  /// Writing the saved analysis.
  saving,
};

/// The background analysis of the library. Every member is called from the UI thread only.
class AnalysisJob {
 public:
  AnalysisJob();
  /// Cancels every run and waits for its thread, so nothing outlives the job.
  ~AnalysisJob();
  AnalysisJob(const AnalysisJob&) = delete;
  AnalysisJob& operator=(const AnalysisJob&) = delete;

  /// Starts a run of `request`. A run still going is cancelled and left to end on its own
  /// (poll() joins it), so this never waits. The result of an earlier run stays available
  /// until the new one finishes, unless the inputs changed.
  void start(AnalysisRequest request);
  /// Asks the running run, if any, to stop; it ends soon after (see poll()). Never waits.
  void cancel();
  /// Cancels the running run, if any, and forgets the last result: the library was emptied, and
  /// no analysis of it remains. Never waits.
  void forget();
  /// Joins runs that have ended and, when the current one has, takes over its outcome. Call it
  /// every frame. Returns true when the state changed because a run ended.
  bool poll();
  /// Waits up to `seconds` for the current run to end, then polls. Returns true when no run is
  /// going any more. For the screenshot mode and tests; the interactive UI never waits.
  bool wait(double seconds);

  /// Where the job is.
  AnalysisState state() const { return runs_.state(); }
  /// What the running run is doing (meaningful while state() is running).
  AnalysisStep step() const;
  /// Progress counters of the current (or last) run; all zero before the first run.
  const AnalysisProgress& progress() const;
  /// Increases by one with every start(), so readers can tell a new run from the last one.
  int run_number() const { return run_number_; }
  /// Seconds since the current run started, or how long the last run took once it ended.
  double elapsed_seconds() const;

  /// The analysis of the last finished run, or nullptr. Shared, so readers may keep it while
  /// a new run replaces it.
  const std::shared_ptr<const CachedAnalysis>& result() const { return result_; }
  /// True when result() was loaded from a saved analysis rather than made by this program.
  bool from_cache() const { return from_cache_; }
  /// How long each stage of the last finished run took, or nothing when its result was loaded
  /// from a saved analysis (saved analyses do not keep timings).
  const std::optional<AnalysisTimings>& timings() const { return timings_; }
  /// The saved-analysis file the last run loaded or wrote (empty when it did neither).
  const std::string& cache_file() const { return cache_file_; }
  /// Why the last run failed (empty otherwise).
  const std::string& message() const { return runs_.message(); }
  /// A problem with the saved analysis in the last run, in one line: a corrupt or out-of-date
  /// file that was rebuilt, or a file that could not be written (empty when all went well).
  const std::string& cache_note() const { return cache_note_; }

 private:
  // What a run hands back besides its outcome: written by its worker, read by the UI thread
  // (the step and the counters while it works, the rest once it ended).
  struct Notes;
  // What a finished run found.
  struct Found {
    std::shared_ptr<const CachedAnalysis> analysis;
    std::vector<std::string> inputs;
    bool from_cache = false;
    std::optional<AnalysisTimings> timings;
  };

  // One run, on its own thread.
  static RunOutcome<Found> work(const AnalysisRequest& request, Notes& notes,
                                const CancelFlag& cancel);
  bool take_over();  // the outcome of a run that ended and was not taken over yet

  BackgroundRun<Found, AnalysisState> runs_;
  std::shared_ptr<Notes> notes_;  // of the current (or last) run
  int run_number_ = 0;
  double last_seconds_ = 0.0;
  std::shared_ptr<const CachedAnalysis> result_;
  std::vector<std::string> result_inputs_;
  bool from_cache_ = false;
  std::optional<AnalysisTimings> timings_;
  std::string cache_file_;
  std::string cache_note_;
  bool taken_over_ = true;
};

}  // namespace ks::desktop
