// The dance composed in the background: after a slider move (from the playhead on), for
// "regenerate from here" and for Generate, so the window never waits for the composer; and the
// blend of a single cut set on the timeline.

#include <algorithm>
#include <cstdio>

#include "app/desktop/dance_controller.h"

namespace ks::desktop {

namespace {

constexpr size_t kSliderStepsKept = 201;  // as many as the undo history holds

const char* const kComposeHint = " (try lower Posture or Style thresholds in the Graph panel)";

}  // namespace

void DanceController::sliders_moved() {
  const GraphParams before = built_params_;
  rebuild_graphs();
  if (keep_dance_ || !showing_dance_ || composer_->composition().empty()) return;
  if (!composer_->generate_problem().empty()) return;  // the panel says why; the dance stays
  if (!drag_before_) drag_before_ = before;
  start_recompose(true, true);
}

void DanceController::start_recompose(bool from_playhead, bool slider) {
  const std::optional<double> seconds =
      plan_settings_ && !from_playhead ? plan_settings_->dance.seconds : std::optional<double>();
  Result<RecomposeRequest> request = composer_->recompose_request(
      from_playhead ? viewport_.frame() : -1, policy_options(), settings_.transitions, seconds);
  if (!request) {
    recompose_.cancel();
    dance_message_ = "Could not compose a dance: " + request.error().message + kComposeHint;
    return;
  }
  recompose_settings_ = settings_;
  recompose_slider_ = slider;
  recompose_seconds_ = seconds;
  if (!slider) slider_step_open_ = false;
  recompose_taken_ = false;
  recompose_.start([r = std::move(request).value()](
                       StageProgress&, const CancelFlag& cancel) -> RunOutcome<RecomposedDance> {
    Result<RecomposedDance> made = recompose(r, cancel);
    if (cancel.requested()) return std::nullopt;  // superseded: whatever it made is not taken
    return made;
  });
}

bool DanceController::poll_recompose() {
  recompose_.poll();
  const RunState state = recompose_.state();
  const bool ended = !recompose_taken_ && state != RunState::running && state != RunState::idle;
  if (ended) recompose_taken_ = true;
  if (ended && state == RunState::failed) {
    dance_message_ = "Could not compose a dance: " + recompose_.message() + kComposeHint;
  } else if (ended && state == RunState::finished) {
    RecomposedDance made = std::move(*recompose_.result());
    const bool anew = made.anew;
    last_recompose_ms_ = made.ms;
    const bool replace = recompose_slider_ && slider_step_open_;
    if (Status s = composer_->adopt(std::move(made), replace); !s) {
      dance_message_ = s.error().message;
    } else {
      dance_message_.clear();
      recipes_.remember(composer_->composition(), recompose_settings_);
      if (recompose_slider_) {
        if (!replace || slider_steps_.empty()) {
          slider_steps_.push_back({{}, drag_before_.value_or(recompose_settings_.params), {}});
        }
        slider_steps_.back().made = composer_->composition();
        slider_steps_.back().after = recompose_settings_.params;
        if (slider_steps_.size() > kSliderStepsKept) slider_steps_.erase(slider_steps_.begin());
        slider_step_open_ = true;
      }
      if (anew) {
        showing_dance_ = true;
        shown_dance_version_ = -1;  // a new dance starts from its beginning, framed anew
        if (recompose_seconds_) {   // as many cuts as it took: regenerating keeps that many
          settings_.transitions =
              std::clamp(static_cast<int>(composer_->composition().transitions.size()), 1, 200);
        }
      }
    }
  }
  // A drag's step closes once the slider is let go and its last run is taken.
  if (!dragging_ && !recomposing()) {
    slider_step_open_ = false;
    drag_before_.reset();
  }
  return ended;
}

bool DanceController::wait_for_recompose(double seconds) {
  recompose_.wait(seconds);
  poll_recompose();
  sync_dance();
  return !recomposing();
}

Status DanceController::set_cut_blend(int cut, int window) {
  BlendOptions blend = blend_;
  const auto same = [cut](const CutBlend& c) { return c.cut == cut; };
  blend.cuts.erase(std::remove_if(blend.cuts.begin(), blend.cuts.end(), same), blend.cuts.end());
  if (window != blend.window) blend.cuts.push_back({cut, window});
  std::sort(blend.cuts.begin(), blend.cuts.end(),
            [](const CutBlend& a, const CutBlend& b) { return a.cut < b.cut; });
  if (Status valid = validate_blend_options(blend); !valid) return valid;
  if (Status s = composer_->set_blend(blend); !s) return s;
  blend_ = std::move(blend);
  return Ok{};
}

// After an undo from `dance` (or a redo to it) made by a slider change: the sliders go back
// (or forward) with it, and the graphs follow them.
void DanceController::restore_sliders(const Composition& dance, bool undo) {
  const auto step = std::find_if(slider_steps_.rbegin(), slider_steps_.rend(),
                                 [&](const SliderStep& s) { return s.made == dance; });
  if (step == slider_steps_.rend()) return;
  const GraphParams& to = undo ? step->before : step->after;
  if (to == settings_.params) return;
  settings_.params = to;
  rebuild_graphs();
}

}  // namespace ks::desktop
