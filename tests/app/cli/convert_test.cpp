// kinesphere-cli convert: usage and input errors, BVH output that reads back to the same world
// positions (in Kinesphere and in assimp), and glTF output that assimp also reads.

#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>

#include "core/motion/bvh.h"
#include "core/motion/clip_loader.h"
#include "core/motion/forward_kinematics.h"
#include "core/motion/resample.h"
#include "tests/app/cli/cli_text.h"
#include "tests/gltf/gltf_tools.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

using ks::test::assimp_count;

using ks::test::temp_path;
// The number printed after "label:" at the start of a line of `assimp info` output, or -1.
bool assimp_available() {
  return test::run_program({"assimp", "version"}).exit_code == 0;
}

double max_position_error(const Clip& a, const Clip& b) {
  REQUIRE(a.frame_count == b.frame_count);
  REQUIRE(a.joint_count() == b.joint_count());
  const std::vector<Vec3> pa = world_positions(a), pb = world_positions(b);
  double worst = 0;
  for (size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, (pa[i] - pb[i]).norm());
  return worst;
}

// A written BVH read back in metres at its own rate.
Clip read_back(const std::string& path, double units_per_metre) {
  Result<BvhData> data = read_bvh(path);
  REQUIRE(data.ok());
  Clip clip = clip_from_bvh(*data, path);
  scale_clip(clip, 1.0 / units_per_metre);
  return clip;
}

}  // namespace

TEST_CASE("convert: usage errors exit 2, unreadable inputs and bad ranges exit 1 naming the file") {
  const std::string out = temp_path("out.glb");
  CHECK(test::run_cli({"convert"}).exit_code == 2);
  CHECK(test::run_cli({"convert", "a.bvh"}).exit_code == 2);                         // no -o
  CHECK(test::run_cli({"convert", "a.bvh", "b.bvh", "-o", out}).exit_code == 2);     // two inputs
  CHECK(test::run_cli({"convert", "a.bvh", "-o", "out.fbx"}).exit_code == 2);        // format
  CHECK(test::run_cli({"convert", "a.bvh", "-o", out, "--bogus"}).exit_code == 2);   // option
  CHECK(test::run_cli({"convert", "a.bvh", "-o", out, "--frames"}).exit_code == 2);  // no value
  for (const char* range : {"3-5", "a:b", "5", ":5", "-1:4", "2:x"})
    CHECK(test::run_cli({"convert", "a.bvh", "-o", out, "--frames", range}).exit_code == 2);
  for (const char* fps : {"0", "-30", "fast"})
    CHECK(test::run_cli({"convert", "a.bvh", "-o", out, "--fps", fps}).exit_code == 2);
  CHECK(test::run_cli({"convert", "a.bvh", "-o", out, "--units-per-metre", "100"}).exit_code == 2);
  CHECK(test::run_cli({"convert", "a.bvh", "-o", "x.bvh", "--no-mesh"}).exit_code == 2);

  const std::string missing = temp_path("missing.bvh");
  test::CommandResult r = test::run_cli({"convert", missing, "-o", out});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find(missing) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(!test::exists(out));

  const std::string cmu = test::cmu_bvh("01_01.bvh");
  KS_REQUIRE_DATA(cmu);
  r = test::run_cli({"convert", cmu, "-o", out, "--frames", "10:100000"});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find(cmu + ": frame range 10:100000 is outside") == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  const std::string unwritable = temp_path("no_such_folder") + "/out.glb";
  r = test::run_cli({"convert", cmu, "-o", unwritable});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find(unwritable) != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}

TEST_CASE("convert to BVH reads back to the same world positions, in Kinesphere and in assimp") {
  const std::string cmu = test::cmu_bvh("01_01.bvh");
  KS_REQUIRE_DATA(cmu);
  Result<LoadedClip> loaded = load_clip(cmu);
  REQUIRE(loaded.ok());
  const Clip& clip = loaded->clip;
  const std::string out = temp_path("out.bvh");
  test::CommandResult r = test::run_cli({"convert", cmu, "-o", out, "--units-per-metre", "100"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find(std::to_string(clip.frame_count) + " frames at 30 fps") != std::string::npos);
  const Clip back = read_back(out, 100);
  CHECK(back.fps == 30);
  CHECK(max_position_error(clip, back) <= 1e-4);

  // A range at another rate: frames 10..20 (1/3 s) at 60 fps are 21 frames.
  r = test::run_cli({"convert", cmu, "-o", out, "--frames", "10:20", "--fps", "60"});
  REQUIRE(r.exit_code == 0);
  Clip part = clip;
  part.frame_count = 11;
  const size_t joints = clip.skeleton.joints.size();
  part.translations.assign(clip.translations.begin() + 10 * joints,
                           clip.translations.begin() + 21 * joints);
  part.rotations.assign(clip.rotations.begin() + 10 * joints, clip.rotations.begin() + 21 * joints);
  const Clip range_back = read_back(out, 1);
  CHECK(range_back.fps == 60);
  CHECK(max_position_error(resample(part, 60), range_back) <= 1e-4);

  REQUIRE_MESSAGE(assimp_available(), "assimp (assimp-utils) is missing: run scripts/setup.sh");
  r = test::run_cli({"convert", cmu, "-o", out});
  REQUIRE(r.exit_code == 0);
  const test::CommandResult info = test::run_program({"assimp", "info", out});
  INFO(info.out << info.err);
  REQUIRE(info.exit_code == 0);
  // assimp makes a node of every joint and of every End Site, and animates every joint.
  int end_sites = 0;
  for (const Joint& j : clip.skeleton.joints) end_sites += j.end_site ? 1 : 0;
  CHECK(assimp_count(info.out, "Nodes") == clip.joint_count() + end_sites);
  CHECK(assimp_count(info.out, "Animation Channels") == clip.joint_count());
  std::filesystem::remove(out);
}

TEST_CASE("convert to glTF gives a file assimp reads: one mesh, one animation, every joint") {
  const std::string cmu = test::cmu_bvh("01_01.bvh");
  KS_REQUIRE_DATA(cmu);
  REQUIRE_MESSAGE(assimp_available(), "assimp (assimp-utils) is missing: run scripts/setup.sh");
  const std::string out = temp_path("out.glb");
  REQUIRE(test::run_cli({"convert", cmu, "-o", out}).exit_code == 0);
  const test::CommandResult info = test::run_program({"assimp", "info", out});
  INFO(info.out << info.err);
  REQUIRE(info.exit_code == 0);
  CHECK(assimp_count(info.out, "Meshes") == 1);
  CHECK(assimp_count(info.out, "Animations") == 1);
  CHECK(assimp_count(info.out, "Animation Channels") == 31);  // 01_01 has 31 joints
  std::filesystem::remove(out);
}
