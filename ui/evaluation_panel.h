#pragma once
// The evaluation panel: how the Motion Graph, the LMA Motion Graph and LMA MG* (without SPACE)
// compare on the loaded library when its clips carry style labels (the paper's §10 figures:
// transition cost, same-style shares of the cuts and of the graph's edges, edge reduction, style
// drift), with the paper's own numbers as a reference. The user gives the label rule (a
// `regex:` over file names or a `file,label` CSV), optionally a label distance CSV, the number
// of runs and transitions, and presses Run. The panel only shows and asks: the evaluation runs
// elsewhere (app/desktop/evaluation_job.h) and the program decides what Run does.

#include <string>
#include <string_view>
#include <vector>

#include "core/eval/evaluation.h"
#include "ui/panel_layout.h"
#include "ui/panel_settings.h"

namespace ks::ui {

/// Where the evaluation is.
enum class EvaluationStatus {
  /// There is no analysed library yet.
  no_analysis,
  /// Nothing was run yet (or the last run was replaced by a new rule).
  idle,
  /// A run is working.
  running,
  /// `figures` holds the last run's figures.
  finished,
  /// The last run failed (see message).
  failed,
  /// The last run was cancelled.
  cancelled,
};

/// What the panel shows this frame.
struct EvaluationView {
  /// Where the evaluation is.
  EvaluationStatus status = EvaluationStatus::no_analysis;
  /// Fraction done while running, in [0, 1].
  double progress = 0.0;
  /// The last finished figures, or nullptr (shown, marked stale, while a new run works).
  const EvaluationFigures* figures = nullptr;
  /// Why the last run failed, when it did (CSV errors name file and line).
  std::string_view message;
  /// What is wrong with the label rule as typed (e.g. a bad regex), or empty.
  std::string_view rule_message;
  /// Clips the rule as typed gives a label (−1: not known).
  int labelled_clips = -1;
  /// Distinct labels the rule as typed gives (valid with labelled_clips).
  int label_count = 0;
  /// Analysed clips: those the evaluation uses and the counts are of.
  int clip_count = 0;
  /// Loaded clips (more than clip_count when some are too short to analyse).
  int loaded_clips = 0;
  /// Name of the walking rule the runs use, for the legend (e.g. "highest").
  std::string_view policy;
};

/// What the user asked for in the panel this frame.
struct EvaluationAction {
  /// Run was pressed: start an evaluation with the settings.
  bool run = false;
  /// Cancel was pressed: stop the running evaluation.
  bool cancel = false;
  /// The label rule changed (typed, or filled by the dataset button): relabel the library.
  bool labels_changed = false;
};

/// What the panel says of the label rule as typed, e.g. "170 of 170 analysed clips labelled,
/// 15 styles (4 more clips too short to analyse)".
std::string labelled_text(const EvaluationView& view);

/// The names of the results table's rows, in order.
std::vector<std::string> evaluation_row_names();

/// Each column of the results table as "name: what it is" (the first, the row names, has no
/// name).
std::vector<std::string> evaluation_column_tips();

/// Draws the panel at `rect` (see place_next_panel). Returns what the user asked for.
EvaluationAction draw_evaluation_panel(EvaluationSettings& settings, const EvaluationView& view,
                                       const Rect& rect, bool relayout);

}  // namespace ks::ui
