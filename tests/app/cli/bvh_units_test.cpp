// kinesphere-cli synth --units source|metres: a BVH dance written in the source clips' unit or
// in metres (issue 14, point 16), checked against the OFFSETs of the source files themselves.

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/motion/bvh.h"
#include "tests/app/cli/synth_fixtures.h"
#include "tests/test_support.h"

namespace {

// The OFFSET of the third joint of a BVH file (Bandai's Spine, 15.7357 0 0 in its files: the
// first joint without position channels, whose OFFSET is the bone itself), in its own units.
ks::Vec3 spine_offset(const std::string& path) {
  ks::Result<ks::BvhData> data = ks::read_bvh(path);
  REQUIRE_MESSAGE(data.ok(), path);
  REQUIRE(data->skeleton.joints.size() >= 3);
  CHECK(data->skeleton.joints[2].name == "Spine");
  return data->skeleton.joints[2].offset;
}

}  // namespace

TEST_CASE("synth --units source writes the Bandai centimetres, --units metres a hundredth") {
  for (const std::string& clip : ks::test::bandai_clips()) KS_REQUIRE_DATA(clip);
  const std::string ksa = ks::test::bandai_library();
  const std::string source = ks::test::temp_path("units_source.bvh");
  const std::string metres = ks::test::temp_path("units_metres.bvh");
  for (const auto& [units, out] : {std::pair{"source", source}, std::pair{"metres", metres}}) {
    const ks::test::CommandResult r = ks::test::run_cli(
        {"synth", ksa, "--transitions", "3", "--seed", "2", "--units", units, "-o", out});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
  }
  // The Bandai files are in centimetres with one skeleton (the dance takes its first clip's).
  const ks::Vec3 file = spine_offset(ks::test::bandai_clips()[0]);
  CHECK(file.x() == doctest::Approx(15.7357));
  CHECK((spine_offset(source) - file).norm() <= 1e-3);
  CHECK((spine_offset(metres) * 100.0 - file).norm() <= 1e-3);
  std::filesystem::remove(source);
  std::filesystem::remove(metres);
}

TEST_CASE("synth and export refuse a bad --units, both unit options, and units for a .glb") {
  const std::string bvh = ks::test::temp_path("units_usage.bvh");
  const std::string glb = ks::test::temp_path("units_usage.glb");
  const std::vector<std::pair<std::vector<std::string>, std::string>> bad = {
      {{"synth", "a.ksa", "-o", bvh, "--units", "feet"},
       "--units expects source or metres, got 'feet'"},
      {{"synth", "a.ksa", "-o", bvh, "--units", "source", "--units-per-metre", "100"},
       "give --units or --units-per-metre, not both"},
      {{"synth", "a.ksa", "-o", glb, "--units", "metres"}, "--units is for .bvh"},
      {{"export", "p.json", "-o", glb, "--units", "source"}, "--units is for .bvh"},
  };
  for (const auto& [args, message] : bad) {
    const ks::test::CommandResult r = ks::test::run_cli(args);
    CAPTURE(args[0]);
    CAPTURE(r.err);
    CHECK(r.exit_code == 2);
    CHECK(ks::test::contains(r.err, message));
  }
}
