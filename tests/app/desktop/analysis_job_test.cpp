// The desktop program's background analysis: a run finishes and is saved, the next run of the
// same library loads the saved file, a corrupt saved file is reported and rebuilt, cancelling
// and closing end a run promptly, bad libraries fail with a message instead of a result, and
// the panel and the log line read the job as it is.

#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "app/desktop/analysis_job.h"
#include "app/desktop/analysis_view.h"

using ks::desktop::AnalysisJob;
using ks::desktop::AnalysisRequest;
using ks::desktop::AnalysisState;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kSmallClip = std::string(KS_CMU_BVH) + "/Boxing_Toes.bvh";

// A fresh, empty cache folder for one test.
fs::path empty_cache(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("ks_analysis_job_test_" + name);
  fs::remove_all(folder);
  return folder;
}

AnalysisRequest request(std::vector<std::string> inputs, const fs::path& cache) {
  AnalysisRequest r;
  r.inputs = std::move(inputs);
  r.cache_folder = cache.string();
  return r;
}

// Enough clips that the analysis is still going when a test stops it.
std::vector<std::string> larger_library() {
  return std::vector<std::string>(4, KS_CMU_BVH);
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Waits until the run has begun analysing files (not just looking for a saved analysis).
bool wait_until_loading(const AnalysisJob& job) {
  const auto start = Clock::now();
  while (job.progress().load.done.load() == 0 && seconds_since(start) < 60.0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return job.progress().load.done.load() > 0;
}

size_t ksa_files(const fs::path& folder) {
  std::error_code ec;
  size_t n = 0;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (entry.path().extension() == ".ksa") ++n;
  }
  return n;
}

}  // namespace

TEST_CASE("a job that was never started is idle and has nothing") {
  AnalysisJob job;
  CHECK(job.state() == AnalysisState::idle);
  CHECK_FALSE(job.poll());
  CHECK(job.wait(0.0));
  CHECK(job.result() == nullptr);
  CHECK(job.progress().load.total.load() == 0);
  CHECK(job.run_number() == 0);
}

TEST_CASE("a run is saved, and the next run of the same library loads it") {
  const fs::path cache = empty_cache("saved");
  AnalysisJob job;
  job.start(request({kSmallClip}, cache));
  CHECK(job.state() == AnalysisState::running);
  REQUIRE(job.wait(120.0));
  REQUIRE_MESSAGE(job.state() == AnalysisState::finished, job.message());
  REQUIRE(job.result() != nullptr);
  CHECK_FALSE(job.from_cache());
  CHECK(job.cache_note().empty());
  CHECK(job.result()->clips.size() == 1);
  CHECK(job.result()->candidates.size() > 0);
  REQUIRE(job.timings().has_value());
  CHECK(job.timings()->total > 0.0);
  CHECK(job.progress().posture.total.load() == 0);  // the counters belong to the ended run
  CHECK(fs::exists(job.cache_file()));
  CHECK(fs::path(job.cache_file()).parent_path() == cache);
  const size_t candidates = job.result()->candidates.size();
  const std::string file = job.cache_file();

  // A reader may keep the old result while the next run replaces it.
  const auto kept = job.result();
  job.start(request({kSmallClip}, cache));
  CHECK(job.result() == kept);  // same inputs: the old result stays until the new one is ready
  REQUIRE(job.wait(120.0));
  REQUIRE(job.state() == AnalysisState::finished);
  CHECK(job.from_cache());
  CHECK_FALSE(job.timings().has_value());  // a saved analysis keeps no timings
  CHECK(job.cache_file() == file);
  CHECK(job.result()->candidates.size() == candidates);
  CHECK(kept->candidates.size() == candidates);
  CHECK(job.run_number() == 2);

  // Run (without the cache) analyses again and replaces the saved file.
  AnalysisRequest again = request({kSmallClip}, cache);
  again.use_cache = false;
  job.start(again);
  REQUIRE(job.wait(120.0));
  REQUIRE(job.state() == AnalysisState::finished);
  CHECK_FALSE(job.from_cache());
  CHECK(job.result()->candidates.size() == candidates);
  CHECK(ksa_files(cache) == 1);
  fs::remove_all(cache);
}

TEST_CASE("a corrupt saved analysis is reported and made again") {
  const fs::path cache = empty_cache("corrupt");
  AnalysisJob job;
  job.start(request({kSmallClip}, cache));
  REQUIRE(job.wait(120.0));
  REQUIRE(job.state() == AnalysisState::finished);
  const std::string file = job.cache_file();
  const size_t candidates = job.result()->candidates.size();

  // Keep the header, damage the payload.
  fs::resize_file(file, fs::file_size(file) / 2);
  job.start(request({kSmallClip}, cache));
  REQUIRE(job.wait(120.0));
  REQUIRE(job.state() == AnalysisState::finished);
  CHECK_FALSE(job.from_cache());
  CHECK_MESSAGE(job.cache_note().find("could not be used") != std::string::npos, job.cache_note());
  CHECK(job.result()->candidates.size() == candidates);

  // The rebuilt file is good again.
  job.start(request({kSmallClip}, cache));
  REQUIRE(job.wait(120.0));
  CHECK(job.from_cache());
  CHECK(job.cache_note().empty());

  // Not a cache at all.
  std::ofstream(file, std::ios::trunc) << "this is not an analysis";
  job.start(request({kSmallClip}, cache));
  REQUIRE(job.wait(120.0));
  REQUIRE(job.state() == AnalysisState::finished);
  CHECK_FALSE(job.from_cache());
  CHECK_FALSE(job.cache_note().empty());
  fs::remove_all(cache);
}

TEST_CASE("cancel ends a run promptly and saves nothing") {
  const fs::path cache = empty_cache("cancel");
  AnalysisJob job;
  job.start(request(larger_library(), cache));
  REQUIRE(wait_until_loading(job));
  const auto asked = Clock::now();
  job.cancel();
  REQUIRE(job.wait(30.0));
  const double took = seconds_since(asked);
  MESSAGE("the run ended " << took << " s after cancel");
  CHECK(took < 5.0);
  CHECK(job.state() == AnalysisState::cancelled);
  CHECK(job.result() == nullptr);
  CHECK(job.message().empty());
  CHECK(ksa_files(cache) == 0);
  fs::remove_all(cache);
}

TEST_CASE("destroying a job while it runs cancels and joins it") {
  const fs::path cache = empty_cache("destroy");
  const auto start = Clock::now();
  {
    AnalysisJob job;
    job.start(request(larger_library(), cache));
    REQUIRE(wait_until_loading(job));
  }
  // Analysing this library takes several seconds; closing must not wait for it.
  CHECK(seconds_since(start) < 10.0);
  CHECK(ksa_files(cache) == 0);
  fs::remove_all(cache);
}

TEST_CASE("starting again while a run goes never waits, and the newest run wins") {
  const fs::path cache = empty_cache("restart");
  AnalysisJob job;
  job.start(request(larger_library(), cache));
  REQUIRE(wait_until_loading(job));
  const auto restarted = Clock::now();
  job.start(request({kSmallClip}, cache));
  CHECK(seconds_since(restarted) < 0.5);
  REQUIRE(job.wait(120.0));
  REQUIRE(job.state() == AnalysisState::finished);
  CHECK(job.result()->clips.size() == 1);
  CHECK(ksa_files(cache) == 1);  // the cancelled run saved nothing
  fs::remove_all(cache);
}

TEST_CASE("a library with no usable clip fails with a message") {
  const fs::path cache = empty_cache("bad");
  AnalysisJob job;
  job.start(request({std::string(KS_TEST_DATA) + "/bad"}, cache));
  REQUIRE(job.wait(60.0));
  CHECK(job.state() == AnalysisState::failed);
  CHECK(job.result() == nullptr);
  CHECK_MESSAGE(job.message().find("no clip") != std::string::npos, job.message());
  CHECK(ksa_files(cache) == 0);
  fs::remove_all(cache);
}

TEST_CASE("broken files beside good ones are skipped and listed") {
  const fs::path cache = empty_cache("mixed");
  AnalysisJob job;
  job.start(request({std::string(KS_TEST_DATA) + "/bad", kSmallClip}, cache));
  REQUIRE(job.wait(120.0));
  REQUIRE_MESSAGE(job.state() == AnalysisState::finished, job.message());
  CHECK(job.result()->clips.size() == 1);
  bool empty_file_listed = false;
  for (const std::string& w : job.result()->warnings) {
    empty_file_listed |= w.find("empty.bvh") != std::string::npos;
  }
  CHECK(empty_file_listed);
  fs::remove_all(cache);
}

TEST_CASE("without a cache folder nothing is saved") {
  AnalysisJob job;
  job.start(request({kSmallClip}, fs::path()));
  REQUIRE(job.wait(120.0));
  REQUIRE(job.state() == AnalysisState::finished);
  CHECK(job.cache_file().empty());
  CHECK(job.cache_note().empty());
  CHECK(job.timings().has_value());
}

TEST_CASE("the panel sees the job's state, and the report says how a run ended") {
  AnalysisJob job;
  CHECK(ks::desktop::analysis_view(job).status == ks::ui::AnalysisStatus::not_started);
  CHECK(ks::desktop::analysis_report(job).empty());

  const fs::path cache = empty_cache("view");
  job.start(request({kSmallClip}, cache));
  const ks::ui::AnalysisView running = ks::desktop::analysis_view(job);
  CHECK(running.progress == &job.progress());
  CHECK(running.run_number == 1);
  CHECK(ks::desktop::analysis_report(job).empty());
  REQUIRE(job.wait(120.0));

  const ks::ui::AnalysisView done = ks::desktop::analysis_view(job);
  CHECK(done.status == ks::ui::AnalysisStatus::finished);
  CHECK(done.progress == nullptr);
  CHECK(done.result == job.result().get());
  CHECK(done.timings != nullptr);
  const std::string report = ks::desktop::analysis_report(job);
  CHECK_MESSAGE(report.find("analysed 1 clip (") != std::string::npos, report);
  CHECK_MESSAGE(report.find("saved it to " + job.cache_file()) != std::string::npos, report);

  job.start(request({kSmallClip}, cache));
  REQUIRE(job.wait(120.0));
  CHECK(ks::desktop::analysis_view(job).from_cache);
  CHECK(ks::desktop::analysis_view(job).timings == nullptr);
  CHECK(ks::desktop::analysis_report(job).find("loaded the saved analysis of 1 clip") !=
        std::string::npos);

  job.start(request({std::string(KS_TEST_DATA) + "/bad"}, cache));
  REQUIRE(job.wait(60.0));
  CHECK(ks::desktop::analysis_view(job).status == ks::ui::AnalysisStatus::failed);
  CHECK(ks::desktop::analysis_report(job).find("analysis failed: ") != std::string::npos);
  fs::remove_all(cache);
}
