// The default layout tiles the window: library and analysis on the left, the graph on the
// right, the timeline at the bottom, viewport in the rest, with nothing overlapping and nothing
// left over.

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <utility>

#include "ui/panel_layout.h"

using ks::ui::default_layout;
using ks::ui::PanelLayout;

namespace {

float area(const ks::ui::Rect& r) {
  return r.width * r.height;
}

}  // namespace

TEST_CASE("the panels and the viewport tile the window") {
  const std::array<std::pair<float, float>, 4> sizes{
      {{1280.0f, 720.0f}, {640.0f, 400.0f}, {3840.0f, 2160.0f}, {200.0f, 150.0f}}};
  for (const float scale : std::array{1.0f, 2.0f}) {
    for (const auto& [w, h] : sizes) {
      CAPTURE(scale);
      CAPTURE(w);
      const PanelLayout l = default_layout(w, h, scale);
      CHECK(area(l.library) + area(l.analysis) + area(l.graph) + area(l.timeline) +
                area(l.viewport) ==
            doctest::Approx(w * h));
      CHECK(l.viewport.x == doctest::Approx(l.library.x + l.library.width));
      CHECK(l.analysis.x == l.library.x);
      CHECK(l.analysis.width == l.library.width);
      CHECK(l.analysis.y == doctest::Approx(l.library.y + l.library.height));
      CHECK(l.timeline.y == doctest::Approx(l.analysis.y + l.analysis.height));
      CHECK(l.library.height >= 0.8f * l.analysis.height);
      CHECK(l.timeline.y == doctest::Approx(l.viewport.y + l.viewport.height));
      CHECK(l.timeline.y + l.timeline.height == doctest::Approx(h));
      CHECK(l.timeline.x == 0.0f);
      CHECK(l.timeline.width == doctest::Approx(w));
      CHECK(l.graph.x == doctest::Approx(l.viewport.x + l.viewport.width));
      CHECK(l.graph.x + l.graph.width == doctest::Approx(w));
      CHECK(l.graph.y == 0.0f);
      CHECK(l.graph.height == doctest::Approx(l.viewport.height));
      // A small window still leaves at least half of itself to the dancer.
      CHECK(l.viewport.width >= 0.5f * w - 0.5f);
      CHECK(l.viewport.height >= 0.6f * h - 0.5f);
    }
  }
}

TEST_CASE("panels keep their size on a big window and grow with the UI scale") {
  const PanelLayout normal = default_layout(3840.0f, 2160.0f, 1.0f);
  const PanelLayout hidpi = default_layout(3840.0f, 2160.0f, 2.0f);
  CHECK(hidpi.library.width == doctest::Approx(2.0f * normal.library.width));
  CHECK(hidpi.timeline.height == doctest::Approx(2.0f * normal.timeline.height));
  CHECK(hidpi.graph.width == doctest::Approx(2.0f * normal.graph.width));
  CHECK(normal.library.width < 0.2f * 3840.0f);
}

TEST_CASE("the panels have room for their lines on a normal window") {
  const PanelLayout l = default_layout(1280.0f, 720.0f, 1.0f);
  CHECK(l.analysis.height >= 250.0f);
  CHECK(l.library.height >= 200.0f);
  CHECK(l.graph.height >= 450.0f);     // sliders, rule and counts
  CHECK(l.timeline.height >= 200.0f);  // controls, strip and a few alternatives
  CHECK(l.graph.width >= 300.0f);
}

TEST_CASE("a tiny or empty window gives no panel a negative size") {
  for (const auto& [w, h] :
       std::array<std::pair<float, float>, 3>{{{1.0f, 1.0f}, {0.0f, 0.0f}, {200.0f, 150.0f}}}) {
    const PanelLayout l = default_layout(w, h, 2.0f);
    for (const ks::ui::Rect& r : {l.library, l.analysis, l.graph, l.timeline, l.viewport}) {
      CHECK(r.width >= 0.0f);
      CHECK(r.height >= 0.0f);
    }
  }
}

TEST_CASE("a menu bar along the top: the panels start below it, the timeline stays at the bottom") {
  for (const auto& [w, h] : std::array<std::pair<float, float>, 3>{
           {{1280.0f, 720.0f}, {1600.0f, 900.0f}, {200.0f, 150.0f}}}) {
    CAPTURE(w);
    const float top = 21.0f;
    const PanelLayout plain = default_layout(w, h, 1.0f);
    const PanelLayout l = default_layout(w, h, 1.0f, top);
    const float menu = std::min(top, 0.1f * h);  // never more than a tenth of a tiny window
    CHECK(l.library.y == doctest::Approx(menu));
    CHECK(l.graph.y == doctest::Approx(menu));
    CHECK(l.viewport.y == doctest::Approx(menu));
    CHECK(area(l.library) + area(l.analysis) + area(l.graph) + area(l.timeline) +
              area(l.viewport) ==
          doctest::Approx(w * (h - menu)));
    CHECK(l.analysis.y == doctest::Approx(l.library.y + l.library.height));
    CHECK(l.timeline.y == doctest::Approx(l.viewport.y + l.viewport.height));
    CHECK(l.timeline.y == doctest::Approx(plain.timeline.y));
    CHECK(l.timeline.height == doctest::Approx(plain.timeline.height));
    CHECK(l.viewport.height == doctest::Approx(plain.viewport.height - menu));
    CHECK(l.graph.height == doctest::Approx(l.viewport.height));
  }
  // A negative offset is no offset.
  CHECK(default_layout(1280.0f, 720.0f, 1.0f, -5.0f).library.y == 0.0f);
}
