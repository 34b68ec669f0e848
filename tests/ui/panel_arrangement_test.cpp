// Tests of ui/panel_arrangement: which saved arrangements still fit the window, on rectangles
// worked out by hand, and opaque panel backgrounds.

#include "ui/panel_arrangement.h"

#include <doctest/doctest.h>

#include <imgui.h>

#include <vector>

#include "ui/panel_layout.h"

TEST_CASE("a layout saved at 1280x720 does not fit a 1600x900 window, its own window it fits") {
  // Panels along the right and bottom edges of a 1280 × 720 window.
  const std::vector<ks::ui::Rect> saved = {
      {0, 20, 300, 400}, {980, 20, 300, 500}, {0, 520, 1280, 200}};
  CHECK(ks::ui::saved_layout_fits(saved, 1280, 720));
  // In 1600 × 900 they reach 1280 / 1600 = 80 % and 720 / 900 = 80 %: less than 90 %.
  CHECK_FALSE(ks::ui::saved_layout_fits(saved, 1600, 900));
  // A window 5 % larger still fits (1280 / 1344 = 95 %, 720 / 756 = 95 %).
  CHECK(ks::ui::saved_layout_fits(saved, 1344, 756));
}

TEST_CASE("a saved layout with a panel outside a smaller window does not fit") {
  const std::vector<ks::ui::Rect> saved = {{0, 20, 300, 400}, {1300, 20, 300, 500}};
  CHECK_FALSE(ks::ui::saved_layout_fits(saved, 1600, 900));  // bottom reaches 520 of 900
  CHECK_FALSE(ks::ui::saved_layout_fits(saved, 1280, 720));  // 1600 > 1280
  // A few pixels of border past the edge are allowed: 1602 ≤ 1600 + 4.
  const std::vector<ks::ui::Rect> border = {{-2, 0, 1604, 902}};
  CHECK(ks::ui::saved_layout_fits(border, 1600, 900));
  CHECK(ks::ui::saved_layout_fits({}, 1600, 900));
}

TEST_CASE("the panels' backgrounds are opaque") {
  ImGuiStyle style;
  style.Colors[ImGuiCol_WindowBg].w = 0.94f;
  style.Colors[ImGuiCol_PopupBg].w = 0.5f;
  ks::ui::make_panels_opaque(style);
  CHECK(style.Colors[ImGuiCol_WindowBg].w == 1.0f);
  CHECK(style.Colors[ImGuiCol_ChildBg].w == 1.0f);
  CHECK(style.Colors[ImGuiCol_PopupBg].w == 1.0f);
}
