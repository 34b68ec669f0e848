#pragma once
// Labels and the evaluation in the desktop program, without any drawing: the label of every
// loaded clip under the rule typed in the evaluation panel (for the library's label column and
// the panel's counts), the background evaluation with the graph panel's thresholds and
// weights, and what the panel shows of both.

#include <cstddef>
#include <map>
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

  /// What the panel shows this frame (polls the job). `analysis` is the library's analysis, or
  /// nullptr before there is one; the labelled clips are counted over its clips (those the
  /// evaluation uses: clips too short to analyse are not among them), of `loaded_clips`.
  ui::EvaluationView view(const CachedAnalysis* analysis, int loaded_clips);

  /// The panel's settings.
  ui::EvaluationSettings& settings() { return settings_; }
  /// The panel's settings.
  const ui::EvaluationSettings& settings() const { return settings_; }
  /// Replaces the settings (an opened or a new project); the clips are labelled again.
  void set_settings(ui::EvaluationSettings settings);
  /// The label of every loaded clip in library order ("" for none); empty without a rule.
  std::span<const std::string> clip_labels() const { return clip_labels_; }
  /// The label of every clip of `analysis` in its order ("" for none); empty without a rule.
  std::vector<std::string> labels_in_analysis_order(const CachedAnalysis& analysis) const;
  /// The background job.
  EvaluationJob& job() { return job_; }

 private:
  void count_labels(const CachedAnalysis& analysis);

  EvaluationJob job_;
  ui::EvaluationSettings settings_;
  std::string message_;                               // why the last request could not be made
  std::string rule_message_;                          // what is wrong with the label rule as typed
  std::vector<std::string> clip_labels_;              // library order; empty without a rule
  std::map<std::string, std::string> label_of_file_;  // by same_file_key of the path
  size_t labelled_for_clips_ = 0;                     // the clip count clip_labels_ was made for
  bool labelled_ = false;                             // a rule parsed
  int label_generation_ = 0;                          // counts the relabels
  // The labelled analysed clips and their styles, of counted_for_ at counted_generation_.
  const CachedAnalysis* counted_for_ = nullptr;
  uint64_t counted_key_ = 0;
  size_t counted_size_ = 0;
  int counted_generation_ = -1;
  int counted_labelled_ = 0;
  int counted_styles_ = 0;
};

}  // namespace ks::desktop
