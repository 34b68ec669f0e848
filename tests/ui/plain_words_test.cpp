// What the panels say (issue 14, points 10 and 11): counts in words ("1 frame", never
// "1 frames"), one length for a dance wherever it is shown, and plain words in the tooltips and
// the evaluation table.

#include "ui/plain_words.h"

#include <doctest/doctest.h>

#include <cstdio>
#include <set>
#include <string>

#include "core/motion/clip.h"
#include "ui/evaluation_panel.h"
#include "ui/export_dialog.h"
#include "ui/graph_panel.h"
#include "ui/transport.h"

namespace {

bool has(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

// A length as the timeline and kinesphere-cli print it.
std::string two_decimals(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", seconds);
  return text;
}

}  // namespace

TEST_CASE("counts in words: one frame, two frames") {
  CHECK(ks::ui::count_of(1, "frame") == "1 frame");
  CHECK(ks::ui::count_of(0, "frame") == "0 frames");
  CHECK(ks::ui::count_of(2, "style") == "2 styles");
  CHECK(ks::ui::count_of(-1, "cut") == "-1 cuts");
}

TEST_CASE("a dance of 778 frames is 25.93 s on the timeline and in the export dialog alike") {
  // The timeline said 25.90 s ((n - 1) / fps), the export dialog 25.93 s (n / 30).
  CHECK(ks::play_seconds(778, 30.0) == doctest::Approx(778.0 / 30.0));
  CHECK(ks::play_seconds(0, 30.0) == 0.0);
  CHECK(ks::play_seconds(10, 0.0) == 0.0);
  ks::ui::Transport timeline;
  timeline.load(778, 30.0);
  CHECK(two_decimals(timeline.length()) == "25.93");
  ks::ui::ExportDialog dialog;
  dialog.open("/tmp/dance.bvh", false, 778, 30);
  CHECK(dialog.selection_text() == "778 frames, 25.93 s of the dance");
  dialog.open("/tmp/one.bvh", false, 1, 30);
  CHECK(dialog.selection_text() == "1 frame, 0.03 s of the dance");  // not "1 frames"
}

TEST_CASE("the graph panel's tooltips say posture threshold and style threshold, not T_MG") {
  bool posture = false, style = false, star = false;
  for (const char* tip : ks::ui::graph_panel_tips()) {
    const std::string t = tip;
    CHECK_MESSAGE(!has(t, "T_MG"), t);
    CHECK_MESSAGE(!has(t, "T_LMA"), t);
    posture |= has(t, "posture threshold");
    style |= has(t, "style threshold");
    star |= has(t, "LMA MG*") && has(t, "without Space");
  }
  CHECK(posture);
  CHECK(style);
  CHECK(star);  // the LMA MG* column says what the star is
}

TEST_CASE("the evaluation table names each row once and explains LMA MG* and Paper") {
  const std::vector<std::string> rows = ks::ui::evaluation_row_names();
  CHECK(std::set<std::string>(rows.begin(), rows.end()).size() == rows.size());
  int links = 0;
  for (const std::string& r : rows) links += r == "Links";
  CHECK(links == 0);  // two rows were called "Links"
  bool star = false, paper = false;
  for (const std::string& tip : ks::ui::evaluation_column_tips()) {
    star |= tip.rfind("LMA MG*: ", 0) == 0 && has(tip, "without Space");
    paper |= tip.rfind("Paper: ", 0) == 0 && has(tip, "not computed here");
  }
  CHECK(star);
  CHECK(paper);
}
