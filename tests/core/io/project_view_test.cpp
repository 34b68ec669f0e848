// Tests of what a project keeps since version 5 (core/io/project_view and project_file): the
// joints picked per file, the view (camera and timeline zoom) and the export dialog's choices
// survive a save and a load, a picked file inside the project's folder is stored relative, an
// invalid field is an error naming its JSON pointer, and a version 4 file reads with the
// defaults.

#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/io/project_file.h"
#include "tests/fault_support.h"
#include "tests/test_support.h"

using namespace ks;
namespace fs = std::filesystem;

namespace {

// A project with picks for two files (one inside its folder), a camera, a zoomed timeline and
// export choices away from the defaults.
Project picked_project(const fs::path& dir) {
  Project p;
  p.library = {(dir / "clips").string()};
  p.joint_map.joints[Role::head] = "Skull";
  p.joint_fixes[(dir / "clips" / "renamed.bvh").string()].joints[Role::l_hand] = "LWrist";
  JointMapOverrides& other = p.joint_fixes["/elsewhere/odd.bvh"];
  other.joints[Role::r_foot] = "RAnkle2";
  other.joints[Role::neck] = "Neck1";
  p.view.has_camera = true;
  p.view.yaw = -2.5f;
  p.view.pitch = 0.4f;
  p.view.distance = 3.25f;
  p.view.target = {0.1f, 0.9f, -0.3f};
  p.view.timeline_zoom = 6.0f;
  p.view.timeline_scroll = 420.5f;
  p.exporting.source_units = false;
  p.exporting.mesh = false;
  p.exporting.fps = 60;
  return p;
}

// The error of parsing the picked project's JSON with `pointer` set to `value`.
std::string error_with(const std::string& pointer, const nlohmann::json& value) {
  nlohmann::json j = nlohmann::json::parse(*encode_project(picked_project("/p"), "/p/proj.json"));
  j[nlohmann::json::json_pointer(pointer)] = value;
  Result<Project> r = parse_project(j.dump(), "/p/proj.json");
  REQUIRE_MESSAGE(!r, "parsed with " << pointer << " = " << value.dump());
  return r.error().message;
}

}  // namespace

TEST_CASE("joint picks per file, the view and the export choices survive a save and a load") {
  const fs::path dir = test::fresh_folder("project_view_round");
  const std::string path = (dir / "proj.json").string();
  const Project p = picked_project(dir);
  REQUIRE(save_project(p, path).ok());
  const nlohmann::json j = nlohmann::json::parse(test::read_text(path));
  // The picked file inside the folder is stored relative to it, like the library.
  CHECK(j["joint_fixes"].contains("clips/renamed.bvh"));
  CHECK(j["joint_fixes"]["/elsewhere/odd.bvh"]["r_foot"] == "RAnkle2");
  CHECK(j["export"]["units"] == "metres");
  Result<Project> r = load_project(path);
  REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().message));
  CHECK(r->joint_map.joints == p.joint_map.joints);
  REQUIRE(r->joint_fixes.size() == 2);
  for (const auto& [file, picks] : p.joint_fixes) {
    REQUIRE(r->joint_fixes.count(file) == 1);
    CHECK(r->joint_fixes.at(file).joints == picks.joints);
  }
  CHECK(r->view == p.view);  // exact: floats go through JSON's doubles and back
  CHECK(r->exporting == p.exporting);
  CHECK(*encode_project(*r, path) == test::read_text(path));
  fs::remove_all(dir);
}

TEST_CASE("a project without a camera keeps none, and a version 4 file reads with the defaults") {
  Project p;
  p.view.timeline_zoom = 2.0f;
  Result<std::string> text = encode_project(p, "/p/proj.json");
  REQUIRE(text.ok());
  CHECK(nlohmann::json::parse(*text)["view"]["camera"].is_null());
  Result<Project> back = parse_project(*text, "/p/proj.json");
  REQUIRE(back.ok());
  CHECK_FALSE(back->view.has_camera);
  CHECK(back->view.timeline_zoom == 2.0f);

  Result<Project> v4 = parse_project("{\"version\": 4, \"library\": []}", "/p/proj.json");
  REQUIRE(v4.ok());
  CHECK(v4->joint_fixes.empty());
  CHECK(v4->view == ProjectView{});
  CHECK(v4->exporting == ProjectExport{});
  CHECK(v4->exporting.source_units);  // the export dialog's own default
}

TEST_CASE("invalid picks, view and export fields are errors naming the JSON pointer") {
  const std::string f = "/p/proj.json: ";
  CHECK(error_with("/joint_fixes", 3) == f + "/joint_fixes: expected an object, got number");
  CHECK(error_with("/joint_fixes/~1elsewhere~1odd.bvh/tail", "T") ==
        f + "/joint_fixes/~1elsewhere~1odd.bvh/tail: unknown joint role");
  CHECK(error_with("/joint_fixes/~1elsewhere~1odd.bvh/neck", "") ==
        f + "/joint_fixes/~1elsewhere~1odd.bvh/neck: empty joint name");
  CHECK(error_with("/view/camera/pitch", 2.0).find(f + "/view/camera/pitch: expected a number") ==
        0);
  CHECK(error_with("/view/camera/distance", 0).find(f + "/view/camera/distance:") == 0);
  CHECK(error_with("/view/camera/target", nlohmann::json::array({1, 2})) ==
        f + "/view/camera/target: expected 3 numbers (x, y, z)");
  CHECK(error_with("/view/camera/target/2", "up").find(f + "/view/camera/target/2:") == 0);
  CHECK(error_with("/view/camera/roll", 1) == f + "/view/camera/roll: unknown field");
  CHECK(error_with("/view/timeline/zoom", 0.5).find(f + "/view/timeline/zoom:") == 0);
  CHECK(error_with("/view/timeline/scroll", -1).find(f + "/view/timeline/scroll:") == 0);
  CHECK(error_with("/export/units", "inches") ==
        f + "/export/units: expected \"source\" or \"metres\", got \"inches\"");
  CHECK(error_with("/export/mesh", 1) == f + "/export/mesh: expected true or false, got number");
  CHECK(error_with("/export/fps", 0).find(f + "/export/fps: expected an integer in [1, 240]") == 0);
  // A camera missing a field is refused rather than half restored.
  nlohmann::json j = nlohmann::json::parse(*encode_project(picked_project("/p"), "/p/proj.json"));
  j["view"]["camera"].erase("yaw");
  Result<Project> r = parse_project(j.dump(), "/p/proj.json");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message == f + "/view/camera/yaw: missing");
}
