#pragma once
// Labels and the evaluation in the desktop program, without any drawing: the label of every
// loaded clip under the rule typed in the evaluation panel (for the library's label column and
// the panel's counts), the background evaluation with the graph panel's thresholds and
// weights, and what the panel shows of both.

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "app/desktop/evaluation_job.h"
#include "ui/evaluation_panel.h"
#include "ui/panel_settings.h"

namespace ks::desktop {

class ClipLibrary;

/// The clips' labels and the paper's evaluation of the analysed library.
class EvaluationController {
 public:
  /// Labels the clips again when the library's clip count changed since they were labelled.
  void refresh(const ClipLibrary& library);
  /// Labels every clip of `library` under the rule as typed; a rule that does not parse (a bad
  /// regex, an unreadable CSV) says why in the panel.
  void relabel(const ClipLibrary& library);
  /// Evaluates `analysis` of `library` with `params` (seed 1 and the highest-P walk, as
  /// `kinesphere-cli eval` does by default, so the figures can be compared). A request that
  /// cannot be made shows its reason in the panel.
  void start(std::shared_ptr<const CachedAnalysis> analysis, const ClipLibrary& library,
             const GraphParams& params);
  /// Stops the running evaluation, if any.
  void cancel() { job_.cancel(); }

  /// What the panel shows this frame (polls the job); `analysed` tells whether an analysed
  /// library exists, `clip_count` how many clips the library has.
  ui::EvaluationView view(bool analysed, int clip_count);

  /// The panel's settings.
  ui::EvaluationSettings& settings() { return settings_; }
  /// The label of every loaded clip in library order ("" for none); empty without a rule.
  std::span<const std::string> clip_labels() const { return clip_labels_; }
  /// The background job.
  EvaluationJob& job() { return job_; }

 private:
  EvaluationJob job_;
  ui::EvaluationSettings settings_;
  std::string message_;                   // why the last request could not be made
  std::string rule_message_;              // what is wrong with the label rule as typed
  std::vector<std::string> clip_labels_;  // library order; empty without a rule
  size_t labelled_for_clips_ = 0;         // the clip count clip_labels_ was made for
  int labelled_clips_ = -1;
  int label_count_ = 0;
};

}  // namespace ks::desktop
