#include "ui/panel_layout.h"

#include <algorithm>

namespace ks::ui {

PanelLayout default_layout(float width, float height, float ui_scale, float top) {
  width = std::max(width, 0.0f);
  height = std::max(height, 0.0f);
  // The menu bar never takes more than a tenth of a tiny window.
  top = std::clamp(top, 0.0f, 0.1f * height);
  // The panels keep a readable size, but never take more than a share of a small window, so
  // the dancer keeps at least half of it either way.
  const float library_width = std::min(330.0f * ui_scale, 0.25f * width);
  const float graph_width = std::min(330.0f * ui_scale, 0.25f * width);
  const float timeline_height = std::min(220.0f * ui_scale, 0.4f * height);
  // The left column holds the library above the analysis; the analysis needs about a dozen
  // lines, the library gets the rest (at least 45 %).
  const float column_height = height - top - timeline_height;
  const float analysis_height = std::min(330.0f * ui_scale, 0.55f * column_height);
  PanelLayout layout;
  layout.library = {0.0f, top, library_width, column_height - analysis_height};
  layout.analysis = {0.0f, top + column_height - analysis_height, library_width, analysis_height};
  layout.graph = {width - graph_width, top, graph_width, column_height};
  layout.timeline = {0.0f, top + column_height, width, timeline_height};
  layout.viewport = {library_width, top, width - library_width - graph_width, column_height};
  return layout;
}

}  // namespace ks::ui
