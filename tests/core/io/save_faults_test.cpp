// Every file the product saves — a project, an analysis cache (.ksa), a .glb and a BVH export —
// under a save that cannot finish: past the file size limit (ulimit -f), on a full disk (a small
// tmpfs), into a read-only, missing or file-blocked folder, or over a folder. Each gives one line
// naming the file and why, keeps the file saved before byte for byte, and leaves no temporary
// file. Reading a folder or a missing file in each format says so too.

#include <doctest/doctest.h>

#include <filesystem>
#include <functional>

#include "core/io/analysis_cache.h"
#include "core/io/gltf_export.h"
#include "core/io/project_file.h"
#include "core/motion/bvh.h"
#include "core/motion/clip_loader.h"
#include "tests/fault_support.h"
#include "tests/test_support.h"

using namespace ks;
namespace fs = std::filesystem;

namespace {

// One kind of file: its name, and the saves of a small earlier version and of a large new one.
struct SavedFile {
  std::string name;
  std::function<Status(const std::string&)> save_small, save_large;
};

// The CMU clip 01_01 at 30 fps, loaded once.
const Clip& cmu_clip() {
  static const Clip clip = [] {
    Result<LoadedClip> loaded = load_clip(test::cmu_bvh("01_01.bvh"), {});
    REQUIRE(loaded.ok());
    return loaded->clip;
  }();
  return clip;
}

// The first two frames of `clip`.
Clip two_frames(const Clip& clip) {
  Clip c = clip;
  c.frame_count = 2;
  const size_t values = static_cast<size_t>(clip.joint_count()) * 2;
  c.rotations.resize(values);
  c.translations.resize(values);
  return c;
}

// A project with a dance of `cuts` cuts, kept `undo` times in its history.
Project project_of(int cuts, int undo) {
  Project p;
  p.library = {"/data/a.bvh"};
  Composition c;
  for (int k = 0; k <= cuts; ++k) {
    c.segments.push_back({0, 100 * k, 100 * k + 50});
    if (k < cuts) c.transitions.push_back({-1, 0, 100 * k + 50, 0, 100 * k + 99, 0, 0, 0, 0.5});
  }
  p.compositions.push_back({"dance", c, std::vector<Composition>(undo, c), {}});
  return p;
}

// An analysis of `inputs` saved at `path` with its recipe and key.
Status save_analysis_of(const std::vector<std::string>& inputs, const std::string& path) {
  const AnalysisRecipe recipe = make_recipe(inputs, {});
  Result<LibraryAnalysis> a = analyze_library(inputs, {});
  REQUIRE(a.ok());
  return save_analysis(path, *a, recipe, analysis_key(recipe));
}

// The four kinds of file, the small version a few KiB, the large one over 60 KiB.
std::vector<SavedFile> saved_files() {
  return {
      {"project.json", [](auto& p) { return save_project(project_of(2, 0), p); },
       [](auto& p) { return save_project(project_of(40, 30), p); }},
      {"library.ksa",
       [](auto& p) { return save_analysis_of({test::cmu_bvh("Boxing_Toes.bvh")}, p); },
       [](auto& p) {
         return save_analysis_of({test::cmu_bvh("01_01.bvh"), test::cmu_bvh("01_03.bvh")}, p);
       }},
      {"dance.glb",
       [](auto& p) {
         return save_glb(two_frames(cmu_clip()), p, {false, {}, {}});
       },
       [](auto& p) { return save_glb(cmu_clip(), p); }},
      {"dance.bvh", [](auto& p) { return save_bvh(two_frames(cmu_clip()), p); },
       [](auto& p) { return save_bvh(cmu_clip(), p); }},
  };
}

// Saves the small version of `f` at `path`; its bytes.
std::string save_old(const SavedFile& f, const std::string& path) {
  const Status s = f.save_small(path);
  REQUIRE_MESSAGE(s.ok(), (s.ok() ? "" : s.error().message));
  const std::string old = test::read_text(path);
  REQUIRE(old.size() < 28 << 10);
  return old;
}

// Checks a failed save of the large version of `f` over the old one at `path`.
void check_refused(const Status& s, const std::string& path, const std::string& why,
                   const std::string& old) {
  REQUIRE(!s);
  CHECK(s.error().message == path + ": cannot save: " + why + " (the file on disk is unchanged)");
  CHECK(test::read_text(path) == old);
  CHECK(test::files_besides(fs::path(path).parent_path(), {fs::path(path).filename()}).empty());
}

// Saves the small version of each file on a tmpfs of `kib` KiB, then the large one onto the
// full disk or, `read_only`, after the tmpfs was made read-only; checks each is refused.
void check_on_tmpfs(const std::string& tag, int kib, bool read_only) {
  for (const SavedFile& f : saved_files()) {
    CAPTURE(f.name);
    test::ScopedTmpfs disk(tag + f.name, kib);
    KS_REQUIRE_MOUNT(disk);
    const std::string path = (disk.dir() / f.name).string();
    const std::string old = save_old(f, path);
    if (read_only) disk.make_read_only();
    const std::string why =
        read_only ? "the folder " + disk.dir().string() + " is on a read-only file system"
                  : "the disk is full";
    check_refused(f.save_large(path), path, why, old);
  }
}

}  // namespace

TEST_CASE("past the file size limit, a project, a cache and exports keep the file saved before") {
  KS_REQUIRE_CMU();
  for (const SavedFile& f : saved_files()) {
    CAPTURE(f.name);
    const fs::path dir = test::fresh_folder("fsize_" + f.name);
    const std::string path = (dir / f.name).string();
    const std::string old = save_old(f, path);
    Status s = Ok{};
    {
      const test::ScopedFileSizeLimit limit(32 << 10, true);
      s = f.save_large(path);
    }
    check_refused(s, path, "the file would be larger than this process may write (ulimit -f)", old);
    REQUIRE(f.save_large(path).ok());  // the limit alone stopped it
    CHECK(test::read_text(path).size() > 60 << 10);
    fs::remove_all(dir);
  }
}

TEST_CASE("on a full disk, a project, a cache and exports keep the file saved before") {
  KS_REQUIRE_CMU();
  check_on_tmpfs("full_", 48, false);
}

TEST_CASE("into a read-only folder, a project, a cache and exports keep the file saved before") {
  KS_REQUIRE_CMU();
  check_on_tmpfs("ro_", 64, true);
}

TEST_CASE("into a missing folder, under a file or over a folder, every save says which") {
  KS_REQUIRE_CMU();
  const fs::path dir = test::fresh_folder("save_places");
  std::ofstream(dir / "plain") << "x";
  for (const SavedFile& f : saved_files()) {
    CAPTURE(f.name);
    const std::string missing = (dir / "absent" / f.name).string();
    Status s = f.save_small(missing);
    REQUIRE(!s);
    CHECK(s.error().message ==
          missing + ": cannot save: the folder " + (dir / "absent").string() + " does not exist");
    const std::string under_file = (dir / "plain" / f.name).string();
    s = f.save_small(under_file);
    REQUIRE(!s);
    CHECK(s.error().message == under_file + ": cannot save: the folder " +
                                   (dir / "plain").string() + " is not a folder");
    fs::create_directories(dir / f.name);
    s = f.save_small((dir / f.name).string());
    REQUIRE(!s);
    CHECK(s.error().message == (dir / f.name).string() + ": cannot save: it is a folder");
  }
  CHECK(test::files_besides(dir, {"plain", "project.json", "library.ksa", "dance.glb", "dance.bvh"})
            .empty());
  fs::remove_all(dir);
}

TEST_CASE("reading a folder or a missing file as a project, a cache or a BVH says so") {
  const fs::path dir = test::fresh_folder("read_places");
  fs::create_directories(dir / "folder.json");
  const std::string folder = (dir / "folder.json").string();
  const std::string missing = (dir / "absent.json").string();
  for (const std::string& path : {folder, missing}) {
    CAPTURE(path);
    const std::string why = path == folder ? ": is a folder, not a file" : ": no such file";
    Result<Project> p = load_project(path);
    REQUIRE(!p);
    CHECK(p.error().message == path + why);
    Result<CachedAnalysis> a = load_analysis(path);
    REQUIRE(!a);
    CHECK(a.error().message == path + why);
    Result<BvhData> b = read_bvh(path);
    REQUIRE(!b);
    CHECK(b.error().message == path + why);
  }
  fs::remove_all(dir);
}
