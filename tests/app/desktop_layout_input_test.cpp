// End to end with real X input (part of desktop_input_test): the panels' layout of issue 14,
// point 12. A saved arrangement that no longer fits the window is placed anew, View > Reset
// layout puts a moved panel back, and at the smallest supported window (1000 × 600) Generate is
// on screen: a real click on it makes a dance.

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/io/project_file.h"
#include "tests/app/x_session.h"
#include "tests/test_support.h"

namespace {

namespace fs = std::filesystem;
using ks::test::XSession;
using nlohmann::json;

const fs::path kLayoutCache = fs::path(KS_APP_TEST_DIR) / "input_cache";

// A fresh folder with p.json (two CMU clips) and, when given, ImGui's saved arrangement of the
// four panels in the program's config folder (HOME is the folder).
fs::path layout_folder(const std::string& name, const std::string& ini) {
  const fs::path folder = ks::test::cmu_project_folder(name);
  fs::create_directories(folder / ".config" / "kinesphere");
  if (!ini.empty()) std::ofstream(folder / ".config" / "kinesphere" / "imgui.ini") << ini;
  return folder;
}

// An ImGui ini entry placing window `name`.
std::string window_entry(const char* name, int x, int y, int w, int h) {
  return std::string("[Window][") + name + "]\nPos=" + std::to_string(x) + "," + std::to_string(y) +
         "\nSize=" + std::to_string(w) + "," + std::to_string(h) + "\nCollapsed=0\n\n";
}

float item_x(const json& s, const char* item) {
  return s["items"].contains(item) ? s["items"][item][0].get<float>() : -1.0f;
}

bool has_graphs(const json& s) {
  return s.value("graphs", false) && s.value("dance_cuts", -1) > 0;
}

}  // namespace

TEST_CASE("layout-saved-at-1280x720 is placed anew in a 1600x900 window") {
  KS_REQUIRE_CMU();
  // The four panels as a 1280 × 720 window leaves them: Graph down its right edge.
  const std::string saved =
      window_entry("Library", 0, 21, 300, 330) + window_entry("Analysis", 0, 351, 300, 200) +
      window_entry("Graph", 980, 21, 300, 530) + window_entry("Timeline", 0, 551, 1280, 169);
  const fs::path folder = layout_folder("input_layout_fit", saved);
  XSession s(KS_DESKTOP_APP,
             {{(folder / "p.json").string(), "--window", "1600x900"}, folder, kLayoutCache});
  REQUIRE_MESSAGE(s.ok(), s.failure());
  REQUIRE(s.wait_for("the graphs and a first dance", has_graphs, 25.0));
  // Re-placed: the Graph panel is down the right edge of the 1600-pixel window, not at 980.
  REQUIRE(s.wait_for("Generate in the right part of the wider window",
                     [](const json& j) { return item_x(j, "Generate") > 1300.0f; }));
}

TEST_CASE("reset-layout puts the Graph panel moved to the left back on the right") {
  KS_REQUIRE_CMU();
  // A layout that fits 1280 × 720 (the timeline spans it), with the Graph panel moved left.
  const std::string moved =
      window_entry("Library", 980, 21, 300, 330) + window_entry("Analysis", 980, 351, 300, 200) +
      window_entry("Graph", 0, 21, 300, 530) + window_entry("Timeline", 0, 551, 1280, 169);
  const fs::path folder = layout_folder("input_layout_reset", moved);
  XSession s(KS_DESKTOP_APP,
             {{(folder / "p.json").string(), "--window", "1280x720"}, folder, kLayoutCache});
  REQUIRE_MESSAGE(s.ok(), s.failure());
  REQUIRE(s.wait_for("the graphs and a first dance", has_graphs, 25.0));
  REQUIRE(s.wait_for("the saved layout kept: Generate on the left", [](const json& j) {
    return item_x(j, "Generate") >= 0.0f && item_x(j, "Generate") < 300.0f;
  }));
  REQUIRE(s.click("menu.View"));
  REQUIRE(s.click("menu.Reset layout"));
  REQUIRE(s.wait_for("Generate back on the right",
                     [](const json& j) { return item_x(j, "Generate") > 900.0f; }));
}

TEST_CASE("at-1000x600 Generate is on screen: a real click on it makes a new dance") {
  KS_REQUIRE_CMU();
  const fs::path folder = layout_folder("input_layout_small", "");
  XSession s(KS_DESKTOP_APP,
             {{(folder / "p.json").string(), "--window", "1000x600"}, folder, kLayoutCache});
  REQUIRE_MESSAGE(s.ok(), s.failure());
  REQUIRE(s.wait_for("the graphs and a first dance", has_graphs, 25.0));
  const json before = s.state();
  REQUIRE(before["items"].contains("Generate"));
  CHECK(before["items"]["Generate"][1].get<float>() < 600.0f);
  REQUIRE(s.set_slider("Cuts", "3"));
  REQUIRE(s.click("Generate"));
  REQUIRE(s.wait_for("a dance of 3 cuts",
                     [](const json& j) { return j.value("dance_cuts", -1) == 3; }));
}
