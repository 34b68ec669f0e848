// kinesphere-cli info: checked against the Bandai manifest, the known CMU facts and the
// bad-input corpus.

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "tests/app/cli/cli_text.h"
#include "tests/test_support.h"

using namespace ks;
using nlohmann::json;

namespace {

using ks::test::split;

void check_all_roles_mapped(const json& file) {
  REQUIRE(file["mapping"].size() == 16);
  for (auto& [role, joint] : file["mapping"].items()) {
    CAPTURE(role);
    CHECK(joint.is_string());
  }
}

}  // namespace

TEST_CASE("info: usage errors exit 2") {
  CHECK(test::run_cli({"info"}).exit_code == 2);
  CHECK(test::run_cli({"info", "--bogus", "x.bvh"}).exit_code == 2);
  CHECK(test::run_cli({"info", "--scale", "abc", "x.bvh"}).exit_code == 2);
  CHECK(test::run_cli({"nonsense"}).exit_code == 2);
}

TEST_CASE("a folder is searched: good files reported, bad ones named on stderr, exit 1") {
  test::CommandResult r = test::run_cli({"info", "--json", test::test_data("")});
  CHECK(r.exit_code == 1);
  json j = json::parse(r.out);
  // tests/data/good/two_joints.bvh parses (its map is partial), and so do the BVH fuzz seeds
  // (tests/data/seeds/bvh: a copy of it and a few frames of a CMU clip, which maps whole).
  REQUIRE(j["files"].size() == 3);
  CHECK(j["files"][0]["mapping"]["head"].is_null());
  // One line per bad file, plus one for each copy of the unmappable good file.
  const auto bad = static_cast<std::ptrdiff_t>(test::bad_bvh_files().size());
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == bad + 2);
}

TEST_CASE("every malformed file: exit 1 and one line on stderr naming the file") {
  for (const std::string& path : test::bad_bvh_files()) {
    CAPTURE(path);
    test::CommandResult r = test::run_cli({"info", "--json", path});
    CHECK(r.exit_code == 1);
    CHECK(r.err.rfind(path, 0) == 0);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
}

TEST_CASE("the CMU files: joints, frames from the data, fps, channels, CMU scale, all roles") {
  KS_REQUIRE_CMU();
  test::CommandResult r =
      test::run_cli({"info", "--json", test::cmu_bvh("01_01.bvh"), test::cmu_bvh("01_03.bvh"),
                     test::cmu_bvh("Boxing_Toes.bvh")});
  CHECK(r.exit_code == 0);
  json j = json::parse(r.out);
  REQUIRE(j["files"].size() == 3);
  const json& a = j["files"][0];
  CHECK(a["joints"] == 31);
  CHECK(a["frames"] == 2752);
  CHECK(a["fps"] == 120.0);
  CHECK(a["channels"] == 6 + 30 * 3);
  CHECK(a["scale"].get<double>() == doctest::Approx(0.0254 / 0.45));
  CHECK(a["mapping"]["pelvis"] == "Hips");
  CHECK(a["mapping"]["l_shoulder"] == "LeftArm");
  CHECK(j["files"][1]["frames"] == 4511);
  const json& b = j["files"][2];
  CHECK(b["joints"] == 21);
  CHECK(b["frames"] == 3070);  // the header says 3069
  CHECK(b["fps"] == 100.0);
  CHECK(b["mapping"]["l_hand"] == "LeftWrist");
  CHECK(r.err.find("3069") != std::string::npos);  // the disagreement is reported
  for (const json& f : j["files"]) check_all_roles_mapped(f);
}

TEST_CASE("every Bandai file agrees with the dataset manifest and maps all roles") {
  const std::string manifest = test::shared_mocap("bandai1/manifest.csv");
  KS_REQUIRE_DATA(manifest);
  std::ifstream in(manifest);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line, ',');
  auto column = [&](const char* name) {
    return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  std::vector<std::string> args = {"info", "--json"};
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    rows.push_back(split(line, ','));
    args.push_back(test::shared_mocap("bandai1/" + rows.back()[column("file")]));
  }
  REQUIRE(rows.size() >= 170);
  test::CommandResult r = test::run_cli(args);
  CHECK(r.exit_code == 0);
  json j = json::parse(r.out);
  REQUIRE(j["files"].size() == rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    const json& f = j["files"][i];
    CAPTURE(f["path"]);
    CHECK(f["frames"] == std::stoi(rows[i][column("data_lines")]));
    CHECK(f["fps"].get<double>() == doctest::Approx(std::stod(rows[i][column("fps")])));
    CHECK(f["joints"] == std::stoi(rows[i][column("joints")]));
    CHECK(f["channels"] == std::stoi(rows[i][column("channels")]));
    CHECK(f["scale"] == 0.01);
    CHECK(f["mapping"]["pelvis"] == "Hips");
    CHECK(f["mapping"]["l_shoulder"] == "UpperArm_L");
    check_all_roles_mapped(f);
  }
}

TEST_CASE("a Mixamo-named file in metres, and a joint map override file") {
  const std::string dir = test::temp_path("info_test");
  std::filesystem::create_directories(dir);
  // A 1.45 m tall chain of Mixamo names (bones along y).
  std::string bvh =
      "HIERARCHY\nROOT mixamorig:Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition "
      "Zrotation Xrotation Yrotation\n";
  int channels = 6, open = 1;
  auto joint = [&](const std::string& name, double dy) {
    bvh += "JOINT mixamorig:" + name + "\n{\nOFFSET 0 " + std::to_string(dy) +
           " 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
    channels += 3;
    ++open;
  };
  auto close = [&](int n) {
    for (int k = 0; k < n; ++k) bvh += "}\n";
    open -= n;
  };
  joint("Spine", 0.2);
  joint("Spine1", 0.1);
  joint("Spine2", 0.1);
  joint("Neck", 0.1);
  joint("Head", 0.05);
  close(1);
  close(1);  // Neck
  for (const char* side : {"Left", "Right"}) {
    joint(std::string(side) + "Shoulder", 0.05);
    joint(std::string(side) + "Arm", 0.1);
    joint(std::string(side) + "ForeArm", -0.3);
    joint(std::string(side) + "Hand", -0.25);
    close(4);
  }
  close(3);  // Spine2, Spine1, Spine
  for (const char* side : {"Left", "Right"}) {
    joint(std::string(side) + "UpLeg", -0.1);
    joint(std::string(side) + "Leg", -0.4);
    joint(std::string(side) + "Foot", -0.4);
    close(3);
  }
  close(open);
  bvh += "MOTION\nFrames: 1\nFrame Time: 0.0166667\n";
  for (int c = 0; c < channels; ++c) bvh += "0 ";
  bvh += "\n";
  const std::string path = dir + "/mixamo.bvh";
  std::ofstream(path) << bvh;
  test::CommandResult r = test::run_cli({"info", "--json", path});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  json f = json::parse(r.out)["files"][0];
  CHECK(f["fps"] == 60.0);
  CHECK(f["scale"] == 1.0);
  CHECK(f["mapping"]["chest"] == "mixamorig:Spine2");
  CHECK(f["mapping"]["r_elbow"] == "mixamorig:RightForeArm");
  check_all_roles_mapped(f);

  const std::string map = dir + "/map.json";
  std::ofstream(map) << R"({"chest": "mixamorig:Spine1"})";
  json g = json::parse(test::run_cli({"info", "--json", "--joint-map", map, path}).out)["files"][0];
  CHECK(g["mapping"]["chest"] == "mixamorig:Spine1");
  std::filesystem::remove_all(dir);
}
