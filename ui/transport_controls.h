#pragma once
// The playback controls (first frame, step, play/pause, step, last frame, loop, speed) drawn on
// one line inside whichever panel hosts them (the timeline).

#include <string_view>

#include "ui/transport.h"

namespace ks::ui {

/// Draws the playback controls for `transport` on the current line, followed by `title` and the
/// time of the playhead.
void draw_transport_controls(Transport& transport, std::string_view title);

}  // namespace ks::ui
