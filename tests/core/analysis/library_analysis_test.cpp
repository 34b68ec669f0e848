// The whole analysis over a library: skipping bad files, cancelling, thread-count independence.

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "core/analysis/library_analysis.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

// A folder with one good CMU clip, one broken file and one clip too short for a window.
std::string mixed_folder() {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(test::temp_path("library_test"));
  fs::remove_all(dir);
  fs::create_directories(dir / "more");
  fs::copy_file(test::cmu_bvh("01_01.bvh"), dir / "good.bvh");
  fs::copy_file(test::test_data("bad/truncated_data.bvh"), dir / "more" / "broken.bvh");
  // The first 100 frames at 120 fps are 25 frames at 30 fps: shorter than a 35-frame window.
  std::string text = test::read_text(test::cmu_bvh("01_01.bvh"));
  size_t data = text.find("Frame Time:");
  data = text.find('\n', data) + 1;
  size_t end = data;
  for (int f = 0; f < 100; ++f) end = text.find('\n', end) + 1;
  std::ofstream((dir / "short.bvh").string(), std::ios::binary) << text.substr(0, end);
  return dir.string();
}

}  // namespace

TEST_CASE("invalid requests are refused") {
  LibraryAnalysisOptions o;
  o.min_posture = 1.5;
  CHECK_FALSE(analyze_library({KS_CMU_BVH}, o).ok());
  CHECK_FALSE(analyze_library({}).ok());
  CHECK_FALSE(analyze_library({"/no/such/folder"}).ok());
  Result<LibraryAnalysis> bad = analyze_library({test::test_data("bad")});
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().message.find("no clip") != std::string::npos);
}

TEST_CASE("bad and short files are reported and skipped, the rest is analysed") {
  KS_REQUIRE_CMU();
  const std::string dir = mixed_folder();
  Result<LibraryAnalysis> r = analyze_library({dir});
  REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().message));
  REQUIRE(r->clips.size() == 1);
  CHECK(r->clips[0].name == "good");
  CHECK(r->clips[0].frames == 2751 / 4 + 1);
  // The broken file, then the short one's frame-count disagreement and its skip.
  REQUIRE(r->warnings.size() == 3);
  CHECK(r->warnings[0].find("broken.bvh:20:") != std::string::npos);
  CHECK(r->warnings[1].find("short.bvh: header declares 2752 frames") != std::string::npos);
  CHECK(r->warnings[2].find("short.bvh: 25 frames") != std::string::npos);
  CHECK(r->candidates.size() > 0);
  // Every candidate within the clip respects the same-clip band and the valid anchors.
  for (size_t k = 0; k < r->candidates.size(); ++k) {
    CHECK(std::abs(r->candidates.src_frame[k] - r->candidates.dst_frame[k]) >= 35);
    CHECK(r->candidates.src_frame[k] >= 17);
    CHECK(r->candidates.src_frame[k] <= r->clips[0].frames - 18);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("one and two threads give identical results, progress reaches the end") {
  KS_REQUIRE_CMU();
  ThreadPool one(1), two(2);
  AnalysisProgress progress;
  LibraryAnalysisOptions o;
  o.pool = &one;
  o.progress = &progress;
  Result<LibraryAnalysis> a = analyze_library({KS_CMU_BVH}, o);
  o.pool = &two;
  o.progress = nullptr;
  Result<LibraryAnalysis> b = analyze_library({KS_CMU_BVH}, o);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(progress.load.fraction() == 1.0);
  CHECK(progress.posture.fraction() == 1.0);
  CHECK(progress.lma.fraction() == 1.0);
  CHECK(a->candidates.size() == b->candidates.size());
  CHECK(a->candidates.src_frame == b->candidates.src_frame);
  CHECK(a->candidates.dst_frame == b->candidates.dst_frame);
  CHECK(a->candidates.posture == b->candidates.posture);
  CHECK(a->candidates.s_effort == b->candidates.s_effort);
  CHECK(a->distance_min == b->distance_min);
}

TEST_CASE("a cancelled analysis says so and returns no result") {
  KS_REQUIRE_CMU();
  CancelFlag cancel;
  cancel.request();
  LibraryAnalysisOptions o;
  o.cancel = &cancel;
  Result<LibraryAnalysis> r = analyze_library({KS_CMU_BVH}, o);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("cancelled") != std::string::npos);
}

TEST_CASE("mirrored copies follow the clips, and a clip that cannot be mirrored is a warning") {
  KS_REQUIRE_CMU();
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(test::temp_path("library_mirror"));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(test::cmu_bvh("01_01.bvh"), dir / "a.bvh");
  // The right thumb renamed as a second left finger: two joints claim the right fingers.
  std::string text = test::read_text(test::cmu_bvh("01_01.bvh"));
  text.replace(text.find("JOINT RThumb"), 12, "JOINT LFingers");
  std::ofstream((dir / "b.bvh").string(), std::ios::binary) << text;
  LibraryAnalysisOptions options;
  options.mirror = true;
  Result<LibraryAnalysis> a = analyze_library({dir.string()}, options);
  REQUIRE_MESSAGE(a.ok(), (a.ok() ? "" : a.error().message));
  REQUIRE(a->clips.size() == 3);  // a, b, and a's copy
  CHECK(a->clips[2].mirror);
  CHECK(a->clips[2].name == "a (mirror)");
  CHECK(a->clips[2].path == a->clips[0].path);
  CHECK(a->motions[2].name == "a (mirror)");
  REQUIRE(a->canonical.size() == 3);
  CHECK(a->canonical[2].frame_count == a->canonical[0].frame_count);
  bool warned = false;
  for (const std::string& w : a->warnings)
    warned |= w.find((dir / "b.bvh").string() + ": cannot mirror: asymmetric pairing") == 0 &&
              test::contains(w, "(no mirrored copy)");
  CHECK(warned);
  // A candidate joins a clip and its copy: the same phrase danced to the other side.
  bool joined = false;
  for (size_t k = 0; k < a->candidates.size(); ++k)
    joined |= a->candidates.src_clip[k] == 0 && a->candidates.dst_clip[k] == 2;
  CHECK(joined);
  fs::remove_all(dir);
}
