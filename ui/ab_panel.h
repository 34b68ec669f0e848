#pragma once
// The blind A/B study's panel: which pair is shown, the three answers (left, right, can't tell;
// keys 1, 2 and 0 too), where the answers go, and the preference shares so far with their 95 %
// Wilson intervals. It never says which dance is which.

#include <string>

#include "core/eval/ab_study.h"
#include "ui/panel_layout.h"

namespace ks::ui {

/// What the panel shows.
struct AbPanelView {
  /// The pair shown (from 1).
  int pair = 1;
  /// The results file.
  std::string path;
  /// The answers so far, summarised.
  AbSummary summary;
  /// True while the pair's dances are not ready (the answers are off).
  bool waiting = false;
  /// Why an answer was not written or the pair not composed, or empty.
  std::string message;
};

/// What the viewer answered this frame.
struct AbPanelRequest {
  /// True when an answer was given.
  bool answered = false;
  /// The answer (when answered).
  AbChoice choice = AbChoice::cannot_tell;
};

/// Draws the panel as the window "A/B study" at `rect`.
AbPanelRequest draw_ab_panel(const AbPanelView& view, const Rect& rect, bool relayout);

/// "27 of 40 (67.5 %, 95 % CI 52.0–79.9 %)": a share as the panel prints it.
std::string share_text(const WilsonShare& share);

}  // namespace ks::ui
