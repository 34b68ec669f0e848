#include "ui/timeline_zoom.h"

#include <algorithm>

namespace ks::ui {

namespace {

TimelineZoom clamped(TimelineZoom z, float width) {
  z.zoom = std::clamp(z.zoom, 1.0f, kMaxTimelineZoom);
  z.scroll = std::clamp(z.scroll, 0.0f, std::max(width, 0.0f) * (z.zoom - 1.0f));
  return z;
}

}  // namespace

TimelineZoom zoom_about(TimelineZoom z, float factor, float mouse, float width) {
  const TimelineZoom before = clamped(z, width);
  TimelineZoom after = before;
  after.zoom = std::clamp(before.zoom * factor, 1.0f, kMaxTimelineZoom);
  // The strip point under the mouse, scaled with the strip, stays under the mouse.
  const float point = before.scroll + mouse;
  after.scroll = point * (after.zoom / before.zoom) - mouse;
  return clamped(after, width);
}

TimelineZoom scroll_by(TimelineZoom z, float pixels, float width) {
  z.scroll += pixels;
  return clamped(z, width);
}

}  // namespace ks::ui
