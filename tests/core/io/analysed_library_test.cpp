// Tests of core/io/analysed_library: opening a .ksa with and without its clips, and refusing a
// missing, foreign, corrupt or stale cache with an error that names the file.

#include "core/io/analysed_library.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "core/base/atomic_file.h"
#include "core/motion/forward_kinematics.h"
#include "core/motion/mirror.h"
#include "tests/test_support.h"

using namespace ks;
namespace fs = std::filesystem;

namespace {

// Analyses `inputs` and saves the cache at `path`, as `kinesphere-cli analyze` does.
void analyse_to(const std::vector<std::string>& inputs, const std::string& path,
                bool mirror = false) {
  LibraryAnalysisOptions options;
  options.mirror = mirror;
  const AnalysisRecipe recipe = make_recipe(inputs, options);
  const uint64_t key = analysis_key(recipe);
  Result<LibraryAnalysis> analysis = analyze_library(inputs, options);
  REQUIRE_MESSAGE(analysis.ok(), (analysis.ok() ? "" : analysis.error().message));
  REQUIRE(save_analysis(path, *analysis, recipe, key).ok());
}

// Two CMU clips of one skeleton, analysed once for every test case of this file.
const std::string& cmu_cache() {
  static const std::string path = [] {
    const std::string p = test::temp_path("analysed_cmu.ksa");
    analyse_to({test::cmu_bvh("01_01.bvh"), test::cmu_bvh("01_03.bvh")}, p);
    return test::remove_at_exit(p);
  }();
  return path;
}

}  // namespace

TEST_CASE("missing, foreign and corrupt caches are errors naming the file") {
  const std::string missing = test::temp_path("no_such.ksa");
  Result<AnalysedLibrary> r = open_analysed_library(missing);
  REQUIRE(!r);
  CHECK(r.error().message.find(missing) != std::string::npos);

  const std::string bvh = test::test_data("good/two_joints.bvh");
  r = open_analysed_library(bvh);
  REQUIRE(!r);
  CHECK(r.error().message.find(bvh) != std::string::npos);

  KS_REQUIRE_CMU();
  const std::string bytes = test::read_text(cmu_cache());
  const std::string truncated = test::temp_path("truncated.ksa");
  REQUIRE(write_file_atomically(truncated, bytes.substr(0, bytes.size() / 2)).ok());
  r = open_analysed_library(truncated);
  REQUIRE(!r);
  CHECK(r.error().message.find(truncated) != std::string::npos);

  std::string flipped = bytes;
  flipped[flipped.size() - 100] ^= 0x55;
  const std::string corrupt = test::temp_path("corrupt.ksa");
  REQUIRE(write_file_atomically(corrupt, flipped).ok());
  r = open_analysed_library(corrupt);
  REQUIRE(!r);
  CHECK(r.error().message.find(corrupt) != std::string::npos);
  fs::remove(truncated);
  fs::remove(corrupt);
}

TEST_CASE("a fresh cache opens with its clips read again at 30 fps, or without them") {
  KS_REQUIRE_CMU();
  Result<AnalysedLibrary> lib = open_analysed_library(cmu_cache());
  REQUIRE_MESSAGE(lib.ok(), (lib.ok() ? "" : lib.error().message));
  CHECK(lib->path == cmu_cache());
  REQUIRE(lib->analysis.clips.size() == 2);
  REQUIRE(lib->frame_counts.size() == 2);
  REQUIRE(lib->motions.size() == 2);
  REQUIRE(lib->canonical.size() == 2);
  CHECK(lib->frame_counts[0] == 2751 / 4 + 1);  // 120 fps read at 30
  CHECK(lib->frame_counts[1] == 4510 / 4 + 1);
  for (size_t c = 0; c < 2; ++c) {
    CHECK(lib->motions[c].frame_count == lib->frame_counts[c]);
    CHECK(lib->motions[c].fps == 30);
    CHECK(lib->canonical[c].frame_count == lib->frame_counts[c]);
  }
  CHECK(!lib->analysis.candidates.empty());

  OpenLibraryOptions light;
  light.load_motions = false;
  Result<AnalysedLibrary> graph_only = open_analysed_library(cmu_cache(), light);
  REQUIRE(graph_only.ok());
  CHECK(graph_only->frame_counts == lib->frame_counts);
  CHECK(graph_only->motions.empty());
  CHECK(graph_only->canonical.empty());
  CHECK(graph_only->analysis.candidates.size() == lib->analysis.candidates.size());
}

TEST_CASE("a cache whose input file changed is stale and refused") {
  KS_REQUIRE_CMU();
  const fs::path dir = test::temp_path("stale_lib");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string clip = (dir / "clip.bvh").string();
  fs::copy_file(test::cmu_bvh("01_01.bvh"), clip);
  const std::string ksa = (dir / "lib.ksa").string();
  analyse_to({clip}, ksa);
  REQUIRE(open_analysed_library(ksa).ok());

  {  // an edit of the motion (one more blank line keeps it parseable) changes the content hash
    std::ofstream out(clip, std::ios::app);
    out << "\n";
  }
  Result<AnalysedLibrary> r = open_analysed_library(ksa);
  REQUIRE(!r);
  CHECK(r.error().message.find(ksa) != std::string::npos);
  CHECK(r.error().message.find("stale") != std::string::npos);

  fs::remove(clip);  // a vanished input is stale too, and named
  r = open_analysed_library(ksa);
  REQUIRE(!r);
  CHECK(r.error().message == ksa +
                                 ": stale analysis: its BVH files or folders changed since it "
                                 "was made (run analyze again); its input " +
                                 clip + " is gone (moved, renamed or deleted?)");
  fs::remove_all(dir);
}

TEST_CASE("a cache of relative inputs opened from another folder says why it looks stale") {
  KS_REQUIRE_CMU();
  const fs::path dir = test::temp_path("relative_lib");
  fs::remove_all(dir);
  fs::create_directories(dir / "data");
  fs::copy_file(test::cmu_bvh("01_01.bvh"), dir / "data" / "clip.bvh");
  const std::string ksa = (dir / "lib.ksa").string();
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  analyse_to({"data/clip.bvh"}, ksa);
  const bool opened_there = open_analysed_library(ksa).ok();
  fs::current_path(cwd);
  CHECK(opened_there);
  Result<AnalysedLibrary> r = open_analysed_library(ksa);
  REQUIRE(!r);
  CHECK(r.error().message.find(ksa + ": stale analysis") == 0);
  CHECK(r.error().message.find("data/clip.bvh is relative to the folder analyze ran in") !=
        std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("a mirrored copy opens mirrored again from its file, after the clips") {
  KS_REQUIRE_CMU();
  const std::string ksa = test::temp_path("analysed_mirror.ksa");
  const std::vector<std::string> files = {test::cmu_bvh("01_01.bvh"), test::cmu_bvh("01_03.bvh")};
  analyse_to(files, ksa, true);
  Result<AnalysedLibrary> lib = open_analysed_library(ksa);
  REQUIRE_MESSAGE(lib.ok(), (lib.ok() ? "" : lib.error().message));
  REQUIRE(lib->motions.size() == 4);
  REQUIRE(lib->canonical.size() == 4);
  for (size_t i = 0; i < 2; ++i) {
    CAPTURE(i);
    const LibraryClip& copy = lib->analysis.clips[i + 2];
    CHECK(copy.mirror);
    CHECK(copy.path == files[i]);
    CHECK(lib->frame_counts[i + 2] == lib->frame_counts[i]);
    // The copy is the mirror of its file's clip, as the analysis made it.
    Result<LoadedClip> read = load_clip(files[i]);
    REQUIRE(read.ok());
    Result<Clip> expected = mirror_clip(lib->motions[i], read->map);
    REQUIRE(expected.ok());
    const Clip& got = lib->motions[i + 2];
    CHECK(got.name == lib->motions[i].name + " (mirror)");
    REQUIRE(got.rotations.size() == expected->rotations.size());
    CHECK(got.rotations == expected->rotations);
    CHECK(got.translations == expected->translations);
    // Its canonical joints are its own: the left hand where the right one was, reflected.
    const Vec3 left = lib->canonical[i + 2].position(10, Role::l_hand);
    const Vec3 right = lib->canonical[i].position(10, Role::r_hand);
    CHECK((left - Vec3(-right.x(), right.y(), right.z())).norm() < 1e-9);
  }
  fs::remove(ksa);
}
