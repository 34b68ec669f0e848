// Atomic saves: a process killed with SIGKILL at random moments while saving a large file leaves
// either the old or the new complete file, never a torn one; the temporary files of killed saves
// do not pile up (the next save removes them); and a save that fails (missing or read-only folder,
// a folder in the way, the file size limit, a full disk) keeps the old file, leaves nothing behind
// and says why in one line.

#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <random>

#include "core/base/atomic_file.h"
#include "tests/fault_support.h"
#include "tests/test_support.h"

using namespace ks;
namespace fs = std::filesystem;

namespace {

// A large file whose every byte depends on `seed`, so any mix of two versions is detected.
std::string content(unsigned seed, size_t size) {
  std::string out(size, '\0');
  std::mt19937 rng(seed);
  for (char& c : out) c = static_cast<char>(rng());
  return out;
}

pid_t dead_pid() {
  const pid_t child = test::start_child([] { return 0; });
  ::waitpid(child, nullptr, 0);
  return child;
}

}  // namespace

TEST_CASE("kill -9 at random moments of saving leaves the old or the new file, never torn") {
  const fs::path dir = test::fresh_folder("kill");
  const std::string path = (dir / "project.json").string();
  const size_t size = 4u << 20;
  REQUIRE(write_file_atomically(path, content(0, size)).ok());

  // Kill times are spread over about four saves, measured here, so they land before, during
  // and after the rename on a fast disk as on a slow one.
  const std::string probe = content(1, size);
  const auto start = std::chrono::steady_clock::now();
  REQUIRE(write_file_atomically(path, probe).ok());
  const double save_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> delay(0.0, 4 * save_us + 2000);

  int torn = 0, mid_save = 0, replaced = 0, piled_up = 0;
  std::string before = probe;
  for (int i = 0; i < 50; ++i) {
    // Each child saves its own two versions in turn, so the file after the kill must be the one
    // before it or one of those two, complete.
    const std::string a = content(2 * i + 2, size), b = content(2 * i + 3, size);
    const pid_t child = test::start_child([&] {
      for (unsigned k = 0;; ++k)  // until killed; a failed save exits, which the parent sees
        if (!write_file_atomically(path, k % 2 == 0 ? a : b)) return 3;
    });
    ::usleep(static_cast<useconds_t>(delay(rng)));
    CHECK(test::kill_child(child));  // killed, not failed

    const std::string now = test::read_text(path);
    if (now != before && now != a && now != b) ++torn;
    if (now != before) ++replaced;
    before = now;
    // At most the killed save's own temporary file remains: the one before it was removed by
    // this child's first save.
    const std::vector<std::string> left = test::files_besides(dir, {"project.json"});
    if (left.size() > 1) ++piled_up;
    if (left.size() == 1) ++mid_save;
  }
  MESSAGE("50 kills: " << mid_save << " mid-save, " << replaced
                       << " after at least one complete save; one save takes " << save_us / 1000
                       << " ms");
  CHECK(torn == 0);
  CHECK(piled_up == 0);
  CHECK(mid_save > 0);  // the test did hit saves in flight
  CHECK(replaced > 0);  // and saves that completed

  // The next save removes the last killed save's temporary file.
  REQUIRE(write_file_atomically(path, content(3, size)).ok());
  CHECK(test::files_besides(dir, {"project.json"}).empty());
  fs::remove_all(dir);
}

TEST_CASE("a save removes temporary files of dead processes only, and only its own file's") {
  const fs::path dir = test::fresh_folder("stale");
  const std::string path = (dir / "a.ksp").string();
  const std::string dead = "a.ksp.tmp-" + std::to_string(dead_pid());
  const std::vector<std::string> kept = {
      "a.ksp.tmp-1",                               // init is alive: its save may be in flight
      "a.ksp.tmp-" + std::to_string(::getppid()),  // so is our parent
      "a.ksp.tmp-12ab",                            // not a pid
      "b.ksp.tmp-" + std::to_string(dead_pid()),   // another file's
      "a.ksp.tmp-"};                               // no pid at all
  for (const std::string& name : kept) std::ofstream(dir / name) << "x";
  std::ofstream(dir / dead) << "x";
  REQUIRE(write_file_atomically(path, "saved").ok());
  CHECK(test::read_text(path) == "saved");
  CHECK(!fs::exists(dir / dead));
  for (const std::string& name : kept) {
    CAPTURE(name);
    CHECK(fs::exists(dir / name));
  }
  fs::remove_all(dir);
}

TEST_CASE("a save into a missing folder, over a folder or under a file says so in one line") {
  const fs::path dir = test::fresh_folder("missing");
  const std::string missing = (dir / "no" / "file.json").string();
  Status s = write_file_atomically(missing, "x");
  REQUIRE(!s);
  CHECK(s.error().message ==
        missing + ": cannot save: the folder " + (dir / "no").string() + " does not exist");
  fs::create_directories(dir / "folder");
  const std::string folder = (dir / "folder").string();
  s = write_file_atomically(folder, "x");
  REQUIRE(!s);
  CHECK(s.error().message == folder + ": cannot save: it is a folder");
  CHECK(fs::is_directory(folder));
  std::ofstream(dir / "plain") << "x";
  const std::string under_file = (dir / "plain" / "file.json").string();
  s = write_file_atomically(under_file, "x");
  REQUIRE(!s);
  CHECK(s.error().message ==
        under_file + ": cannot save: the folder " + (dir / "plain").string() + " is not a folder");
  CHECK(test::files_besides(dir, {"folder", "plain"}).empty());
  // A folder that exists but takes no files (procfs) is not called missing.
  s = write_file_atomically("/proc/file.json", "x");
  REQUIRE(!s);
  CHECK(s.error().message == "/proc/file.json: cannot save: the folder /proc takes no new files");
  fs::remove_all(dir);
}

TEST_CASE("a save past the file size limit keeps the old file and leaves no temporary file") {
  const fs::path dir = test::fresh_folder("fsize");
  const std::string path = (dir / "big.ksa").string();
  const std::string old = content(4, 5000);
  REQUIRE(write_file_atomically(path, old).ok());
  Status s = Ok{};
  {
    const test::ScopedFileSizeLimit limit(64 << 10, true);
    s = write_file_atomically(path, content(5, 200 << 10));
  }
  REQUIRE(!s);
  CHECK(s.error().message == path +
                                 ": cannot save: the file would be larger than this process may "
                                 "write (ulimit -f) (the file on disk is unchanged)");
  CHECK(test::read_text(path) == old);
  CHECK(test::files_besides(dir, {"big.ksa"}).empty());
  // A first save (nothing on disk before) does not claim to keep anything.
  const std::string fresh = (dir / "new.ksa").string();
  {
    const test::ScopedFileSizeLimit limit(64 << 10, true);
    s = write_file_atomically(fresh, content(6, 200 << 10));
  }
  REQUIRE(!s);
  CHECK(s.error().message ==
        fresh + ": cannot save: the file would be larger than this process may write (ulimit -f)");
  CHECK(!fs::exists(fresh));
  CHECK(test::files_besides(dir, {"big.ksa"}).empty());
  fs::remove_all(dir);
}

TEST_CASE("a program that asks for it gets an error past the file size limit, not SIGXFSZ") {
  const fs::path dir = test::fresh_folder("sigxfsz");
  const std::string path = (dir / "out.glb").string();
  // In a child, so the limit and the signal's disposition stay there.
  auto save_limited = [&](bool ask) {
    return test::start_child([&] {
      if (ask) report_file_size_limit_as_error();
      const rlimit limit{16 << 10, RLIM_INFINITY};
      if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) return 4;
      const Status s = write_file_atomically(path, content(7, 100 << 10));
      return s ? 0 : s.error().message.find("ulimit -f") != std::string::npos ? 3 : 5;
    });
  };
  int status = 0;
  ::waitpid(save_limited(true), &status, 0);
  CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 3));
  CHECK(test::files_besides(dir, {}).empty());
  // Without asking, the kernel's default: the signal kills the program mid-save.
  ::waitpid(save_limited(false), &status, 0);
  CHECK((WIFSIGNALED(status) && WTERMSIG(status) == SIGXFSZ));
  fs::remove_all(dir);
}

TEST_CASE("a save to a full disk keeps the old file and leaves no temporary file") {
  test::ScopedTmpfs disk("atomic_full", 64);
  KS_REQUIRE_MOUNT(disk);
  const std::string path = (disk.dir() / "project.json").string();
  const std::string old = content(8, 8 << 10);
  REQUIRE(write_file_atomically(path, old).ok());
  const Status s = write_file_atomically(path, content(9, 100 << 10));
  REQUIRE(!s);
  CHECK(s.error().message ==
        path + ": cannot save: the disk is full (the file on disk is unchanged)");
  CHECK(test::read_text(path) == old);
  CHECK(test::files_besides(disk.dir(), {"project.json"}).empty());
  // The space the failed save took is free again: a save that fits succeeds.
  CHECK(write_file_atomically(path, content(10, 40 << 10)).ok());
}

TEST_CASE("a save into a read-only folder keeps the old file and says why") {
  if (::geteuid() != 0) {  // permissions stop all but root
    const fs::path dir = test::fresh_folder("atomic_ro");
    const std::string path = (dir / "project.json").string();
    REQUIRE(write_file_atomically(path, "old").ok());
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
    const Status s = write_file_atomically(path, "new");
    fs::permissions(dir, fs::perms::owner_all);
    REQUIRE(!s);
    CHECK(s.error().message == path + ": cannot save: no permission to write in the folder " +
                                   dir.string() + " (the file on disk is unchanged)");
    CHECK(test::read_text(path) == "old");
    fs::remove_all(dir);
  }
  // Root writes anywhere permissions say no: a read-only file system stops it.
  test::ScopedTmpfs disk("atomic_ro_mount", 64);
  KS_REQUIRE_MOUNT(disk);
  const std::string path = (disk.dir() / "project.json").string();
  REQUIRE(write_file_atomically(path, "old").ok());
  disk.make_read_only();
  const Status s = write_file_atomically(path, "new");
  REQUIRE(!s);
  CHECK(s.error().message == path + ": cannot save: the folder " + disk.dir().string() +
                                 " is on a read-only file system (the file on disk is unchanged)");
  CHECK(test::read_text(path) == "old");
  CHECK(test::files_besides(disk.dir(), {"project.json"}).empty());
}

TEST_CASE("check_can_save refuses up front what a save would refuse, in the same words") {
  const fs::path dir = test::fresh_folder("can_save");
  std::ofstream(dir / "plain") << "x";
  fs::create_directories(dir / "folder");
  std::vector<std::string> refused = {(dir / "no" / "a.ksa").string(), (dir / "folder").string(),
                                      (dir / "plain" / "a.ksa").string()};
  test::ScopedTmpfs disk("can_save_ro", 64);
  if (disk.ok()) {
    std::ofstream(disk.dir() / "old.ksa") << "x";
    disk.make_read_only();
    refused.push_back((disk.dir() / "old.ksa").string());
    refused.push_back((disk.dir() / "new.ksa").string());
  } else {
    MESSAGE("the read-only cases are skipped: " << disk.why_not());
  }
  for (const std::string& path : refused) {
    CAPTURE(path);
    const Status up_front = check_can_save(path);
    REQUIRE(!up_front);
    const Status saving = write_file_atomically(path, "x");
    REQUIRE(!saving);
    CHECK(up_front.error().message == saving.error().message);
  }
  CHECK(check_can_save((dir / "a.ksa").string()).ok());
  CHECK(check_can_save((dir / "plain").string()).ok());  // a file is replaced
  CHECK(test::files_besides(dir, {"plain", "folder"}).empty());
  fs::remove_all(dir);
}
