#pragma once
// Small drawing pieces every panel shares: the colour of error text, the tooltip shown over the
// item drawn last, wrapped coloured text and the placement of a dialog in the middle of the screen.

#include <string_view>

#include <imgui.h>

namespace ks::ui {

/// Colour of text that reports an error or a problem the user should fix.
extern const ImVec4 kErrorColour;

/// Shows `text` as a wrapped tooltip while the item drawn last is hovered (even when disabled).
void hover_tip(const char* text);

/// Draws `text` in `colour`, wrapped at the right edge of the window.
void wrapped_text(const ImVec4& colour, std::string_view text);

/// Centres the next window on the screen's work area when it appears.
void centre_next_window();

}  // namespace ks::ui
