// Tests of ui/timeline_zoom: zooming about the mouse and scrolling, with the values worked out by
// hand for a 400-pixel strip.

#include "ui/timeline_zoom.h"

#include <doctest/doctest.h>

TEST_CASE("zooming the timeline keeps the dance moment under the mouse") {
  // At zoom 1 the mouse 100 px in is a quarter of the way; at zoom 2 that quarter is 200 px into
  // the 800-pixel strip, so 100 px scroll keep it under the mouse.
  ks::ui::TimelineZoom z = ks::ui::zoom_about({}, 2.0f, 100.0f, 400.0f);
  CHECK(z.zoom == 2.0f);
  CHECK(z.scroll == doctest::Approx(100.0f));
  // Zoom 4 about the panel's middle: the point 100 + 200 = 300 px in becomes 600, minus 200.
  z = ks::ui::zoom_about(z, 2.0f, 200.0f, 400.0f);
  CHECK(z.zoom == 4.0f);
  CHECK(z.scroll == doctest::Approx(400.0f));
  // Back to 1: the whole dance again, nothing to scroll.
  z = ks::ui::zoom_about(z, 0.25f, 200.0f, 400.0f);
  CHECK(z.zoom == 1.0f);
  CHECK(z.scroll == 0.0f);
}

TEST_CASE("timeline zoom and scroll stay within their ranges") {
  ks::ui::TimelineZoom z = ks::ui::zoom_about({}, 1000.0f, 0.0f, 400.0f);
  CHECK(z.zoom == ks::ui::kMaxTimelineZoom);
  CHECK(z.scroll == 0.0f);
  z = ks::ui::zoom_about({}, 0.5f, 300.0f, 400.0f);  // below 1: stays 1
  CHECK(z.zoom == 1.0f);
  // At zoom 2 a 400-pixel panel scrolls over at most 400 px.
  z = ks::ui::zoom_about({}, 2.0f, 0.0f, 400.0f);
  CHECK(ks::ui::scroll_by(z, 1000.0f, 400.0f).scroll == 400.0f);
  CHECK(ks::ui::scroll_by(z, -50.0f, 400.0f).scroll == 0.0f);
  CHECK(ks::ui::scroll_by(z, 150.0f, 400.0f).scroll == 150.0f);
}
