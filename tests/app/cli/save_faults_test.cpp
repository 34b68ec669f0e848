// kinesphere-cli when its output cannot be saved: analyze -o, export -o (.glb, .bvh) and
// synth --project past `ulimit -f`, on a full disk, into a read-only, missing or file-blocked
// folder, or over a folder. Each exits 1 with one line on stderr naming the file and why, keeps
// the file that was there byte for byte and leaves no temporary file. A folder the analysis
// cannot be saved in is said before the analysis runs; a folder given as an input says so.

#include <doctest/doctest.h>

#include <filesystem>

#include "core/base/atomic_file.h"
#include "tests/app/cli/synth_fixtures.h"
#include "tests/fault_support.h"
#include "tests/test_support.h"

using namespace ks;
namespace fs = std::filesystem;

namespace {

const std::string kUlimit = "the file would be larger than this process may write (ulimit -f)";
const std::string kKept = " (the file on disk is unchanged)";

// A project holding one 10-transition dance of the CMU library, written by synth into `dir`.
std::string saving_project(const fs::path& dir) {
  const std::string project = (dir / "p.json").string();
  const test::CommandResult r =
      test::run_cli({"synth", test::cmu_library(), "--transitions", "10", "--seed", "5", "--name",
                     "solo", "--project", project});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  return project;
}

// Checks a refused save of `path`: exit 1, the one line `message`, the file's `old` bytes still
// there ("" when there was no file) and nothing else beside it in its folder but `others`.
void check_refused(const test::CommandResult& r, const std::string& path,
                   const std::string& message, const std::string& old,
                   const std::set<std::string>& others = {}) {
  CHECK(r.exit_code == 1);
  CHECK(r.err == message + "\n");
  if (old.empty()) {
    CHECK(!fs::is_regular_file(path));  // nothing there, or the folder in the way
  } else {
    CHECK(test::read_text(path) == old);
  }
  std::set<std::string> keep = others;
  keep.insert(fs::path(path).filename().string());
  CHECK(test::files_besides(fs::path(path).parent_path(), keep).empty());
}

// `kinesphere-cli ARGS` with the file size limit lowered to `bytes` (SIGXFSZ left to the CLI).
test::CommandResult run_cli_limited(rlim_t bytes, const std::vector<std::string>& args) {
  const test::ScopedFileSizeLimit limit(bytes, false);
  return test::run_cli(args);
}

const std::string kBoxing = test::cmu_bvh("Boxing_Toes.bvh");  // 28 KB analysed, warns on load

}  // namespace

TEST_CASE("cli-ulimit: analyze, export and synth --project past the size limit keep the old file") {
  KS_REQUIRE_CMU();
  const fs::path dir = test::fresh_folder("cli_ulimit");
  const std::string ksa = (dir / "lib.ksa").string();
  REQUIRE(test::run_cli({"analyze", kBoxing, "-o", ksa}).exit_code == 0);
  const std::string old_ksa = test::read_text(ksa);
  test::CommandResult r = run_cli_limited(
      40 << 10, {"analyze", test::cmu_bvh("01_01.bvh"), test::cmu_bvh("01_03.bvh"), "-o", ksa});
  check_refused(r, ksa, ksa + ": cannot save: " + kUlimit + kKept, old_ksa);

  const std::string project = saving_project(dir);
  for (const char* name : {"d.glb", "d.bvh"}) {
    const std::string out = (dir / name).string();
    REQUIRE(write_file_atomically(out, "the export before").ok());
    r = run_cli_limited(100 << 10, {"export", project, "-o", out});
    check_refused(r, out, out + ": cannot save: " + kUlimit + kKept, "the export before",
                  {"lib.ksa", "p.json", "d.glb"});
  }
  const std::string old_project = test::read_text(project);
  r = run_cli_limited(old_project.size() + 2048, {"synth", test::cmu_library(), "--transitions",
                                                  "40", "--name", "long", "--project", project});
  check_refused(r, project, project + ": cannot save: " + kUlimit + kKept, old_project,
                {"lib.ksa", "d.glb", "d.bvh"});
  fs::remove_all(dir);
}

TEST_CASE("cli-full-disk: analyze and export onto a full disk keep the old file") {
  KS_REQUIRE_CMU();
  test::ScopedTmpfs disk("cli_full", 48);
  KS_REQUIRE_MOUNT(disk);
  const std::string ksa = (disk.dir() / "lib.ksa").string();
  REQUIRE(test::run_cli({"analyze", kBoxing, "-o", ksa}).exit_code == 0);
  const std::string old_ksa = test::read_text(ksa);
  test::CommandResult r =
      test::run_cli({"analyze", test::cmu_bvh("01_01.bvh"), test::cmu_bvh("01_03.bvh"), "-o", ksa});
  check_refused(r, ksa, ksa + ": cannot save: the disk is full" + kKept, old_ksa);

  const fs::path elsewhere = test::fresh_folder("cli_full_project");
  const std::string project = saving_project(elsewhere);
  const std::string glb = (disk.dir() / "d.glb").string();
  r = test::run_cli({"export", project, "-o", glb});
  check_refused(r, glb, glb + ": cannot save: the disk is full", "", {"lib.ksa"});
  fs::remove_all(elsewhere);
}

TEST_CASE("cli-read-only: analyze says so before analysing, export and synth keep the old file") {
  KS_REQUIRE_CMU();
  test::ScopedTmpfs disk("cli_ro", 256);
  KS_REQUIRE_MOUNT(disk);
  const std::string project = saving_project(disk.dir());
  const std::string old_project = test::read_text(project);
  disk.make_read_only();
  const std::string ro = "the folder " + disk.dir().string() + " is on a read-only file system";
  const std::string ksa = (disk.dir() / "lib.ksa").string();
  // Up front: the load warning of this clip is not printed, so it was not read.
  test::CommandResult r = test::run_cli({"analyze", kBoxing, "-o", ksa});
  check_refused(r, ksa, ksa + ": cannot save: " + ro, "", {"p.json"});
  const std::string glb = (disk.dir() / "d.glb").string();
  r = test::run_cli({"export", project, "-o", glb});
  check_refused(r, glb, glb + ": cannot save: " + ro, "", {"p.json"});
  r = test::run_cli({"synth", test::cmu_library(), "--name", "more", "--project", project});
  check_refused(r, project, project + ": cannot save: " + ro + kKept, old_project);
}

TEST_CASE("cli-places: a missing folder, a file for a folder, a folder for a file, in and out") {
  KS_REQUIRE_CMU();
  const fs::path dir = test::fresh_folder("cli_places");
  const std::string project = saving_project(dir);
  std::ofstream(dir / "plain") << "x";
  fs::create_directories(dir / "folder.ksa");
  fs::create_directories(dir / "folder.glb");
  const std::set<std::string> there = {"p.json", "plain", "folder.ksa", "folder.glb"};
  const std::string missing = (dir / "absent").string(), plain = (dir / "plain").string();
  for (const char* name : {"lib.ksa", "folder.ksa"}) {
    const bool folder = std::string(name) == "folder.ksa";
    for (const std::string& out :
         folder ? std::vector<std::string>{(dir / name).string()}
                : std::vector<std::string>{missing + "/" + name, plain + "/" + name}) {
      CAPTURE(out);
      const std::string why = folder                   ? "it is a folder"
                              : out.find(missing) == 0 ? "the folder " + missing + " does not exist"
                                                       : "the folder " + plain + " is not a folder";
      check_refused(test::run_cli({"analyze", kBoxing, "-o", out}), out,
                    out + ": cannot save: " + why, "", folder ? there : std::set<std::string>{});
    }
  }
  const std::string glb = (dir / "folder.glb").string();
  check_refused(test::run_cli({"export", project, "-o", glb}), glb,
                glb + ": cannot save: it is a folder", "", there);
  const std::string in_missing = missing + "/p.json";
  check_refused(test::run_cli({"synth", test::cmu_library(), "--project", in_missing}), in_missing,
                in_missing + ": cannot save: the folder " + missing + " does not exist", "");
  // A folder given where a file is read.
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"export", (dir / "folder.ksa").string(), "-o",
                                 (dir / "x.glb").string()},
        std::vector<std::string>{"graph", (dir / "folder.ksa").string()},
        std::vector<std::string>{"export", project, "--library", (dir / "folder.ksa").string(),
                                 "-o", (dir / "x.glb").string()}}) {
    const test::CommandResult r = test::run_cli(args);
    CHECK(r.exit_code == 1);
    CHECK(r.err == (dir / "folder.ksa").string() + ": is a folder, not a file\n");
  }
  CHECK(test::files_besides(dir, there).empty());
  fs::remove_all(dir);
}
