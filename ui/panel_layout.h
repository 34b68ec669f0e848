#pragma once
// Where the panels go by default: the library and below it the analysis down the left, the graph
// (thresholds, weights and live counts) down the right, the timeline (playback, the dance's
// segments and the alternatives at a cut) along the bottom, and the 3D viewport in the rest.
// A strip along the top is left to the main menu bar. Plain arithmetic, so tests can find the viewport and the timeline in a screenshot.

namespace ks::ui {

/// An axis-aligned rectangle in window coordinates (origin top left, y down).
struct Rect {
  /// Left edge.
  float x = 0.0f;
  /// Top edge.
  float y = 0.0f;
  /// Width.
  float width = 0.0f;
  /// Height.
  float height = 0.0f;

  /// True when the point lies inside the rectangle.
  bool contains(float px, float py) const {
    return px >= x && px < x + width && py >= y && py < y + height;
  }
};

/// The default place of every part of the window.
struct PanelLayout {
  /// The clip library, at the top of the left side.
  Rect library;
  /// The analysis, on the left side below the library.
  Rect analysis;
  /// The graph panel, down the right side above the timeline.
  Rect graph;
  /// The timeline with the playback controls, along the bottom.
  Rect timeline;
  /// The 3D view: what the panels leave free.
  Rect viewport;
};

/// The default layout for a window of this size (in window coordinates) at this UI scale
/// (1 on a standard screen, 2 on a hi-DPI one). The top `top` pixels are left to the main menu
/// bar: the panels and the viewport start below it, the timeline stays at the bottom.
PanelLayout default_layout(float width, float height, float ui_scale, float top = 0.0f);

}  // namespace ks::ui
