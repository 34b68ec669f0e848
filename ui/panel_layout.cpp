#include "ui/panel_layout.h"

#include <algorithm>

namespace ks::ui {

PanelLayout default_layout(float width, float height, float ui_scale) {
  // The panels keep a readable size, but never take more than a share of a small window.
  const float library_width = std::min(340.0f * ui_scale, 0.4f * width);
  const float playback_height = std::min(92.0f * ui_scale, 0.4f * height);
  PanelLayout layout;
  layout.library = {0.0f, 0.0f, library_width, height - playback_height};
  layout.playback = {0.0f, height - playback_height, width, playback_height};
  layout.viewport = {library_width, 0.0f, width - library_width, height - playback_height};
  return layout;
}

}  // namespace ks::ui
