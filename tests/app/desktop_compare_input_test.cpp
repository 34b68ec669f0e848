// End to end with real X input: two dancers compared in the kinesphere program under its own
// Xvfb server (issue 13, "Comparing"). Side by side: --compare mg,lmamg starts with two dancers,
// as the dumped session and the two coloured lanes of a screenshot show; F2 and the Compare menu
// leave and enter the mode. The blind A/B study: a click and a key answer two pairs, and the
// results file holds their rows.

#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>

#include <stb/stb_image.h>

#include "core/eval/ab_study.h"
#include "core/io/project_file.h"
#include "tests/app/x_session.h"
#include "tests/test_support.h"

namespace {

namespace fs = std::filesystem;
using ks::test::XSession;
using nlohmann::json;

const fs::path kCompareCache = fs::path(KS_APP_TEST_DIR) / "compare_cache";

ks::test::XSessionOptions compare_options(const fs::path& folder,
                                          std::initializer_list<std::string> more) {
  ks::test::XSessionOptions o{
      {(folder / "p.json").string(), "--window", "1280x720", "--autosave-seconds", "600"},
      folder,
      kCompareCache};
  o.arguments.insert(o.arguments.end(), more);
  return o;
}

bool two_dancers(const json& s, const char* mode) {
  return s.value("dancers", 0) == 2 && s.value("compare", "") == mode;
}

// True once `holds` is true of the program's state, polled for up to `seconds` (no failure
// recorded: the caller decides).
bool holds_within(XSession& s, const std::function<bool(const json&)>& holds, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (holds(s.state())) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return holds(s.state());
}

// Presses `keys` until `holds` (at most three times, 5 s apart): a press and release within one
// long frame on a loaded machine can reach ImGui as no press at all, and then nothing changed.
bool press_until(XSession& s, const std::string& keys,
                 const std::function<bool(const json&)>& holds) {
  for (int attempt = 0; attempt < 3; ++attempt) {
    s.key(keys);
    if (holds_within(s, holds, 5.0)) return true;
  }
  return false;
}

// Quits with Ctrl+Q, discarding unsaved changes if the program asks; true once it exited 0.
bool quit(XSession& s) {
  for (int attempt = 0; attempt < 3; ++attempt) {
    s.key("ctrl+q");
    if (s.wait_for_exit(3.0) == 0) return true;
    if (!s.state().value("prompt", "").empty()) {
      return s.click("prompt.Discard") && s.wait_for_exit() == 0;
    }
  }
  return false;
}

json read_json(const fs::path& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), "missing " << path.string());
  return json::parse(in);
}

// Pixels within 3 of `rgb` in every channel, and their mean row.
struct ColourCount {
  long count = 0;
  double mean_y = 0.0;
};

ColourCount count_colour(const unsigned char* image, int width, int height, const int rgb[3]) {
  ColourCount c;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const unsigned char* p = image + (static_cast<size_t>(y) * width + x) * 3;
      if (std::abs(p[0] - rgb[0]) <= 3 && std::abs(p[1] - rgb[1]) <= 3 &&
          std::abs(p[2] - rgb[2]) <= 3) {
        ++c.count;
        c.mean_y += y;
      }
    }
  }
  if (c.count > 0) c.mean_y /= static_cast<double>(c.count);
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  if (!XSession::available()) {
    std::puts(
        "skipped: Xvfb or xdotool is not installed (Debian packages xvfb, xdotool; see "
        "scripts/setup.sh), so no real input can reach the program here");
    return 77;
  }
  doctest::Context context(argc, argv);
  return context.run();
}

TEST_CASE("compare: --compare mg,lmamg dumps two dancers and draws two coloured lanes") {
  KS_REQUIRE_CMU();
  const fs::path folder = ks::test::cmu_project_folder("compare_shot");
  const fs::path dump = folder / "dump.json", png = folder / "compare.png";
  XSession s(KS_DESKTOP_APP,
             compare_options(folder, {"--compare", "mg,lmamg", "--dump-state", dump.string(),
                                      "--screenshot", png.string(), "--frames", "30"}));
  REQUIRE_MESSAGE(s.ok(), s.failure());
  REQUIRE_MESSAGE(s.wait_for_exit(60.0) == 0, s.log());
  const json d = read_json(dump);
  REQUIRE(d["dancers"].size() == 2);
  CHECK(d["dancers"][0]["method"] == "mg");
  CHECK(d["dancers"][1]["method"] == "lmamg");
  for (const json& dancer : d["dancers"]) {
    REQUIRE_FALSE(dancer["segments"].empty());
    CHECK(dancer["frames"].get<int>() > 0);
  }
  // The same start: both first segments begin on one clip frame.
  CHECK(d["dancers"][0]["segments"][0]["clip"] == d["dancers"][1]["segments"][0]["clip"]);
  CHECK(d["dancers"][0]["segments"][0]["first"] == d["dancers"][1]["segments"][0]["first"]);

  int width = 0, height = 0, channels = 0;
  unsigned char* image = stbi_load(png.string().c_str(), &width, &height, &channels, 3);
  REQUIRE_MESSAGE(image != nullptr, png.string() << " is missing or not a PNG");
  // The lanes' colours (ui/compare_lanes.h): orange for the left dancer, teal for the right.
  const int orange[3] = {230, 140, 40}, teal[3] = {40, 170, 200};
  const ColourCount left = count_colour(image, width, height, orange);
  const ColourCount right = count_colour(image, width, height, teal);
  stbi_image_free(image);
  // Each lane is over 20 pixels high; the longer dance fills the timeline's width (over 1000
  // pixels) and the shorter one its share of it, at least 60 pixels for these two dances.
  CHECK_MESSAGE(left.count > 1500, "orange pixels: " << left.count);
  CHECK_MESSAGE(right.count > 1500, "teal pixels: " << right.count);
  CHECK_MESSAGE(std::max(left.count, right.count) > 20000, "the longer lane's pixels");
  CHECK(left.mean_y < right.mean_y);  // the left dancer's lane is drawn first, above
  CHECK(left.mean_y > 0.6 * height);  // both in the timeline, at the bottom of the window
}

TEST_CASE("compare: F2 and the Compare menu leave and enter side by side") {
  KS_REQUIRE_CMU();
  const fs::path folder = ks::test::cmu_project_folder("compare_keys");
  XSession s(KS_DESKTOP_APP, compare_options(folder, {"--compare", "mg,lmamg"}));
  REQUIRE_MESSAGE(s.ok(), s.failure());
  REQUIRE(s.wait_for(
      "two dancers side by side", [](const json& j) { return two_dancers(j, "side_by_side"); },
      30.0));
  REQUIRE_MESSAGE(press_until(s, "F2",
                              [](const json& j) {
                                return j.value("dancers", 0) == 1 &&
                                       j.value("compare", "x").empty();
                              }),
                  "F2 did not leave side by side: " << s.log());
  REQUIRE(s.click("menu.Compare"));
  REQUIRE(s.click("menu.Side by side"));
  REQUIRE(s.wait_for("two dancers again from the menu",
                     [](const json& j) { return two_dancers(j, "side_by_side"); }));
  REQUIRE(s.click("compare.Leave"));
  REQUIRE(s.wait_for("one dancer after Leave comparing",
                     [](const json& j) { return j.value("dancers", 0) == 1; }));
  CHECK(quit(s));
}

TEST_CASE("compare: the blind ab study writes a clicked and a keyed answer to its file") {
  KS_REQUIRE_CMU();
  const fs::path folder = ks::test::cmu_project_folder("compare_ab");
  const fs::path results = folder / "answers.csv";
  XSession s(KS_DESKTOP_APP, compare_options(folder, {"--ab-study", results.string()}));
  REQUIRE_MESSAGE(s.ok(), s.failure());
  REQUIRE(s.wait_for(
      "the first pair of the study", [](const json& j) { return two_dancers(j, "ab_study"); },
      30.0));
  REQUIRE(s.click("ab.Left"));
  REQUIRE(s.wait_for("one answer", [](const json& j) { return j.value("ab_answers", 0) == 1; }));
  REQUIRE(s.wait_for("the second pair", [](const json& j) { return two_dancers(j, "ab_study"); }));
  REQUIRE(s.key("2"));
  REQUIRE(s.wait_for("two answers", [](const json& j) { return j.value("ab_answers", 0) == 2; }));
  CHECK(quit(s));

  std::ifstream in(results);
  REQUIRE_MESSAGE(in.good(), "no results file: " << s.log());
  std::stringstream text;
  text << in.rdbuf();
  const ks::Result<std::vector<ks::AbAnswer>> rows = ks::parse_ab_csv(text.str(), "answers.csv");
  REQUIRE_MESSAGE(rows.ok(), (rows.ok() ? "" : rows.error().message));
  REQUIRE(rows->size() == 2);
  const ks::AbAnswer& first = (*rows)[0];
  const ks::AbAnswer& second = (*rows)[1];
  CHECK(first.pair.pair == 1);
  CHECK(first.choice == ks::AbChoice::left);
  CHECK(second.pair.pair == 2);
  CHECK(second.choice == ks::AbChoice::right);
  CHECK(second.pair.seed == first.pair.seed + 1);
  // The sides are the study's seeded order (the study seed is pair 1's seed).
  CHECK(first.pair.lma_left == ks::ab_pair(first.pair.seed, 1).lma_left);
  CHECK(second.pair.lma_left == ks::ab_pair(first.pair.seed, 2).lma_left);
  CHECK(first.seconds > 0.0);
}
