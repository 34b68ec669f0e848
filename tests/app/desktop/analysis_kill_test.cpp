// The desktop program killed with SIGKILL at random moments of its background analysis, saving
// into its analysis cache folder: the saved analysis is never a partial file, and the next start
// neither uses nor trips over what a killed save left (it loads the whole file, or analyses again
// when there is none, and removes the killed saves' temporary files).

#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <random>

#include "app/desktop/analysis_cache_location.h"
#include "app/desktop/analysis_job.h"
#include "core/base/atomic_file.h"
#include "core/jobs/thread_pool.h"
#include "tests/fault_support.h"
#include "tests/test_support.h"

using ks::desktop::AnalysisJob;
using ks::desktop::AnalysisRequest;
using ks::desktop::AnalysisState;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string>& kill_library() {
  static const std::vector<std::string> files = {ks::test::cmu_bvh("01_01.bvh"),
                                                 ks::test::cmu_bvh("01_03.bvh"),
                                                 ks::test::cmu_bvh("Boxing_Toes.bvh")};
  return files;
}

// A forked copy of the program that analyses the library into `cache` and saves it (again and
// again when `forever`, as Run without the cache does) until it is killed. It runs on a pool of
// its own: the shared pool's threads were not forked with it.
pid_t analysing_child(const fs::path& cache, bool forever) {
  return ks::test::start_child([&] {
    ks::ThreadPool pool(1);
    do {
      AnalysisJob job;
      AnalysisRequest r;
      r.inputs = kill_library();
      r.cache_folder = cache.string();
      r.use_cache = false;
      r.options.pool = &pool;
      job.start(r);
      if (!job.wait(600.0) || job.state() != AnalysisState::finished) return 3;
    } while (forever);
    return 0;
  });
}

// Whether the save of the run `child` into `cache` (of the file `name`) left its temporary file.
bool own_temporary(const fs::path& cache, const std::string& name, pid_t child) {
  const std::string own = name + ".tmp-" + std::to_string(child) + "-";
  for (const std::string& f : ks::test::files_besides(cache, {name}))
    if (f.rfind(own, 0) == 0) return true;
  return false;
}

// Waits until the run `child` is saving (its temporary file is there).
void wait_for_save(const fs::path& cache, const std::string& name, pid_t child) {
  ks::test::wait_until([&] { return own_temporary(cache, name, child); }, 60);
}

// The next start of the program on `cache`: a run that may use the saved analysis.
void next_start(AnalysisJob& job, const fs::path& cache) {
  AnalysisRequest r;
  r.inputs = kill_library();
  r.cache_folder = cache.string();
  job.start(r);
  REQUIRE(job.wait(600.0));
  REQUIRE_MESSAGE(job.state() == AnalysisState::finished, job.message());
}

}  // namespace

TEST_CASE("kill -9 during the desktop analysis: the next start neither uses nor trips over it") {
  KS_REQUIRE_CMU();
  const fs::path cache = ks::test::fresh_folder("desktop_kill_cache");
  const std::string file = ks::desktop::analysis_cache_file(
      cache.string(), ks::analysis_key(ks::make_recipe(kill_library(), {})));
  const std::string name = fs::path(file).filename().string();
  // One whole run, timed: the kills are spread over about that long.
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  ::waitpid(analysing_child(cache, false), &status, 0);
  REQUIRE((WIFEXITED(status) && WEXITSTATUS(status) == 0));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string whole = ks::test::read_text(file);
  REQUIRE(!whole.empty());

  std::mt19937 rng(20261219);
  std::uniform_real_distribution<double> delay(0.0, 1.5 * seconds);
  int mid_save = 0, partial = 0;
  for (int i = 0; i < 12; ++i) {
    if (i >= 6) fs::remove(file);  // half the runs start without a saved analysis, as a first
    const pid_t child = analysing_child(cache, true);
    if (i % 2 == 0) {
      wait_for_save(cache, name, child);
    } else {
      ::usleep(static_cast<useconds_t>(delay(rng) * 1e6));
    }
    CHECK(ks::test::kill_child(child));
    if (own_temporary(cache, name, child)) ++mid_save;  // a save killed midway leaves it
    if (fs::exists(file) && ks::test::read_text(file) != whole) ++partial;
  }
  MESSAGE("12 kills of the desktop analysis (" << seconds << " s a run): " << mid_save
                                               << " mid-save");
  CHECK(partial == 0);
  CHECK(mid_save > 0);

  // The next start after a save killed midway, with the whole saved analysis there (it is
  // loaded) and without (the library is analysed again): nothing of the killed save remains.
  for (const bool saved : {true, false}) {
    CAPTURE(saved);
    // The child saves again and again, so without a saved analysis the kill must come during
    // its first save: tried again when that save ended before the test saw it.
    bool caught = false;
    for (int attempt = 0; attempt < 10 && !caught; ++attempt) {
      if (saved) {
        REQUIRE(ks::write_file_atomically(file, whole).ok());
      } else {
        fs::remove(file);
      }
      const pid_t child = analysing_child(cache, true);
      ks::test::wait_until(
          [&] { return own_temporary(cache, name, child) || (!saved && fs::exists(file)); }, 60);
      CHECK(ks::test::kill_child(child));
      caught = own_temporary(cache, name, child) && (saved || !fs::exists(file));
    }
    REQUIRE(caught);
    AnalysisJob job;
    next_start(job, cache);
    CHECK(job.from_cache() == saved);
    CHECK(job.cache_note().empty());
    CHECK(ks::test::read_text(file) == whole);
    CHECK(ks::test::files_besides(cache, {name}).empty());
  }
  fs::remove_all(cache);
}
