// Loading clips the way the analysis sees them: metres, y up, 30 fps, mapped.

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "core/motion/canonical_motion.h"
#include "core/motion/clip_loader.h"
#include "tests/test_support.h"

using namespace ks;

TEST_CASE("errors name the file: missing, malformed, unmappable") {
  Result<LoadedClip> missing = load_clip("/no/such/file.bvh");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().message.find("/no/such/file.bvh") == 0);
  const std::string bad = test::test_data("bad/truncated_data.bvh");
  Result<LoadedClip> b = load_clip(bad);
  REQUIRE_FALSE(b.ok());
  CHECK(b.error().message.find(bad + ":") == 0);
  const std::string small = test::test_data("good/two_joints.bvh");
  Result<LoadedClip> u = load_clip(small);
  REQUIRE_FALSE(u.ok());
  CHECK(u.error().message.find("could not find roles") != std::string::npos);
}

TEST_CASE("a CMU clip: 120 fps resampled to 30, CMU units to metres, a standing human") {
  const std::string path = test::cmu_bvh("01_01.bvh");
  KS_REQUIRE_DATA(path);
  Result<LoadedClip> r = load_clip(path);
  REQUIRE(r.ok());
  CHECK(r->source_fps == 120);
  CHECK(r->source_frames == 2752);
  CHECK(r->clip.fps == 30);
  CHECK(r->clip.frame_count == 2751 / 4 + 1);
  CHECK(r->clip.source_scale == doctest::Approx(0.0254 / 0.45));
  CanonicalMotion m = canonical_motion(r->clip, r->map);
  // Frame 0: head well above the pelvis, pelvis about a leg length above the feet.
  const double head = m.position(0, Role::head).y(), pelvis = m.position(0, Role::pelvis).y();
  const double foot = std::min(m.position(0, Role::l_foot).y(), m.position(0, Role::r_foot).y());
  CHECK(head - foot == doctest::Approx(1.55).epsilon(0.15));
  CHECK(pelvis - foot == doctest::Approx(0.9).epsilon(0.2));
}

TEST_CASE("a Bandai clip: centimetres, 30 fps, pelvis at hip height") {
  const std::string path = test::shared_mocap("bandai1/data/dataset-1_walk_normal_001.bvh");
  KS_REQUIRE_DATA(path);
  Result<LoadedClip> r = load_clip(path);
  REQUIRE(r.ok());
  CHECK(r->clip.source_scale == 0.01);
  CHECK(r->clip.fps == 30);
  CHECK(r->clip.frame_count == r->source_frames);
  CanonicalMotion m = canonical_motion(r->clip, r->map);
  CHECK(m.position(0, Role::pelvis).y() == doctest::Approx(0.95).epsilon(0.15));
  CHECK(m.position(0, Role::head).y() > 1.3);
  CHECK(std::min(m.position(0, Role::l_foot).y(), m.position(0, Role::r_foot).y()) < 0.2);
}

TEST_CASE("options: explicit scale, z-up input, native rate") {
  const std::string path = test::cmu_bvh("Boxing_Toes.bvh");
  KS_REQUIRE_DATA(path);
  LoadOptions o;
  o.scale = 0.02;
  o.fps = 0;
  Result<LoadedClip> r = load_clip(path, o);
  REQUIRE(r.ok());
  CHECK(r->clip.source_scale == 0.02);
  CHECK(r->clip.fps == 100);
  CHECK(r->clip.frame_count == 3070);
  CHECK(r->warnings.size() == 1);
  o.up = UpAxis::z;
  Result<LoadedClip> z = load_clip(path, o);
  REQUIRE(z.ok());
  // A y-up file read as z-up lies on its back: the old up axis (+y) now points along -z.
  CanonicalMotion a = canonical_motion(r->clip, r->map), b = canonical_motion(z->clip, z->map);
  const Vec3 up_a = a.position(0, Role::head) - a.position(0, Role::pelvis);
  const Vec3 up_b = b.position(0, Role::head) - b.position(0, Role::pelvis);
  CHECK(up_b.z() == doctest::Approx(-up_a.y()).epsilon(1e-9));
  CHECK(up_b.y() == doctest::Approx(up_a.z()).epsilon(1e-9));
}

TEST_CASE("find_bvh_files expands folders recursively, sorted, and reports missing inputs") {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(test::temp_path("find_test"));
  fs::remove_all(root);
  fs::create_directories(root / "sub");
  for (const char* f : {"b.bvh", "a.BVH", "sub/c.bvh", "notes.txt"}) std::ofstream(root / f) << "x";
  std::vector<std::string> errors;
  auto files = find_bvh_files({root.string(), "/no/such/folder"}, errors);
  REQUIRE(files.size() == 3);
  CHECK(files[0] == (root / "a.BVH").string());
  CHECK(files[1] == (root / "b.bvh").string());
  CHECK(files[2] == (root / "sub/c.bvh").string());
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].find("/no/such/folder") == 0);
  fs::remove_all(root);
}
