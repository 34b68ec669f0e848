// End to end with real X input (part of desktop_input_test): the similarity map window of
// issue 14, point 13, checked on the real laid-out window at the default (1280 × 720) and the
// minimum supported (1000 × 600) size. A real click on its fold arrow opens it; once the map is
// computed, the rectangles the program reports (ui/item_probe, as laid out before any
// clipping) show the legend and the caption inside the window and the window inside the
// screen, and no radio button, nor the legend or caption, under the Graph panel.

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "core/io/project_file.h"
#include "tests/app/x_session.h"
#include "tests/test_support.h"

namespace {

namespace fs = std::filesystem;
using ks::test::XSession;
using nlohmann::json;

const fs::path kHeatmapCache = fs::path(KS_APP_TEST_DIR) / "input_cache";

// A noted rectangle: left, top, right, bottom.
struct Box {
  float left = 0.0f, top = 0.0f, right = 0.0f, bottom = 0.0f;
};

Box box_of(const json& state, const std::string& item) {
  const json& r = state["items"][item];
  REQUIRE_MESSAGE(r.size() == 4, item << " has no rectangle: " << r.dump());
  const float x = r[0].get<float>(), y = r[1].get<float>();
  const float w = r[2].get<float>(), h = r[3].get<float>();
  return {x - 0.5f * w, y - 0.5f * h, x + 0.5f * w, y + 0.5f * h};
}

// Whether `inner` lies within `outer` (a pixel of rounding allowed).
bool inside(const Box& inner, const Box& outer) {
  return inner.left >= outer.left - 1.0f && inner.top >= outer.top - 1.0f &&
         inner.right <= outer.right + 1.0f && inner.bottom <= outer.bottom + 1.0f;
}

// Whether the two rectangles share any pixel.
bool overlap(const Box& a, const Box& b) {
  return a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
}

void check_similarity_map_window(int width, int height) {
  KS_REQUIRE_CMU();
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const fs::path folder = ks::test::cmu_project_folder("input_heatmap_" + size);
  XSession s(KS_DESKTOP_APP,
             {{(folder / "p.json").string(), "--window", size}, folder, kHeatmapCache});
  REQUIRE_MESSAGE(s.ok(), s.failure());
  REQUIRE(s.wait_for(
      "the graphs", [](const json& j) { return j.value("graphs", false); }, 25.0));
  REQUIRE(s.click("heatmap.fold"));  // it starts folded to its title bar
  REQUIRE(s.wait_for("the map of the two clips, with its caption", [](const json& j) {
    return j["items"].contains("heatmap.caption") && j["items"].contains("window.Graph");
  }));
  const json state = s.state();
  const Box screen{0.0f, 0.0f, static_cast<float>(width), static_cast<float>(height)};
  const Box window = box_of(state, "window.Similarity map");
  const Box graph = box_of(state, "window.Graph");
  CHECK(inside(window, screen));
  INFO("the rectangles: " << state["items"].dump());
  for (const std::string part : {"heatmap.legend", "heatmap.caption"}) {
    CAPTURE(part);
    const Box b = box_of(state, part);
    CHECK(inside(b, window));  // not clipped at the window's edges
    CHECK_FALSE(overlap(b, graph));
  }
  for (const std::string radio : {"heatmap.Pose", "heatmap.Style", "heatmap.Both"}) {
    CAPTURE(radio);
    const Box b = box_of(state, radio);
    CHECK(inside(b, window));
    CHECK_FALSE(overlap(b, graph));  // not hidden under the Graph panel
  }
}

}  // namespace

TEST_CASE("similarity-map at 1280x720: legend and caption whole, no radio under the Graph panel") {
  check_similarity_map_window(1280, 720);
}

TEST_CASE("similarity-map at 1000x600: legend and caption whole, no radio under the Graph panel") {
  check_similarity_map_window(1000, 600);
}
