#pragma once
// The playback panel (play/pause, step, loop, speed, frame slider) and the keyboard shortcuts
// that do the same from anywhere in the window.

#include <string_view>

#include "ui/panel_layout.h"
#include "ui/transport.h"

namespace ks::ui {

/// Draws the playback controls for `transport` at `rect` (see place_next_panel); `clip_name`
/// is shown beside them.
void draw_playback_panel(Transport& transport, std::string_view clip_name, const Rect& rect,
                         bool relayout);

/// Applies the playback keys: Space plays or pauses, Left and Right step one frame, Home and
/// End jump to the first and last frame. Does nothing while the user types into a field.
void apply_playback_shortcuts(Transport& transport);

}  // namespace ks::ui
