// Projects and files in the desktop program: the dirty flag and the title follow edits and
// saves, the autosave is written only when due, saving puts the project at the top of the
// recent list (and its file), the file dialog's purposes, and exporting without a dance.

#include "app/desktop/project_controller.h"

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "app/desktop/recent_projects.h"
#include "tests/app/desktop/controllers_fixture.h"
#include "tests/test_support.h"

namespace fs = std::filesystem;
using ks::desktop::FilePurpose;
using ks::test::fresh_cache_folder;

TEST_CASE("edits make the session dirty, and the autosave waits 30 seconds after the last one") {
  const fs::path folder = fresh_cache_folder("project_autosave");
  ks::test::Controllers c((folder / "recent.json").string());
  ks::desktop::ProjectController& project = c.project;
  CHECK(project.end_frame(0.0) == "Kinesphere - untitled");
  CHECK_FALSE(project.dirty());
  CHECK(project.end_frame(1.0) == std::nullopt);  // the title did not change

  c.dance.settings().seed = 7;  // the graph panel moved
  CHECK(project.end_frame(2.0) == "Kinesphere - untitled *");
  CHECK(project.dirty());
  const fs::path autosave = folder / "kinesphere" / "autosave.json";
  project.end_frame(29.9);
  CHECK_FALSE(fs::exists(autosave));  // not yet 30 s since the start
  project.end_frame(30.0);
  REQUIRE(fs::exists(autosave));
  auto saved = ks::load_project(autosave.string());
  REQUIRE(saved.ok());
  CHECK(saved->policy.seed == 7);

  // Nothing changed since: no new autosave, however long it waits.
  fs::remove(autosave);
  project.end_frame(100.0);
  CHECK_FALSE(fs::exists(autosave));
  c.dance.settings().seed = 8;  // 71 s after the last autosave: written at once
  project.end_frame(101.0);
  REQUIRE(fs::exists(autosave));
  fs::remove(autosave);
  c.dance.settings().seed = 9;  // 9 s after it: waits until 30 s have passed
  project.end_frame(110.0);
  CHECK_FALSE(fs::exists(autosave));
  project.end_frame(130.9);
  CHECK_FALSE(fs::exists(autosave));
  project.end_frame(131.0);
  CHECK(fs::exists(autosave));
  fs::remove_all(folder);
}

TEST_CASE("saving clears the dirty flag and puts the project first in the recent list") {
  const fs::path folder = fresh_cache_folder("project_save");
  const std::string recent_file = (folder / "recent.json").string();
  ks::test::Controllers c(recent_file);
  ks::desktop::ProjectController& project = c.project;
  project.end_frame(0.0);
  c.dance.settings().seed = 20;
  project.end_frame(1.0);
  REQUIRE(project.dirty());

  const std::string path = (folder / "duet.json").string();
  project.write_project(path);
  CHECK_FALSE(project.dirty());
  CHECK(project.path() == path);
  CHECK(project.end_frame(2.0) == "Kinesphere - duet");
  REQUIRE_FALSE(project.recent().empty());
  CHECK(project.recent().front() == path);
  CHECK(ks::desktop::load_recent_projects(recent_file).front() == path);
  CHECK(project.menu_view(false).recent.front() == path);

  // Save As offers the project's folder and name.
  const ks::ui::FileDialogConfig save_as = project.ask_for_file(FilePurpose::save_project);
  CHECK(save_as.folder == folder.string());
  CHECK(save_as.name == "duet.json");

  // Opening it again: the same settings, not dirty.
  c.dance.settings().seed = 3;
  project.open_project(path);
  CHECK(c.dance.settings().seed == 20);
  project.end_frame(3.0);
  CHECK_FALSE(project.dirty());
  c.library.stop_analysis();
  fs::remove_all(folder);
}

TEST_CASE("the menu's file requests, clips added from the dialog, and exporting without a dance") {
  const fs::path folder = fresh_cache_folder("project_menu");
  ks::test::Controllers c;
  ks::desktop::ProjectController& project = c.project;
  project.end_frame(0.0);

  ks::ui::MainMenuRequest asked;
  asked.save = true;  // never saved: Save asks where
  CHECK(project.handle_menu(asked, false) == FilePurpose::save_project);
  asked = {};
  asked.export_gltf = true;
  CHECK(project.handle_menu(asked, false) == std::nullopt);  // nothing to export
  CHECK(project.handle_menu(asked, true) == FilePurpose::export_gltf);

  CHECK(project.ask_for_file(FilePurpose::add_clips).mode == ks::ui::FileDialogMode::add_inputs);
  const ks::desktop::FileChoice choice = project.chose_file("/data/more.bvh");
  CHECK_FALSE(choice.export_dance);
  CHECK(c.library.take_waiting() == std::vector<std::string>{"/data/more.bvh"});
  CHECK(project.dirty());

  project.ask_for_file(FilePurpose::export_bvh);
  CHECK_FALSE(project.chose_file((folder / "d.bvh").string()).export_dance);  // no dance
  CHECK_FALSE(project.export_dance({}).ok());
  fs::remove_all(folder);
}

TEST_CASE("a project with mirrored copies opens with them, keeps them, and a new one has none") {
  KS_REQUIRE_CMU();
  const fs::path folder = fresh_cache_folder("project_mirror");
  ks::test::Controllers c((folder / "recent.json").string());
  ks::Project p;
  p.library = {ks::test::cmu_bvh("01_01.bvh")};
  p.mirror = true;
  const std::string path = (folder / "mirrored.json").string();
  REQUIRE(ks::save_project(p, path).ok());
  c.project.open_project(path);
  CHECK(c.library.mirror());
  CHECK(c.library.analysis_view().mirror);
  REQUIRE(c.adopt());
  REQUIRE(c.library.job().result() != nullptr);
  CHECK(c.library.job().result()->clips.size() == 2);
  const std::span<const std::string> names = c.dance.clip_names();
  CHECK(std::vector<std::string>(names.begin(), names.end()) ==
        std::vector<std::string>{"01_01", "01_01 (mirror)"});
  c.project.end_frame(1.0);
  CHECK_FALSE(c.project.dirty());

  // The box turned off is a change, and the saved project says so.
  c.library.set_mirror(false);
  c.project.end_frame(2.0);
  CHECK(c.project.dirty());
  c.project.write_project(path);
  ks::Result<ks::Project> saved = ks::load_project(path);
  REQUIRE(saved.ok());
  CHECK_FALSE(saved->mirror);

  c.library.set_mirror(true);
  c.project.new_project();
  CHECK_FALSE(c.library.mirror());
  c.library.stop_analysis();
  fs::remove_all(folder);
}
