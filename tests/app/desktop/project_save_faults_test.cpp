// The desktop program's saves that cannot finish: a project saved onto a full disk or into a
// read-only folder, and an autosave there, show why in the menu bar (in red), keep the file saved
// before byte for byte, leave no temporary file, and the session stays unsaved.

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "tests/app/desktop/controllers_fixture.h"
#include "tests/fault_support.h"
#include "tests/test_support.h"

namespace fs = std::filesystem;

namespace {

// The menu bar's message, and whether it is a failure.
std::pair<std::string, bool> menu_status(const ks::desktop::ProjectController& project) {
  const ks::ui::MainMenuView menu = project.menu_view(false);
  return {menu.status ? *menu.status : "", menu.status_failed};
}

}  // namespace

TEST_CASE("desktop-save: a project or autosave that cannot be saved says why and keeps the old") {
  ks::test::ScopedTmpfs disk("desktop_save", 64);
  KS_REQUIRE_MOUNT(disk);
  ::setenv("XDG_CACHE_HOME", disk.dir().c_str(), 1);
  ks::test::Controllers c;
  ks::desktop::ProjectController& project = c.project;
  project.end_frame(0.0);
  c.dance.settings().seed = 20;
  project.end_frame(1.0);
  const std::string path = (disk.dir() / "duet.json").string();
  project.write_project(path);
  REQUIRE_FALSE(project.dirty());
  const std::string old = ks::test::read_text(path);
  c.dance.settings().seed = 21;
  project.end_frame(2.0);
  REQUIRE(project.dirty());

  disk.fill("filler");
  project.write_project(path);
  CHECK(menu_status(project) ==
        std::pair{path + ": cannot save: the disk is full (the file on disk is unchanged)", true});
  CHECK(project.dirty());
  CHECK(ks::test::read_text(path) == old);
  CHECK(ks::test::files_besides(disk.dir(), {"duet.json", "filler"}).empty());

  fs::remove(disk.dir() / "filler");
  disk.make_read_only();
  const std::string ro = "the folder " + disk.dir().string() + " is on a read-only file system";
  project.write_project(path);
  CHECK(menu_status(project) ==
        std::pair{path + ": cannot save: " + ro + " (the file on disk is unchanged)", true});
  CHECK(project.dirty());
  // The autosave is due (changes, and 30 s since the last): its failure is shown too.
  project.end_frame(100.0);
  const std::string autosave = (disk.dir() / "duet.autosave.json").string();
  CHECK(menu_status(project) ==
        std::pair{"Autosave failed: " + autosave + ": cannot save: " + ro, true});
  CHECK(ks::test::read_text(path) == old);
  CHECK(ks::test::files_besides(disk.dir(), {"duet.json"}).empty());
  c.library.stop_analysis();
}
