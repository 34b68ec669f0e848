// glTF export end to end: exported .glb files pass the Khronos glTF-Validator with no errors and
// no warnings, and three.js's GLTFLoader + AnimationMixer give the same joint world positions as
// Kinesphere's forward kinematics (within 1 mm) — for a Bandai clip, a CMU clip resampled from
// 120 to 30 fps, and compositions of 11 segments (10 transitions).

#include <doctest/doctest.h>

#include <filesystem>

#include "core/io/gltf_export.h"
#include "core/motion/clip_loader.h"
#include "core/motion/resample.h"
#include "tests/gltf/gltf_tools.h"
#include "tests/gltf/pose_checks.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

const char* kBandaiA = "bandai1/data/dataset-1_bow_active_001.bvh";
const char* kBandaiB = "bandai1/data/dataset-1_bow_angry_001.bvh";

using ks::test::temp_path;
Clip load(const std::string& path) {
  Result<LoadedClip> loaded = load_clip(path);
  REQUIRE(loaded.ok());
  return loaded->clip;
}

// Validates a file and compares three.js's poses with forward kinematics of `expected`.
void check_file(const std::string& path, const Clip& expected, bool mesh = true) {
  test::check_valid_gltf(path);
  const nlohmann::json sampled = test::sample_with_three(path, test::sample_times(expected));
  CHECK(sampled["duration"].get<double>() ==
        doctest::Approx(static_cast<float>((expected.frame_count - 1) / expected.fps)));
  CHECK(sampled["vertices"][0].empty() == !mesh);
  const double worst = test::check_three_against_fk(expected, sampled);
  MESSAGE(path << ": three.js joint positions within " << worst * 1000 << " mm of FK");
}

// Frames first..last of a clip, copied by hand.
Clip frames_of(const Clip& clip, int first, int last) {
  Clip out = clip;
  const size_t joints = clip.skeleton.joints.size();
  out.frame_count = last - first + 1;
  out.translations.assign(clip.translations.begin() + first * joints,
                          clip.translations.begin() + (last + 1) * joints);
  out.rotations.assign(clip.rotations.begin() + first * joints,
                       clip.rotations.begin() + (last + 1) * joints);
  return out;
}

// The clip played backwards: a second motion on the same skeleton.
Clip reversed(const Clip& clip) {
  Clip out = clip;
  const size_t joints = clip.skeleton.joints.size();
  for (int f = 0; f < clip.frame_count; ++f)
    for (size_t j = 0; j < joints; ++j) {
      const size_t from = (clip.frame_count - 1 - f) * joints + j, to = f * joints + j;
      out.translations[to] = clip.translations[from];
      out.rotations[to] = clip.rotations[from];
    }
  out.name = clip.name + "_reversed";
  return out;
}

// A stand-in for a composed dance: 11 segments taken alternately from `a` and `b` (10 cuts),
// each turned about y and moved so that it starts where the previous one ended, as a
// composition aligns the clips it joins.
Clip composition(const Clip& a, const Clip& b, int segment_frames) {
  REQUIRE(a.joint_count() == b.joint_count());
  Clip out = a;
  out.name = "composition";
  out.translations.clear();
  out.rotations.clear();
  out.frame_count = 0;
  const int joints = a.joint_count();
  Vec3 anchor = a.translation(0, 0);
  for (int s = 0; s < 11; ++s) {
    const Clip& src = s % 2 == 0 ? a : b;
    const int span = src.frame_count - segment_frames;
    REQUIRE(span > 0);
    const int first = (s * 37 * segment_frames / 11) % span;
    const Quat turn(Eigen::AngleAxisd(0.9 * s - 2.0, Vec3::UnitY()));
    const Vec3 start = src.translation(first, 0);
    for (int f = first; f < first + segment_frames; ++f) {
      for (int j = 0; j < joints; ++j) {
        Vec3 t = src.translation(f, j);
        Quat q = src.rotation(f, j);
        if (j == 0) {
          const Vec3 d = t - start;
          t = turn * Vec3(d.x(), 0, d.z()) + Vec3(anchor.x(), t.y(), anchor.z());
          q = turn * q;
        }
        out.translations.push_back(t);
        out.rotations.push_back(q);
      }
    }
    out.frame_count += segment_frames;
    anchor = out.translations[(out.frame_count - 1) * joints];
  }
  return out;
}

void check_composition(const Clip& a, const Clip& b, int segment_frames, const std::string& name) {
  const Clip dance = composition(a, b, segment_frames);
  const std::string out = temp_path(name + ".glb");
  if (Status saved = save_glb(dance, out); !saved) FAIL(saved.error().message);
  check_file(out, dance);
  std::filesystem::remove(out);
}

}  // namespace

TEST_CASE("a CMU clip (120 fps resampled to 30) exports clean and poses like FK in three.js") {
  const std::string cmu = test::cmu_bvh("01_01.bvh");
  KS_REQUIRE_DATA(cmu);
  KS_REQUIRE_NODE_TOOLS();
  Result<LoadedClip> loaded = load_clip(cmu);
  REQUIRE(loaded.ok());
  CHECK(loaded->source_fps == 120);
  CHECK(loaded->clip.fps == 30);
  const std::string out = temp_path("cmu.glb");
  test::CommandResult r = test::run_cli({"convert", cmu, "-o", out});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  check_file(out, loaded->clip);
  std::filesystem::remove(out);
}

TEST_CASE("a frame range resampled to 60 fps, and a file without the mesh, export clean") {
  const std::string cmu = test::cmu_bvh("01_01.bvh");
  KS_REQUIRE_DATA(cmu);
  KS_REQUIRE_NODE_TOOLS();
  const Clip clip = load(cmu);
  const std::string out = temp_path("range.glb");
  test::CommandResult r =
      test::run_cli({"convert", cmu, "-o", out, "--frames", "100:399", "--fps", "60"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Clip expected = resample(frames_of(clip, 100, 399), 60);
  CHECK(expected.frame_count == 599);
  check_file(out, expected);

  r = test::run_cli({"convert", cmu, "-o", out, "--no-mesh", "--frames", "0:89"});
  REQUIRE(r.exit_code == 0);
  check_file(out, frames_of(clip, 0, 89), /*mesh=*/false);
  std::filesystem::remove(out);
}

TEST_CASE("a Bandai clip exports clean and poses like FK in three.js") {
  const std::string bandai = test::shared_mocap(kBandaiA);
  KS_REQUIRE_DATA(bandai);
  KS_REQUIRE_NODE_TOOLS();
  const std::string out = temp_path("bandai.glb");
  test::CommandResult r = test::run_cli({"convert", bandai, "-o", out});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  check_file(out, load(bandai));
  std::filesystem::remove(out);
}

TEST_CASE("a 10-transition composition of CMU motion exports clean and poses like FK") {
  const std::string cmu = test::cmu_bvh("01_01.bvh");
  KS_REQUIRE_DATA(cmu);
  KS_REQUIRE_NODE_TOOLS();
  const Clip clip = load(cmu);
  check_composition(clip, reversed(clip), 45, "cmu_composition");
}

TEST_CASE("a 10-transition composition of two Bandai clips exports clean and poses like FK") {
  const std::string a = test::shared_mocap(kBandaiA), b = test::shared_mocap(kBandaiB);
  KS_REQUIRE_DATA(a);
  KS_REQUIRE_DATA(b);
  KS_REQUIRE_NODE_TOOLS();
  check_composition(load(a), load(b), 30, "bandai_composition");
}

TEST_CASE("a single frame exports clean and poses like FK") {
  const std::string cmu = test::cmu_bvh("01_01.bvh");
  KS_REQUIRE_DATA(cmu);
  KS_REQUIRE_NODE_TOOLS();
  const Clip clip = load(cmu);
  const std::string out = temp_path("one.glb");
  test::CommandResult r = test::run_cli({"convert", cmu, "-o", out, "--frames", "200:200"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  check_file(out, frames_of(clip, 200, 200));
  std::filesystem::remove(out);
}
