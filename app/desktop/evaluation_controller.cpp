#include "app/desktop/evaluation_controller.h"

#include <set>

#include "app/desktop/clip_library.h"
#include "app/desktop/file_paths.h"

namespace ks::desktop {
namespace {

ui::EvaluationStatus status_of(EvaluationJobState state) {
  switch (state) {
    case EvaluationJobState::idle:
      return ui::EvaluationStatus::idle;
    case EvaluationJobState::running:
      return ui::EvaluationStatus::running;
    case EvaluationJobState::finished:
      return ui::EvaluationStatus::finished;
    case EvaluationJobState::failed:
      return ui::EvaluationStatus::failed;
    case EvaluationJobState::cancelled:
      return ui::EvaluationStatus::cancelled;
  }
  return ui::EvaluationStatus::idle;
}

}  // namespace

void EvaluationController::refresh(const ClipLibrary& library) {
  if (labelled_for_clips_ != library.clips().size()) relabel(library);
}

void EvaluationController::set_settings(ui::EvaluationSettings settings) {
  settings_ = std::move(settings);
  labelled_for_clips_ = static_cast<size_t>(-1);  // the next refresh labels anew
}

void EvaluationController::relabel(const ClipLibrary& library) {
  labelled_for_clips_ = library.clips().size();
  clip_labels_.clear();
  label_of_file_.clear();
  rule_message_.clear();
  labelled_ = false;
  ++label_generation_;
  const std::string& rule = settings_.label_rule;
  if (rule.empty() || rule == "regex:") return;  // nothing typed yet
  Result<std::vector<std::string>> names = clip_label_names(rule, library.paths());
  if (!names) {
    rule_message_ = names.error().message;
    return;
  }
  clip_labels_ = std::move(names).value();
  for (size_t k = 0; k < clip_labels_.size() && k < library.paths().size(); ++k) {
    label_of_file_.emplace(same_file_key(library.paths()[k]), clip_labels_[k]);
  }
  labelled_ = true;
}

void EvaluationController::start(std::shared_ptr<const CachedAnalysis> analysis,
                                 const ClipLibrary& library, const GraphParams& params) {
  message_.clear();
  Result<EvaluationRequest> request =
      make_evaluation_request(std::move(analysis), library.clips(), library.paths());
  if (!request) {
    message_ = request.error().message;
    return;
  }
  request->label_rule = settings_.label_rule;
  request->distances_path = settings_.distances_path;
  request->params = params;
  request->runs = settings_.runs;
  request->transitions = settings_.transitions;
  job_.start(std::move(request).value());
}

// The evaluation labels the analysed clips (mirrored copies with their file's label): counted
// once per analysis and rule, as finding a file's label resolves its path.
void EvaluationController::count_labels(const CachedAnalysis& analysis) {
  if (counted_for_ == &analysis && counted_key_ == analysis.key &&
      counted_size_ == analysis.clips.size() && counted_generation_ == label_generation_) {
    return;
  }
  counted_for_ = &analysis;
  counted_key_ = analysis.key;
  counted_size_ = analysis.clips.size();
  counted_generation_ = label_generation_;
  std::set<std::string> distinct;
  counted_labelled_ = 0;
  for (const LibraryClip& clip : analysis.clips) {
    const auto it = label_of_file_.find(same_file_key(clip.path));
    if (it == label_of_file_.end() || it->second.empty()) continue;
    ++counted_labelled_;
    distinct.insert(it->second);
  }
  counted_styles_ = static_cast<int>(distinct.size());
}

std::vector<std::string> EvaluationController::labels_in_analysis_order(
    const CachedAnalysis& analysis) const {
  std::vector<std::string> labels;
  if (!labelled_) return labels;
  for (const LibraryClip& clip : analysis.clips) {
    const auto it = label_of_file_.find(same_file_key(clip.path));
    labels.push_back(it == label_of_file_.end() ? std::string() : it->second);
  }
  return labels;
}

ui::EvaluationView EvaluationController::view(const CachedAnalysis* analysis, int loaded_clips) {
  job_.poll();
  ui::EvaluationView view;
  if (analysis != nullptr) {
    view.status = status_of(job_.state());
    view.progress = job_.progress();
    view.figures = job_.result();
    view.message = job_.message();
    if (!message_.empty()) {
      view.status = ui::EvaluationStatus::failed;
      view.message = message_;
    }
  }
  view.rule_message = rule_message_;
  view.loaded_clips = loaded_clips;
  if (analysis != nullptr) {
    count_labels(*analysis);
    view.clip_count = static_cast<int>(analysis->clips.size());
    view.labelled_clips = labelled_ ? counted_labelled_ : -1;
    view.label_count = counted_styles_;
  }
  view.policy = policy_name(PolicyKind::highest);
  return view;
}

}  // namespace ks::desktop
