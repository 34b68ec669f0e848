// End to end with real X input (part of desktop_input_test): File > Export BVH... writes the
// source clips' unit by default and metres when asked (issue 14, point 16), checked against the
// OFFSETs of the CMU source file itself (CMU units of 0.0254 / 0.45 m).

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "core/io/project_file.h"
#include "core/motion/bvh.h"
#include "tests/app/x_session.h"
#include "tests/test_support.h"

namespace {

namespace fs = std::filesystem;
using ks::test::XSession;
using nlohmann::json;

// The OFFSET of joint 2 (CMU's LeftUpLeg) of a BVH file, in its own units.
ks::Vec3 left_up_leg(const fs::path& path) {
  ks::Result<ks::BvhData> data = ks::read_bvh(path.string());
  REQUIRE_MESSAGE(data.ok(), path);
  REQUIRE(data->skeleton.joints.size() > 2);
  CHECK(data->skeleton.joints[2].name == "LeftUpLeg");
  return data->skeleton.joints[2].offset;
}

// File > Export BVH..., the name typed into the file dialog, then `units` and Export.
void export_bvh(XSession& s, const std::string& name, const char* units) {
  REQUIRE(s.click("menu.File"));
  REQUIRE(s.click("menu.Export BVH..."));
  REQUIRE(s.click("file.name"));
  REQUIRE(s.key("ctrl+a"));  // the dialog may suggest a name
  REQUIRE(s.type(name));
  REQUIRE(s.key("Return"));
  REQUIRE(s.click(units));
  REQUIRE(s.click("export.Export"));
  REQUIRE(s.wait_for("the export done", [](const json& j) {
    return j.value("status", "").rfind("Exported ", 0) == 0;
  }));
}

}  // namespace

TEST_CASE("export-bvh writes the source unit by default, metres when the dialog is told so") {
  KS_REQUIRE_CMU();
  const fs::path folder = ks::test::cmu_project_folder("input_export_units");
  XSession s(KS_DESKTOP_APP, {{(folder / "p.json").string(), "--window", "1280x720"},
                              folder,
                              fs::path(KS_APP_TEST_DIR) / "input_cache"});
  REQUIRE_MESSAGE(s.ok(), s.failure());
  REQUIRE(s.wait_for(
      "the graphs and a first dance",
      [](const json& j) { return j.value("graphs", false) && j.value("dance_cuts", -1) > 0; },
      25.0));
  export_bvh(s, (folder / "source.bvh").string(), "export.source_units");
  export_bvh(s, (folder / "metres.bvh").string(), "export.metres");
  const ks::Vec3 file = left_up_leg(ks::test::cmu_bvh("01_01.bvh"));
  CHECK(file.x() == doctest::Approx(1.36306));
  CHECK((left_up_leg(folder / "source.bvh") - file).norm() <= 1e-4);
  CHECK((left_up_leg(folder / "metres.bvh") - file * (0.0254 / 0.45)).norm() <= 1e-5);
}
