#pragma once
// The library and its analysis in the desktop program, without any drawing: the clips loaded
// so far (and the files that failed), every input given in order, the files waiting to join
// (dropped on the window or added from the File menu), and the background analysis of the
// inputs that exist (with or without mirrored copies), with one line on stderr when a run ends.

#include <string>
#include <vector>

#include "app/desktop/analysis_job.h"
#include "app/desktop/clip_library.h"
#include "ui/analysis_panel.h"

namespace ks::desktop {

class JointFixController;

/// The clips, their inputs and their analysis.
class LibraryController {
 public:
  /// The analysis reads every file with the joints picked in `joints` (see
  /// JointFixController::analysis_overrides); `cache_folder` keeps the saved analyses (empty:
  /// nothing is loaded or saved).
  LibraryController(const JointFixController& joints, std::string cache_folder);

  /// Loads `inputs` (files or folders) into the library, printing each file that fails. Only
  /// inputs that exist join the analysis, so one mistyped name does not stop the library's
  /// analysis from being saved (its key hashes every input); a changed library is analysed
  /// again (from a saved analysis when there is one). Returns the index of the first new clip,
  /// or -1.
  int add(const std::vector<std::string>& inputs);
  /// Keeps `path` to join the library at the next take_waiting() (a dropped file).
  void wait_to_add(const std::string& path) { waiting_.push_back(path); }
  /// The files kept by wait_to_add, in order; they are no longer kept.
  std::vector<std::string> take_waiting();
  /// True when files wait to join.
  bool has_waiting() const { return !waiting_.empty(); }
  /// Forgets every clip and input (the analysis job and its last result stay).
  void reset();

  /// Starts an analysis of every input given so far; without `use_cache` a saved analysis is
  /// not loaded but made again.
  void start_analysis(bool use_cache);
  /// Whether the analysis adds a left/right mirrored copy of every clip (off at first).
  bool mirror() const { return mirror_; }
  /// Sets whether the analysis adds mirrored copies; the next start_analysis uses it.
  void set_mirror(bool mirror) { mirror_ = mirror; }
  /// What the analysis panel shows: the job (see analysis_view) and the mirror option.
  ui::AnalysisView analysis_view() const;
  /// Stops a running analysis and waits for its threads (the window is closing).
  void stop_analysis();
  /// Prints one line on stderr when an analysis run ended that was not reported yet.
  void report_analysis();
  /// Polls the analysis (see AnalysisJob::poll) and reports a run that ended.
  void poll();

  /// The loaded clips and the failed files.
  const ClipLibrary& library() const { return library_; }
  /// The same, to load a failed file again (see JointFixController::apply).
  ClipLibrary& library() { return library_; }
  /// Every input that existed when given, in order (the analysis's inputs).
  const std::vector<std::string>& inputs() const { return inputs_; }
  /// The background analysis.
  const AnalysisJob& job() const { return job_; }
  /// The same, to cancel it.
  AnalysisJob& job() { return job_; }

 private:
  const JointFixController& joints_;
  std::string cache_folder_;
  ClipLibrary library_;
  std::vector<std::string> inputs_;
  std::vector<std::string> waiting_;
  AnalysisJob job_;
  bool mirror_ = false;
  int reported_run_ = 0;
};

}  // namespace ks::desktop
