#pragma once
// Keeping the panels in a sane arrangement (issue 14, point 12): a saved arrangement (ImGui's
// ini) that no longer fits the window is placed anew, and the panels are opaque, so one dragged
// over another hides it rather than mixing with it.
//
// The smallest supported window is kMinWindowWidth × kMinWindowHeight: there, the default layout
// keeps the Graph panel's Generate button and the timeline's playback controls on screen without
// scrolling.

#include <span>
#include <vector>

#include "ui/panel_layout.h"

struct ImGuiStyle;

namespace ks::ui {

/// The smallest window width the layout is made for.
inline constexpr float kMinWindowWidth = 1000.0f;
/// The smallest window height the layout is made for.
inline constexpr float kMinWindowHeight = 600.0f;

/// Whether panels where a saved arrangement put them suit a window of `width` × `height`: every
/// panel inside the window (to within a few pixels), and together they reach to within 10 % of
/// its right and bottom edges (a layout saved in a smaller window leaves the rest empty). No
/// panel at all fits.
bool saved_layout_fits(std::span<const Rect> panels, float width, float height);

/// Where ImGui has the windows of these names this frame (those it has not created are left
/// out). Call after the panels were drawn.
std::vector<Rect> panel_rects(std::span<const char* const> names);

/// Makes window, child and popup backgrounds fully opaque in `style`.
void make_panels_opaque(ImGuiStyle& style);

}  // namespace ks::ui
