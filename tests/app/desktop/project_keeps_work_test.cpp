// The project keeps a choreographer's work (issue 14, points 1 and 3 to 6): a save never
// depends on the sliders, an autosave failure leaves the menu bar once an autosave succeeds, a
// step that drops unsaved changes asks first (and autosaves before asking), a new project is
// empty, and a save and reopen brings back every piece of user state.

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/desktop/project_controller.h"
#include "tests/app/desktop/controllers_fixture.h"
#include "tests/test_support.h"

namespace fs = std::filesystem;
using ks::desktop::DropStep;
using ks::desktop::FilePurpose;
using ks::test::fresh_cache_folder;
using ks::ui::UnsavedAnswer;

namespace {

// A session saved as `path` (no clips), then changed: the seed moved.
void saved_then_changed(ks::test::Controllers& c, const fs::path& path, double now) {
  c.project.write_project(path.string());
  c.project.end_frame(now);
  c.dance.settings().seed = 7;
  c.project.end_frame(now + 1.0);
  REQUIRE(c.project.dirty());
}

}  // namespace

TEST_CASE("saving-with-all-weights-0 succeeds: the settings are checked where they are used") {
  // Issue 14, point 1: Ctrl+S and autosave failed with "graph: the style weights the method
  // uses are all zero".
  const fs::path folder = fresh_cache_folder("keeps_zero_weights");
  ks::test::Controllers c;
  c.dance.settings().params.weights.w = {0.0, 0.0, 0.0, 0.0};
  c.project.end_frame(0.0);
  const fs::path path = folder / "zero.json";
  c.project.write_project(path.string());
  CHECK_FALSE(c.project.status_failed());
  CHECK(c.project.status() == "Saved " + path.string());
  const ks::Result<ks::Project> saved = ks::load_project(path.string());
  REQUIRE(saved.ok());
  for (double w : saved->graph.weights.w) CHECK(w == 0.0);
  c.dance.settings().seed = 2;  // a change, autosaved at once
  c.project.end_frame(100.0);
  CHECK(fs::is_regular_file(folder / "zero.autosave.json"));
  CHECK_FALSE(c.project.status_failed());
  fs::remove_all(folder);
}

TEST_CASE("an-autosave-failure leaves the menu bar once a later autosave succeeds") {
  // Issue 14, point 3: "Autosave failed ..." stayed after later autosaves had succeeded.
  const fs::path folder = fresh_cache_folder("keeps_autosave_banner");
  ks::test::Controllers c;
  c.project.set_autosave_seconds(1.0);
  saved_then_changed(c, folder / "p.json", 0.0);
  const fs::path autosave = folder / "p.autosave.json";
  fs::remove(autosave);
  fs::create_directories(autosave);  // in the way: the autosave cannot be written
  c.dance.settings().seed = 9;
  c.project.end_frame(5.0);
  REQUIRE(c.project.status_failed());
  CHECK(c.project.status().rfind("Autosave failed: ", 0) == 0);
  c.project.end_frame(5.5);  // tried again only after the interval
  CHECK(c.project.status_failed());
  fs::remove_all(autosave);
  c.project.end_frame(6.0);  // the retry, without any new change, succeeds
  CHECK(fs::is_regular_file(autosave));
  CHECK(c.project.status().empty());
  CHECK_FALSE(c.project.status_failed());

  // A failed save is another cause: an autosave that succeeds does not hide it.
  c.project.write_project((folder / "missing" / "p.json").string());
  REQUIRE(c.project.status_failed());
  c.dance.settings().seed = 8;
  c.project.end_frame(20.0);
  CHECK(c.project.status_failed());
  fs::remove_all(folder);
}

TEST_CASE("new-project-on-a-modified-project asks Save, Discard or Cancel, autosaving first") {
  // Issue 14, point 4: New project acted at once; a dance made a second earlier was lost.
  const fs::path folder = fresh_cache_folder("keeps_prompt_new");
  ks::test::Controllers c;
  const fs::path path = folder / "p.json";
  saved_then_changed(c, path, 0.0);
  ks::ui::MainMenuRequest asked;
  asked.new_project = true;
  CHECK(c.project.handle_menu(asked, false) == std::nullopt);
  CHECK(c.project.unsaved_prompt() == DropStep::new_project);
  CHECK(c.project.unsaved_prompt_text() == "starting a new project");
  // The changes are in the autosave before the user answers.
  const ks::Result<ks::Project> autosaved = ks::load_project((folder / "p.autosave.json").string());
  REQUIRE(autosaved.ok());
  CHECK(autosaved->policy.seed == 7);

  CHECK(c.project.answer_unsaved_prompt(UnsavedAnswer::cancel) == std::nullopt);
  CHECK(c.project.unsaved_prompt() == DropStep::none);
  CHECK(c.project.path() == path.string());  // nothing happened
  CHECK(c.dance.settings().seed == 7);
  CHECK(c.project.dirty());

  c.project.handle_menu(asked, false);
  CHECK(c.project.answer_unsaved_prompt(UnsavedAnswer::save) == std::nullopt);
  CHECK(c.project.path().empty());  // saved, then the new project
  CHECK(ks::load_project(path.string())->policy.seed == 7);
  CHECK(c.dance.settings().seed == 1);

  saved_then_changed(c, path, 10.0);
  c.project.handle_menu(asked, false);
  c.project.answer_unsaved_prompt(UnsavedAnswer::discard);
  CHECK(c.project.path().empty());
  CHECK(ks::load_project(path.string())->policy.seed == 1);  // the file as it was saved
  c.project.end_frame(20.0);
  CHECK_FALSE(c.project.dirty());
  fs::remove_all(folder);
}

TEST_CASE("quit-on-a-modified-project asks first, and an untitled one is saved where asked") {
  // Issue 14, point 4: File > Quit (and the window's close button).
  const fs::path folder = fresh_cache_folder("keeps_prompt_quit");
  ks::test::Controllers c;
  c.project.end_frame(0.0);
  CHECK(c.project.may_close());  // nothing unsaved: at once
  ks::test::Controllers d;
  d.project.end_frame(0.0);
  d.dance.settings().seed = 5;
  d.project.end_frame(1.0);
  CHECK_FALSE(d.project.may_close());
  CHECK(d.project.unsaved_prompt() == DropStep::quit);
  CHECK(fs::is_regular_file(folder / "kinesphere" / "autosave.json"));  // the untitled autosave
  // Save on an untitled project asks where; the quit goes on once it is saved there.
  REQUIRE(d.project.answer_unsaved_prompt(UnsavedAnswer::save) == FilePurpose::save_project);
  CHECK_FALSE(d.project.quitting());
  d.project.ask_for_file(FilePurpose::save_project);
  d.project.chose_file((folder / "kept.json").string());
  CHECK(d.project.quitting());
  CHECK(ks::load_project((folder / "kept.json").string())->policy.seed == 5);

  ks::test::Controllers e;
  e.project.end_frame(0.0);
  e.dance.settings().seed = 6;
  e.project.end_frame(1.0);
  ks::ui::MainMenuRequest quit;
  quit.quit = true;
  e.project.handle_menu(quit, false);
  CHECK_FALSE(e.project.quitting());
  e.project.answer_unsaved_prompt(UnsavedAnswer::discard);
  CHECK(e.project.quitting());
  CHECK(e.project.may_close());
  fs::remove_all(folder);
}

TEST_CASE("new-project-is-empty: no clips, no analysis, the default settings") {
  // Issue 14, point 5: File > New project reloaded the CMU demo clips.
  KS_REQUIRE_CMU();
  fresh_cache_folder("keeps_new_empty");
  ks::test::Controllers c;
  c.dance.add_clips({ks::test::cmu_bvh("01_01.bvh")});
  REQUIRE(c.adopt());
  c.dance.settings().seed = 3;
  c.evaluation.settings().label_rule = "regex:(\\d+)";
  c.project.new_project();
  CHECK(c.library.library().clips().empty());
  CHECK(c.library.inputs().empty());
  CHECK(c.library.job().result() == nullptr);
  CHECK_FALSE(c.dance.adopt_analysis());  // nothing to compose from
  CHECK_FALSE(c.dance.composer().has_library());
  CHECK(c.dance.settings() == ks::ui::GraphSettings{});
  CHECK(c.evaluation.settings().label_rule.empty());
  CHECK(c.project.path().empty());
  c.project.end_frame(1.0);
  CHECK_FALSE(c.project.dirty());
  c.library.stop_analysis();
}
