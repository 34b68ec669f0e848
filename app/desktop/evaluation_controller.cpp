#include "app/desktop/evaluation_controller.h"

#include <set>

#include "app/desktop/clip_library.h"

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

void EvaluationController::relabel(const ClipLibrary& library) {
  labelled_for_clips_ = library.clips().size();
  clip_labels_.clear();
  rule_message_.clear();
  labelled_clips_ = -1;
  label_count_ = 0;
  const std::string& rule = settings_.label_rule;
  if (rule.empty() || rule == "regex:") return;  // nothing typed yet
  Result<std::vector<std::string>> names = clip_label_names(rule, library.paths());
  if (!names) {
    rule_message_ = names.error().message;
    return;
  }
  clip_labels_ = std::move(names).value();
  std::set<std::string> distinct;
  labelled_clips_ = 0;
  for (const std::string& name : clip_labels_) {
    if (name.empty()) continue;
    ++labelled_clips_;
    distinct.insert(name);
  }
  label_count_ = static_cast<int>(distinct.size());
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

ui::EvaluationView EvaluationController::view(bool analysed, int clip_count) {
  job_.poll();
  ui::EvaluationView view;
  if (analysed) {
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
  view.labelled_clips = labelled_clips_;
  view.label_count = label_count_;
  view.clip_count = clip_count;
  view.policy = policy_name(PolicyKind::highest);
  return view;
}

}  // namespace ks::desktop
