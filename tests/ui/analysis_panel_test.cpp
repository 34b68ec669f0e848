// The analysis panel drawn headless: its "Mirrored copies" box asks to turn the copies on or off.

#include "ui/analysis_panel.h"

#include <doctest/doctest.h>

#include "tests/ui/headless_imgui.h"

using namespace ks::ui;

namespace {

// Clicks down the panel's left edge, top to bottom, and returns the first action asked for.
AnalysisAction click_down_the_left(AnalysisPanel& panel, const AnalysisView& view) {
  ImGuiIO& io = ImGui::GetIO();
  for (float y = 30.0f; y < 400.0f; y += 3.0f) {
    for (bool down : {false, true, false}) {
      io.MousePos = ImVec2(14.0f, y);
      io.MouseDown[0] = down;
      ImGui::NewFrame();
      const AnalysisAction a = panel.draw(view, Rect{0.0f, 0.0f, 400.0f, 400.0f}, true, 1.0);
      ImGui::Render();
      if (a != AnalysisAction::none) return a;
    }
  }
  return AnalysisAction::none;
}

}  // namespace

TEST_CASE("the analysis panel's box turns the mirrored copies on or off") {
  ks::test::HeadlessImGui imgui(800.0f, 600.0f);
  AnalysisPanel panel;
  AnalysisView view;
  view.status = AnalysisStatus::analysing;  // Run is disabled: the first thing to click is the box
  CHECK(click_down_the_left(panel, view) == AnalysisAction::toggle_mirror);
  view.mirror = true;
  CHECK(click_down_the_left(panel, view) == AnalysisAction::toggle_mirror);
  view.status = AnalysisStatus::not_started;  // Run comes first, above the box
  CHECK(click_down_the_left(panel, view) == AnalysisAction::run);
}
