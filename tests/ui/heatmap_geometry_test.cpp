// The similarity map's arithmetic: the map fits its panel with square cells, the mouse maps to
// the cell and frames under it, candidate markers sit at their frames inside their cell, the
// nearest marker is found within a radius, and the colour scale is ordered and clamped. Last,
// the panel drawn headless turns a click on a marker into a preview request.

#include "ui/heatmap_geometry.h"

#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <imgui.h>

#include "tests/ui/headless_imgui.h"
#include "ui/heatmap_panel.h"

using namespace ks;
using namespace ks::ui;

namespace {

// A heatmap shell with binned axes and candidates, without any values.
PairHeatmap shell(int frames_a, int frames_b, int max_cells) {
  PairHeatmap h;
  h.axis_a = make_heatmap_axis(frames_a, max_cells);
  h.axis_b = make_heatmap_axis(frames_b, max_cells);
  return h;
}

HeatmapCandidate candidate(const PairHeatmap& h, int frame_a, int frame_b) {
  HeatmapCandidate c;
  c.frame_a = frame_a;
  c.frame_b = frame_b;
  c.cell_a = h.axis_a.cell_of_frame(frame_a);
  c.cell_b = h.axis_b.cell_of_frame(frame_b);
  return c;
}

// Clips 1 and 2 (300 and 400 frames in 10 cells a side), every cell at the same figures, and one
// marker: candidate row 42 from frame 150 to frame 200.
PairHeatmap one_marker_heatmap() {
  PairHeatmap h = shell(300, 400, 10);
  h.clip_a = 1;
  h.clip_b = 2;
  h.has_style = true;
  const size_t cells = static_cast<size_t>(h.rows()) * h.cols();
  h.posture.assign(cells, 0.6f);
  h.distance.assign(cells, 1.0f);
  for (auto& s : h.style) s.assign(cells, 0.7f);
  h.similarity.assign(cells, 0.7f);
  HeatmapCandidate c = candidate(h, 150, 200);
  c.row = 42;
  c.posture = 0.95f;
  c.s = {0.9f, 0.8f, 0.7f, 0.6f};
  c.similarity = 0.75f;
  h.candidates = {c};
  return h;
}

}  // namespace

TEST_CASE("an empty grid or panel gives no map, no cell and no marker") {
  CHECK(fit_heatmap(Rect{0, 0, 100, 100}, 0, 10).width == 0.0f);
  CHECK(fit_heatmap(Rect{0, 0, 0, 100}, 10, 10).width == 0.0f);
  const HeatmapGrid empty{Rect{0, 0, 100, 100}, 0, 0};
  CHECK_FALSE(cell_at(empty, {50, 50}).has_value());
  const PairHeatmap h = shell(100, 100, 10);
  CHECK(nearest_candidate(HeatmapGrid{Rect{0, 0, 100, 100}, 10, 10}, h, {5, 5}, 10.0f) == -1);
}

TEST_CASE("the map keeps square cells, is centred across and sits at the top") {
  const Rect wide = fit_heatmap(Rect{10, 20, 400, 200}, 100, 50);  // twice as tall as wide
  CHECK(wide.height == doctest::Approx(200.0f));
  CHECK(wide.width == doctest::Approx(100.0f));
  CHECK(wide.x == doctest::Approx(10.0f + 150.0f));
  CHECK(wide.y == doctest::Approx(20.0f));
  const Rect tall = fit_heatmap(Rect{0, 0, 300, 900}, 256, 256);
  CHECK(tall.width == doctest::Approx(300.0f));
  CHECK(tall.height == doctest::Approx(300.0f));
}

TEST_CASE("every cell's centre maps back to the cell, outside the map to nothing") {
  const HeatmapGrid grid{Rect{50, 30, 300, 200}, 20, 30};  // 10 px cells
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.cols; ++c) {
      const Rect cr = cell_rect(grid, {r, c});
      CHECK(cr.width == doctest::Approx(10.0f));
      const auto hit = cell_at(grid, {cr.x + 0.5f * cr.width, cr.y + 0.5f * cr.height});
      REQUIRE(hit.has_value());
      CHECK(hit->row == r);
      CHECK(hit->col == c);
    }
  }
  CHECK(cell_at(grid, {49.9f, 100}) == std::nullopt);
  CHECK(cell_at(grid, {350.0f, 100}) == std::nullopt);  // right edge is outside
  CHECK(cell_at(grid, {100, 230.0f}) == std::nullopt);
  const auto corner = cell_at(grid, {349.99f, 229.99f});
  REQUIRE(corner.has_value());
  CHECK(corner->row == 19);
  CHECK(corner->col == 29);
}

TEST_CASE("a cell stands for the frames of its bin, and shows its middle pair") {
  // 2000 frames: 1966 anchors, stride 8 into 246 cells; 100 frames: 66 anchors, stride 1.
  const PairHeatmap h = shell(2000, 100, 256);
  REQUIRE(h.axis_a.stride == 8);
  REQUIRE(h.axis_a.cells == 246);
  REQUIRE(h.axis_b.stride == 1);
  const CellFrames f = cell_frames(h, {3, 5});
  CHECK(f.a_first == 17 + 24);
  CHECK(f.a_last == 17 + 31);
  CHECK(f.a_sample == (f.a_first + f.a_last) / 2);
  CHECK(f.b_first == 22);
  CHECK(f.b_last == 22);
  CHECK(f.b_sample == 22);
  // The last cell of A is shorter: anchors 17 + 1960 … 17 + 1965.
  const CellFrames last = cell_frames(h, {245, 0});
  CHECK(last.a_first == 17 + 1960);
  CHECK(last.a_last == 1982);
}

TEST_CASE("markers sit inside their cell at their frames, and the nearest one is picked") {
  PairHeatmap h = shell(2000, 2000, 100);  // stride 20
  REQUIRE(h.axis_a.stride == 20);
  // The last one is a duplicate of the third: same point, a tie.
  h.candidates = {candidate(h, 17, 17), candidate(h, 36, 17), candidate(h, 500, 1200),
                  candidate(h, 500, 1200)};
  const HeatmapGrid grid{Rect{0, 0, 1000, 1000}, h.rows(), h.cols()};  // ~10 px cells
  for (const HeatmapCandidate& c : h.candidates) {
    const ScreenPoint p = candidate_point(grid, h, c);
    const auto cell = cell_at(grid, p);
    REQUIRE(cell.has_value());
    CHECK(cell->row == c.cell_a);
    CHECK(cell->col == c.cell_b);
  }
  // Frames 17 and 36 share cell 0 but are drawn apart (first and last twentieth of the cell).
  const ScreenPoint p0 = candidate_point(grid, h, h.candidates[0]);
  const ScreenPoint p1 = candidate_point(grid, h, h.candidates[1]);
  CHECK(p1.y > p0.y + 0.8f * grid.cell_height());
  CHECK(p1.x == doctest::Approx(p0.x));

  CHECK(nearest_candidate(grid, h, p0, 3.0f) == 0);
  CHECK(nearest_candidate(grid, h, p1, 3.0f) == 1);
  const ScreenPoint p2 = candidate_point(grid, h, h.candidates[2]);
  // Near the duplicated marker: the earlier of the two wins the tie.
  CHECK(nearest_candidate(grid, h, {p2.x + 2.0f, p2.y - 2.0f}, 3.0f) == 2);
  CHECK(nearest_candidate(grid, h, {p2.x + 5.0f, p2.y}, 3.0f) == -1);  // outside the radius
  // Between the two markers of cell 0, but nearer the second.
  CHECK(nearest_candidate(grid, h, {p0.x, 0.3f * p0.y + 0.7f * p1.y}, 20.0f) == 1);
}

TEST_CASE("the colour scale is ordered, clamped, and grey for cells that are not transitions") {
  const auto lo = heatmap_colour(0.0f), hi = heatmap_colour(1.0f);
  CHECK(heatmap_colour(-3.0f) == lo);
  CHECK(heatmap_colour(7.0f) == hi);
  const auto grey = heatmap_colour(std::nanf(""));
  CHECK(grey[0] == grey[1]);
  CHECK(grey[1] == grey[2]);
  // Brightness rises along the scale.
  float last = -1.0f;
  for (int i = 0; i <= 20; ++i) {
    const auto c = heatmap_colour(static_cast<float>(i) / 20.0f);
    const float luma = 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2];
    CHECK(luma > last);
    last = luma;
  }
  CHECK(heatmap_level(std::nanf(""), 64) == -1);
  CHECK(heatmap_level(0.0f, 64) == 0);
  CHECK(heatmap_level(1.0f, 64) == 63);
  CHECK(heatmap_level(2.0f, 64) == 63);
  CHECK(heatmap_level(0.5f, 64) == 32);
}

// The panel itself, drawn headless (no renderer: ImGui only builds its draw lists): clicking a
// transition marker asks for its preview, naming the clips and the candidate row; clicking
// away from every marker asks for nothing.
TEST_CASE("clicking a marker in the panel asks to preview that transition") {
  test::HeadlessImGui imgui(900.0f, 700.0f);
  ImGuiIO& io = ImGui::GetIO();
  PairHeatmap h = one_marker_heatmap();
  const std::vector<std::string> names = {"walk", "leap", "spin"};
  const std::vector<uint8_t> kept = {0};
  HeatmapView view;
  view.clip_names = names;
  view.status = HeatmapStatus::ready;
  view.heatmap = &h;
  view.kept = kept;
  view.graph_name = "LMA Motion Graph";
  HeatmapSettings settings;
  settings.folded_at_start = false;
  settings.clip_a = 1;
  settings.clip_b = 2;
  const Rect rect{0, 0, 900, 700};

  auto frame = [&](float x, float y, bool down) {
    io.MousePos = ImVec2(x, y);
    io.MouseDown[0] = down;
    ImGui::NewFrame();
    const HeatmapAction a = draw_heatmap_panel(settings, view, rect, true);
    ImGui::Render();
    return a;
  };
  frame(-1, -1, false);
  // Click on a grid of points 6 px apart: one of them is within the pick radius of the marker.
  int previews = 0, clicks = 0;
  HeatmapAction found;
  for (float y = 3.0f; y < 700.0f; y += 6.0f) {
    for (float x = 3.0f; x < 900.0f; x += 6.0f) {
      const HeatmapAction a = frame(x, y, true);
      frame(x, y, false);
      ++clicks;
      CHECK_FALSE(a.clips_changed);
      if (a.preview) {
        ++previews;
        found = a;
      }
    }
  }
  CHECK(previews >= 1);
  CHECK(previews < clicks / 100);  // only clicks near the marker
  CHECK(found.clip_a == 1);
  CHECK(found.clip_b == 2);
  CHECK(found.candidate.row == 42);
  CHECK(found.candidate.frame_a == 150);
  CHECK(found.candidate.frame_b == 200);

  // Style only and pose only draw too, and a map still computing or failed asks for nothing.
  settings.mode = HeatmapMode::style;
  frame(450, 350, false);
  settings.mode = HeatmapMode::posture;
  frame(450, 350, false);
  view.status = HeatmapStatus::computing;
  view.progress = 0.5;
  CHECK_FALSE(frame(450, 350, true).preview);
  view.status = HeatmapStatus::failed;
  view.message = "no such clip";
  CHECK_FALSE(frame(450, 350, false).preview);
}

// Worst case for drawing: 256 × 256 cells of noise (no run of equal colour to merge) in both
// maps. The program's OpenGL backend renders large draw lists with vertex offsets; so does this.
TEST_CASE("a noisy 256 x 256 map in both modes is drawn within a frame budget") {
  test::HeadlessImGui imgui(1600.0f, 900.0f, ImGuiBackendFlags_RendererHasVtxOffset);
  PairHeatmap h = shell(7200, 7200, 256);
  h.has_style = true;
  const size_t cells = static_cast<size_t>(h.rows()) * h.cols();
  uint32_t state = 12345u;
  auto noise = [&] {
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / static_cast<float>(1u << 24);
  };
  for (size_t k = 0; k < cells; ++k) {
    h.posture.push_back(noise());
    h.similarity.push_back(noise());
  }
  const std::vector<std::string> names = {"a"};
  HeatmapView view;
  view.clip_names = names;
  view.status = HeatmapStatus::ready;
  view.heatmap = &h;
  HeatmapSettings settings;
  settings.folded_at_start = false;
  settings.clip_b = 0;
  const auto t0 = std::chrono::steady_clock::now();
  constexpr int kFrames = 20;
  for (int f = 0; f < kFrames; ++f) {
    ImGui::NewFrame();
    draw_heatmap_panel(settings, view, Rect{0, 0, 1600, 900}, true);
    ImGui::Render();
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() /
      kFrames;
  MESSAGE("noisy 256x256, both maps: " << ms << " ms per frame on the UI thread, "
                                       << ImGui::GetDrawData()->TotalVtxCount << " vertices");
  CHECK(ms < 100.0);
}
