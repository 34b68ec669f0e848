#pragma once
// Putting a panel at its default place: at first use (ImGui's ini keeps the user's own
// arrangement after that) and again whenever the window is resized.

#include "ui/panel_layout.h"

namespace ks::ui {

/// Sets the next ImGui window's position and size to `rect`: always when `relayout` is true
/// (the window changed size), otherwise only if ImGui's ini has no place for it yet.
void place_next_panel(const Rect& rect, bool relayout);

}  // namespace ks::ui
