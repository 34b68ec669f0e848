// Atomic saves: a process killed with SIGKILL at random moments while saving a large file leaves
// either the old or the new complete file, never a torn one, and the temporary files of killed
// saves do not pile up (the next save removes them).

#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <random>

#include "core/base/atomic_file.h"
#include "tests/test_support.h"

using namespace ks;
namespace fs = std::filesystem;

namespace {

// A fresh empty folder for one test.
fs::path fresh_folder(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("ks_atomic_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Names in a folder other than `keep`.
std::vector<std::string> others(const fs::path& dir, const std::string& keep) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != keep) out.push_back(e.path().filename().string());
  return out;
}

// A large file whose every byte depends on `seed`, so any mix of two versions is detected.
std::string content(unsigned seed, size_t size) {
  std::string out(size, '\0');
  std::mt19937 rng(seed);
  for (char& c : out) c = static_cast<char>(rng());
  return out;
}

pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

}  // namespace

TEST_CASE("kill -9 at random moments of saving leaves the old or the new file, never torn") {
  const fs::path dir = fresh_folder("kill");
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
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      for (unsigned k = 0;; ++k)  // until killed; a failed save exits, which the parent sees
        if (!write_file_atomically(path, k % 2 == 0 ? a : b)) ::_exit(3);
    }
    ::usleep(static_cast<useconds_t>(delay(rng)));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    CHECK((WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL));  // killed, not failed

    const std::string now = test::read_text(path);
    if (now != before && now != a && now != b) ++torn;
    if (now != before) ++replaced;
    before = now;
    // At most the killed save's own temporary file remains: the one before it was removed by
    // this child's first save.
    const std::vector<std::string> left = others(dir, "project.json");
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
  CHECK(others(dir, "project.json").empty());
  fs::remove_all(dir);
}

TEST_CASE("a save removes temporary files of dead processes only, and only its own file's") {
  const fs::path dir = fresh_folder("stale");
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

TEST_CASE("a save into a missing folder is an error naming the file") {
  const fs::path dir = fresh_folder("missing");
  const std::string path = (dir / "no" / "file.json").string();
  const Status s = write_file_atomically(path, "x");
  REQUIRE(!s);
  CHECK(s.error().message.find(path) == 0);
  fs::remove_all(dir);
}
