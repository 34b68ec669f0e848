// Reopening a project in the desktop program after its inputs changed, and opening hostile
// projects: a dance whose analysis went stale (a BVH deleted, renamed or edited since) is not
// restored onto other clips but the stale message says why; a dance naming clips the analysis
// lacks is refused with a message; a project reading files outside its folder says so.

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "core/io/analysis_cache.h"
#include "core/io/project_file.h"
#include "tests/app/desktop/controllers_fixture.h"
#include "tests/fault_support.h"
#include "tests/test_support.h"

namespace fs = std::filesystem;

namespace {

// A folder with a.bvh and b.bvh (copies of CMU 01_01, 688 frames at 30 fps, and 01_03, 1128),
// their analysis lib.ksa, and p.json: that library and the dance "dance", one segment of clip 0
// that would fit clip b as well, so a library that lost a.bvh would take it silently.
struct ReopenFolder {
  fs::path dir;
  std::string a, b, ksa, project;
  ks::Composition dance;
};

ReopenFolder reopen_folder(const std::string& name) {
  ReopenFolder f;
  f.dir = ks::test::fresh_folder(name);
  ::setenv("XDG_CACHE_HOME", f.dir.c_str(), 1);  // where an unsaved session would autosave
  f.a = (f.dir / "a.bvh").string();
  f.b = (f.dir / "b.bvh").string();
  fs::copy_file(ks::test::cmu_bvh("01_01.bvh"), f.a);
  fs::copy_file(ks::test::cmu_bvh("01_03.bvh"), f.b);
  f.ksa = (f.dir / "lib.ksa").string();
  const ks::AnalysisRecipe recipe = ks::make_recipe({f.a, f.b}, {});
  ks::Result<ks::LibraryAnalysis> analysis = ks::analyze_library({f.a, f.b}, {});
  REQUIRE(analysis.ok());
  REQUIRE(ks::save_analysis(f.ksa, *analysis, recipe, ks::analysis_key(recipe)).ok());
  ks::Project p;
  p.library = {f.a, f.b};
  p.analysis = f.ksa;
  f.dance.segments = {{0, 10, 400}};
  p.compositions = {{"dance", f.dance, {}, {}}};
  f.project = (f.dir / "p.json").string();
  REQUIRE(ks::save_project(p, f.project).ok());
  return f;
}

// Opens `f`'s project in a fresh session and waits for its dance; the session's dance.
ks::Composition reopened(ks::test::Controllers& c, const ReopenFolder& f) {
  c.project.open_project(f.project, false);
  REQUIRE(c.adopt());
  return c.dance.composer().composition();
}

}  // namespace

TEST_CASE("reopen: a dance whose analysis went stale is not restored, and the message says why") {
  KS_REQUIRE_CMU();
  const ReopenFolder f = reopen_folder("reopen_stale");
  {  // Unchanged: the dance comes back.
    ks::test::Controllers c;
    CHECK(reopened(c, f) == f.dance);
    CHECK(c.dance.dance_message().empty());
  }
  const std::string stale = "The project's dance was not restored: " + f.ksa +
                            ": stale analysis: its BVH files or folders changed since it was "
                            "made (run analyze again)";
  fs::rename(f.a, f.dir / "moved.bvh");
  {  // a.bvh gone: the library is b alone, whose clip 0 the dance must not play.
    ks::test::Controllers c;
    CHECK(reopened(c, f) != f.dance);
    CHECK(c.dance.dance_message() ==
          stale + "; its input " + f.a + " is gone (moved, renamed or deleted?)");
  }
  fs::rename(f.dir / "moved.bvh", f.a);
  std::ofstream(f.a, std::ios::app) << "\n";  // edited: other bytes, the same frames
  {
    ks::test::Controllers c;
    CHECK(reopened(c, f) != f.dance);
    CHECK(c.dance.dance_message() == stale);
  }
  fs::remove_all(f.dir);
}

TEST_CASE("reopen: a dance naming a clip the analysis lacks is refused with a message") {
  KS_REQUIRE_CMU();
  const ReopenFolder f = reopen_folder("reopen_unknown_clip");
  ks::Result<ks::Project> p = ks::load_project(f.project);
  REQUIRE(p.ok());
  p->compositions[0].composition.segments[0].clip = 5;
  REQUIRE(ks::save_project(*p, f.project).ok());
  ks::test::Controllers c;
  CHECK(reopened(c, f).segments.at(0).clip != 5);
  CHECK(c.dance.dance_message() ==
        "The project's dance does not fit its library: composition: segment 0 names clip 5, but "
        "there are 2 clips");
  fs::remove_all(f.dir);
}

TEST_CASE("reopen: a project reading files outside its folder says so in the menu bar") {
  KS_REQUIRE_CMU();
  const ReopenFolder f = reopen_folder("reopen_outside");
  fs::create_directories(f.dir / "inner");
  const std::string inner = (f.dir / "inner" / "p.json").string();
  std::ofstream(inner) << R"({"version": 2, "library": ["../a.bvh", "../b.bvh"]})";
  ks::test::Controllers c;
  c.project.open_project(inner, false);
  const ks::ui::MainMenuView menu = c.project.menu_view(false);
  REQUIRE(menu.status != nullptr);
  CHECK(*menu.status == "This project names 2 paths outside its folder: " + inner +
                            ": /library/0: ../a.bvh leads out of the project's folder, to " + f.a +
                            " (and 1 more, listed on stderr)");
  CHECK_FALSE(menu.status_failed);
  REQUIRE(c.adopt());
  CHECK(c.dance.clip_names().size() == 2);  // read all the same
  fs::remove_all(f.dir);
}
