// End to end with real X input: the kinesphere program under its own Xvfb server, driven by
// xdotool as a user drives it (keys, clicks on the controls it draws, typed slider values),
// checked through what it shows (--state-out, the window title) and the files it writes. The
// cases are the first hands-on hour's losses of work (issue 14): saving with every style weight
// at 0, an autosave failure that outlived its cause, and New project or Quit dropping a dance
// made a second earlier without asking.

#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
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

// Saved analyses shared by the cases, so the CMU clips are analysed once.
const fs::path kCache = fs::path(KS_APP_TEST_DIR) / "input_cache";

ks::test::XSessionOptions session_options(const fs::path& folder, const std::string& autosave) {
  return {{(folder / "p.json").string(), "--window", "1280x720", "--autosave-seconds", autosave},
          folder,
          kCache};
}

bool has_dance(const json& s) {
  return s.value("graphs", false) && s.value("dance_cuts", -1) > 0;
}

bool starts_with(const json& s, const char* key, const std::string& text) {
  return s.value(key, std::string()).rfind(text, 0) == 0;
}

// Cuts of the first dance a project file holds, or -1.
int saved_cuts(const fs::path& path) {
  const ks::Result<ks::Project> p = ks::load_project(path.string());
  if (!p || p->compositions.empty()) return -1;
  return static_cast<int>(p->compositions.front().composition.transitions.size());
}

// Sets Cuts to `cuts` and presses Generate: a new dance of that many cuts, unsaved.
void generate_with_cuts(XSession& s, int cuts) {
  REQUIRE(s.set_slider("Cuts", std::to_string(cuts)));
  REQUIRE(s.click("Generate"));
  REQUIRE(s.wait_for("a generated dance of " + std::to_string(cuts) + " cuts",
                     [&](const json& j) { return j.value("dance_cuts", -1) == cuts; }));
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

TEST_CASE(
    "ctrl-s-with-all-weights-0 saves the dance, and the autosave banner goes with its cause") {
  // Issue 14, points 1 and 3.
  KS_REQUIRE_CMU();
  const fs::path folder = ks::test::cmu_project_folder("input_weights");
  XSession s(KS_DESKTOP_APP, session_options(folder, "0.5"));
  REQUIRE_MESSAGE(s.ok(), s.failure());
  REQUIRE(s.wait_for("the graphs and a first dance", has_dance, 25.0));
  // A folder where the autosave goes: every autosave fails until it is removed.
  const fs::path autosave = folder / "p.autosave.json";
  fs::remove(autosave);
  fs::create_directories(autosave);
  REQUIRE(s.set_slider("Body", "0"));  // a change, so an autosave is due
  REQUIRE(s.wait_for("the failed autosave in the menu bar", [](const json& j) {
    return j.value("status_failed", false) && starts_with(j, "status", "Autosave failed");
  }));

  for (const char* weight : {"Effort", "Shape", "Space"}) REQUIRE(s.set_slider(weight, "0"));
  REQUIRE(s.wait_for("the LMA graph refusing weights that are all 0", [](const json& j) {
    return ks::test::contains(j.value("graph_message", ""), "all zero");
  }));
  CHECK(s.state().value("status_failed", false));  // the autosave still cannot be written

  fs::remove_all(autosave);  // the cause goes: the next autosave succeeds, and so the banner
  REQUIRE(s.wait_for("the banner gone after a successful autosave",
                     [](const json& j) { return j.value("status", "x").empty(); }));
  CHECK(fs::is_regular_file(autosave));

  s.key("ctrl+s");
  REQUIRE(s.wait_for("the project saved", [](const json& j) {
    return starts_with(j, "status", "Saved ") && !j.value("status_failed", true);
  }));
  const ks::Result<ks::Project> saved = ks::load_project((folder / "p.json").string());
  REQUIRE_MESSAGE(saved.ok(), (saved.ok() ? "" : saved.error().message));
  for (double w : saved->graph.weights.w) CHECK(w == 0.0);
  REQUIRE_FALSE(saved->compositions.empty());
  CHECK(saved_cuts(folder / "p.json") == s.state().value("dance_cuts", -2));
  CHECK(s.window_title() == "Kinesphere - p");  // nothing unsaved: no "*"

  s.key("ctrl+q");  // nothing unsaved: no prompt
  CHECK(s.wait_for_exit() == 0);
}

TEST_CASE("new-and-quit-ask-first: Cancel stays, Discard starts an empty project, autosaved") {
  // Issue 14, points 4 and 5.
  KS_REQUIRE_CMU();
  const fs::path folder = ks::test::cmu_project_folder("input_prompt");
  // Only the steps that drop the session autosave within this test.
  XSession s(KS_DESKTOP_APP, session_options(folder, "600"));
  REQUIRE_MESSAGE(s.ok(), s.failure());
  REQUIRE(s.wait_for("the graphs and a first dance", has_dance, 25.0));
  generate_with_cuts(s, 5);
  REQUIRE(s.wait_for("the title's unsaved mark",
                     [](const json& j) { return j.value("title", "").ends_with(" *"); }));

  s.key("ctrl+q");
  REQUIRE(s.wait_for("the prompt before quitting",
                     [](const json& j) { return j.value("prompt", "") == "quitting"; }));
  CHECK(s.running());
  // The dance generated a moment ago is in the autosave before anything is dropped.
  CHECK(saved_cuts(folder / "p.autosave.json") == 5);
  s.key("Escape");  // Cancel
  REQUIRE(s.wait_for("the prompt closed",
                     [](const json& j) { return j.value("prompt", "x").empty(); }));
  CHECK(s.running());
  CHECK(s.state().value("dance_cuts", -1) == 5);

  REQUIRE(s.click("menu.File"));
  REQUIRE(s.click("menu.New project"));
  REQUIRE(s.wait_for("the prompt before a new project", [](const json& j) {
    return j.value("prompt", "") == "starting a new project";
  }));
  REQUIRE(s.click("prompt.Discard"));
  REQUIRE(s.wait_for("an empty, untitled project", [](const json& j) {
    return j.value("clips", -1) == 0 && j.value("title", "") == "Kinesphere - untitled" &&
           j.value("dance_cuts", 0) == -1;
  }));
  CHECK(s.window_title() == "Kinesphere - untitled");
  CHECK(s.wait_for("the empty library's Add clips button",
                   [](const json& j) { return j["items"].contains("library.Add clips"); }));
  CHECK(saved_cuts(folder / "p.json") == -1);  // the file was left as it was

  s.key("ctrl+q");  // an empty project has nothing unsaved: it quits at once
  CHECK(s.wait_for_exit() == 0);
}

TEST_CASE("quit-then-save writes the dance made a moment ago before the program ends") {
  // Issue 14, point 4: File > Quit on a modified project.
  KS_REQUIRE_CMU();
  const fs::path folder = ks::test::cmu_project_folder("input_quit_save");
  XSession s(KS_DESKTOP_APP, session_options(folder, "600"));
  REQUIRE_MESSAGE(s.ok(), s.failure());
  REQUIRE(s.wait_for("the graphs and a first dance", has_dance, 25.0));
  generate_with_cuts(s, 4);
  REQUIRE(s.click("menu.File"));
  REQUIRE(s.click("menu.Quit"));
  REQUIRE(s.wait_for("the prompt before quitting",
                     [](const json& j) { return j.value("prompt", "") == "quitting"; }));
  REQUIRE(s.click("prompt.Save"));
  CHECK(s.wait_for_exit() == 0);
  CHECK(saved_cuts(folder / "p.json") == 4);
  CHECK_MESSAGE(ks::test::contains(s.log(), "Saved "), s.log());
}

TEST_CASE("plan-panel: a plan from --plan gains a target by mouse, composes, saves and dumps") {
  // Issue 13: the Plan panel, Ctrl+S and --dump-state with real input.
  KS_REQUIRE_CMU();
  const fs::path folder = ks::test::cmu_project_folder("input_plan");
  const fs::path plan = folder / "plan.json";
  {
    std::ofstream out(plan);
    out << R"({"transitions": 3, "policy": "compose", "seed": 2,
               "schedule": [{"clip": "01_03", "seconds": 20}]})";
  }
  const fs::path dump = folder / "dump.json";
  ks::test::XSessionOptions o = session_options(folder, "600");
  o.arguments.insert(o.arguments.end(), {"--plan", plan.string(), "--dump-state", dump.string()});
  XSession s(KS_DESKTOP_APP, o);
  REQUIRE_MESSAGE(s.ok(), s.failure());
  REQUIRE(s.wait_for(
      "a first dance following the plan's one target",
      [](const json& j) {
        return has_dance(j) && j.value("plan_followed", false) && j.value("plan_targets", 0) == 1 &&
               j.value("policy", "") == "compose" && j.value("dance_cuts", 0) == 3;
      },
      25.0));
  REQUIRE(s.click("plan.Add target"));
  REQUIRE(s.wait_for("a second target in the panel",
                     [](const json& j) { return j.value("plan_targets", 0) == 2; }));
  REQUIRE(s.click("plan.Compose"));
  REQUIRE(s.wait_for("the dance composed anew with the plan, unsaved", [](const json& j) {
    return j.value("title", "").ends_with(" *") && j.value("plan_followed", false) &&
           j.value("plan_message", "x").empty();
  }));
  s.key("ctrl+s");
  REQUIRE(s.wait_for("the project saved", [](const json& j) {
    return starts_with(j, "status", "Saved ") && !j.value("status_failed", true);
  }));
  const ks::Result<ks::Project> saved = ks::load_project((folder / "p.json").string());
  REQUIRE_MESSAGE(saved.ok(), (saved.ok() ? "" : saved.error().message));
  REQUIRE(saved->plan.has_value());
  REQUIRE(saved->plan->schedule.size() == 2);
  CHECK(saved->plan->schedule[0].source == "01_03");
  CHECK(saved->plan->seed == 2u);

  s.key("ctrl+q");
  REQUIRE(s.wait_for_exit() == 0);
  std::ifstream in(dump);
  REQUIRE_MESSAGE(in.good(), "no --dump-state file: " << s.log());
  const json d = json::parse(in);
  REQUIRE(d["dancers"].size() == 1);
  const json& dancer = d["dancers"][0];
  CHECK(dancer["policy"] == "compose");
  CHECK(dancer["plan"]["schedule"].size() == 2);
  CHECK(dancer["segments"].size() == 4);  // three cuts
  for (const json& seg : dancer["segments"]) {
    CHECK((seg["clip"] == "01_01" || seg["clip"] == "01_03"));
    CHECK(seg["first"].get<int>() <= seg["last"].get<int>());
  }
  CHECK(d["sliders"]["t_mg"] == saved->graph.t_mg);
}

TEST_CASE(
    "live-slider: space pauses, a typed Style value recomposes the dance, Ctrl+Z takes both") {
  // Issue 13: live sliders with real input; the outcome read from --state-out.
  KS_REQUIRE_CMU();
  const fs::path folder = ks::test::cmu_project_folder("input_live");
  XSession s(KS_DESKTOP_APP, session_options(folder, "600"));
  REQUIRE_MESSAGE(s.ok(), s.failure());
  REQUIRE(s.wait_for("the graphs and a first dance", has_dance, 25.0));
  REQUIRE(s.state().value("playing", false));
  s.key("space");
  REQUIRE(s.wait_for("the dance paused", [](const json& j) { return !j.value("playing", true); }));
  const json before = s.state();
  const double style = before.value("style_threshold", -1.0);
  const int version = before.value("dance_version", -1);
  REQUIRE(style > 0.1);
  const double lowered = style - 0.05;
  REQUIRE(s.set_slider("Style", std::to_string(lowered)));
  REQUIRE(s.wait_for("the dance composed again for the new Style value", [&](const json& j) {
    return std::abs(j.value("style_threshold", 0.0) - lowered) < 1e-4 &&
           j.value("dance_version", -1) > version && !j.value("recomposing", true);
  }));
  const int recomposed = s.state().value("dance_version", -1);
  s.key("ctrl+z");
  REQUIRE(s.wait_for("the slider and the dance taken back in one step", [&](const json& j) {
    return std::abs(j.value("style_threshold", 0.0) - style) < 1e-9 &&
           j.value("dance_version", -1) > recomposed &&
           j.value("dance_cuts", -1) == before.value("dance_cuts", -2);
  }));
  s.key("ctrl+q");
  if (s.wait_for(
          "the unsaved prompt", [](const json& j) { return !j.value("prompt", "").empty(); },
          5.0)) {
    REQUIRE(s.click("prompt.Discard"));
  }
  CHECK(s.wait_for_exit() == 0);
}
