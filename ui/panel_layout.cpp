#include "ui/panel_layout.h"

#include <algorithm>

namespace ks::ui {

PanelLayout default_layout(float width, float height, float ui_scale) {
  // The panels keep a readable size, but never take more than a share of a small window.
  const float library_width = std::min(340.0f * ui_scale, 0.4f * width);
  const float playback_height = std::min(92.0f * ui_scale, 0.4f * height);
  // The left column holds the library above the analysis; the analysis needs about a dozen
  // lines, the library gets the rest (and at least half).
  const float column_height = height - playback_height;
  const float analysis_height = std::min(330.0f * ui_scale, 0.5f * column_height);
  PanelLayout layout;
  layout.library = {0.0f, 0.0f, library_width, column_height - analysis_height};
  layout.analysis = {0.0f, column_height - analysis_height, library_width, analysis_height};
  layout.playback = {0.0f, height - playback_height, width, playback_height};
  layout.viewport = {library_width, 0.0f, width - library_width, height - playback_height};
  return layout;
}

}  // namespace ks::ui
