// BVH exports in the source clips' unit or in metres (issue 14, point 16): the unit a clip was
// read in, its plain name, and the OFFSETs written under each choice.

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "core/io/clip_export.h"
#include "core/motion/bvh.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

// Two joints, two frames, in metres as every loaded clip is; the child 0.5 m above the root, and
// the clip read from files in `metres_per_unit`.
Clip two_joints(double metres_per_unit) {
  Clip clip;
  clip.name = "two";
  clip.fps = 30;
  clip.frame_count = 2;
  clip.source_scale = metres_per_unit;
  clip.skeleton.joints = {{"root", -1, Vec3::Zero(), {}, {}}, {"tip", 0, Vec3(0, 0.5, 0), {}, {}}};
  for (int f = 0; f < 2; ++f) {
    clip.translations.push_back(Vec3(0.1 * f, 1.0, 0));
    clip.translations.push_back(Vec3(0, 0.5, 0));
    clip.rotations.push_back(Quat::Identity());
    clip.rotations.push_back(Quat::Identity());
  }
  return clip;
}

// The child's OFFSET y in the file written with `units_per_metre`.
double written_tip(const Clip& clip, double units_per_metre) {
  const std::string path = test::temp_path("units_tip.bvh");
  ClipExportOptions options;
  options.units_per_metre = units_per_metre;
  REQUIRE(save_clip_file(clip, path, options).ok());
  Result<BvhData> data = read_bvh(path);
  REQUIRE(data.ok());
  std::filesystem::remove(path);
  return data->skeleton.joints[1].offset.y();
}

}  // namespace

TEST_CASE("the source unit of a clip is one over its source scale, metres when unknown") {
  CHECK(source_units_per_metre(two_joints(0.01)) == doctest::Approx(100.0));
  CHECK(source_units_per_metre(two_joints(1.0)) == 1.0);
  CHECK(source_units_per_metre(two_joints(0.0)) == 1.0);
  CHECK(source_units_per_metre(two_joints(-2.0)) == 1.0);
  CHECK(source_units_per_metre(two_joints(std::numeric_limits<double>::quiet_NaN())) == 1.0);
}

TEST_CASE("length units have plain names, and others say their size") {
  CHECK(length_unit_name(1.0) == "metres");
  CHECK(length_unit_name(100.0) == "centimetres");
  CHECK(length_unit_name(1000.0) == "millimetres");
  CHECK(length_unit_name(1.0 / 0.0254) == "inches");
  CHECK(length_unit_name(0.45 / 0.0254) == "CMU units");
  CHECK(length_unit_name(2.0) == "units of 0.5 m");
}

TEST_CASE("a BVH export with units 0 writes the source unit, otherwise the unit asked for") {
  const Clip cm = two_joints(0.01);
  CHECK(written_tip(cm, 0.0) == doctest::Approx(50.0));  // 0.5 m in centimetres
  CHECK(written_tip(cm, 1.0) == doctest::Approx(0.5));   // metres
  CHECK(written_tip(two_joints(0.0254), 0.0) == doctest::Approx(0.5 / 0.0254));
}
