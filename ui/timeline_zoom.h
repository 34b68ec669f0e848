#pragma once
// Zooming the timeline strip (issue 14, point 14): at 60 cuts the blocks of a whole dance are
// bare colours, so the strip can be drawn wider than the panel and scrolled. Plain arithmetic on
// a zoom factor and a scroll offset, tested without a window.

namespace ks::ui {

/// How the strip is zoomed: its drawn width is the panel's times `zoom`, shifted left by
/// `scroll` pixels.
struct TimelineZoom {
  /// 1 shows the whole dance; up to kMaxTimelineZoom.
  float zoom = 1.0f;
  /// Pixels of the zoomed strip left of the panel's edge, in [0, width × (zoom − 1)].
  float scroll = 0.0f;
};

/// The largest zoom: a 60-cut dance's 3-second blocks get about half the panel each.
inline constexpr float kMaxTimelineZoom = 32.0f;

/// `z` zoomed by `factor` about the point `mouse` pixels from the panel's left edge (that point
/// of the dance stays under the mouse), for a panel `width` pixels wide; zoom and scroll are
/// clamped to their ranges.
TimelineZoom zoom_about(TimelineZoom z, float factor, float mouse, float width);

/// `z` scrolled by `pixels` (positive: later in the dance), clamped.
TimelineZoom scroll_by(TimelineZoom z, float pixels, float width);

}  // namespace ks::ui
