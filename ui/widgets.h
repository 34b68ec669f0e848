#pragma once
// Small drawing pieces every panel shares: the colour of error text and the tooltip shown over
// the item drawn last.

#include <imgui.h>

namespace ks::ui {

/// Colour of text that reports an error or a problem the user should fix.
extern const ImVec4 kErrorColour;

/// Shows `text` as a wrapped tooltip while the item drawn last is hovered (even when disabled).
void hover_tip(const char* text);

}  // namespace ks::ui
