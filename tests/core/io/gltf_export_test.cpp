// glTF export: invalid inputs are errors, and the .glb's structure is what the format and the
// issue ask for, checked on a hand-made clip whose every expected number is worked out by hand.

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/io/gltf_export.h"

using namespace ks;
using nlohmann::json;

namespace {

// A parsed .glb: its JSON chunk and its binary chunk.
struct Glb {
  json gltf;
  std::string bin;

  // The float components of an accessor (tightly packed, as the exporter writes them).
  std::vector<float> floats(int accessor) const {
    const json& a = gltf["accessors"][accessor];
    REQUIRE(a["componentType"] == 5126);
    const json& view = gltf["bufferViews"][a["bufferView"].get<int>()];
    const std::map<std::string, int> width = {
        {"SCALAR", 1}, {"VEC3", 3}, {"VEC4", 4}, {"MAT4", 16}};
    const size_t n = a["count"].get<size_t>() * width.at(a["type"].get<std::string>());
    const size_t offset = view.value("byteOffset", 0) + a.value("byteOffset", 0);
    REQUIRE(offset + n * 4 <= bin.size());
    std::vector<float> out(n);
    std::memcpy(out.data(), bin.data() + offset, n * 4);
    return out;
  }
};

std::uint32_t u32(const std::string& s, size_t at) {
  std::uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

Glb parse_glb(const std::string& bytes) {
  REQUIRE(bytes.size() >= 28);
  CHECK(bytes.compare(0, 4, "glTF") == 0);
  CHECK(u32(bytes, 4) == 2);
  CHECK(u32(bytes, 8) == bytes.size());
  const std::uint32_t json_length = u32(bytes, 12);
  CHECK(u32(bytes, 16) == 0x4E4F534A);  // "JSON"
  CHECK(json_length % 4 == 0);
  Glb out;
  out.gltf = json::parse(bytes.substr(20, json_length));
  const size_t bin_at = 20 + json_length;
  REQUIRE(bin_at + 8 <= bytes.size());
  const std::uint32_t bin_length = u32(bytes, bin_at);
  CHECK(u32(bytes, bin_at + 4) == 0x004E4942);  // "BIN\0"
  CHECK(bin_at + 8 + bin_length == bytes.size());
  out.bin = bytes.substr(bin_at + 8, bin_length);
  return out;
}

Quat euler_y(double degrees) {
  return Quat(Eigen::AngleAxisd(degrees * EIGEN_PI / 180, Vec3::UnitY()));
}

// Root "hips" (moves), child "spine" (constant translation), grandchild "arm" (its translation
// moves in frame 2, as a position channel would), an End Site on "arm". Four frames at 30 fps.
// The spine's rotation flips hemisphere between frames 1 and 2 (-q is the same rotation).
Clip hand_made_clip() {
  Clip clip;
  clip.name = "hand";
  clip.fps = 30;
  clip.frame_count = 4;
  clip.skeleton.joints = {{"hips", -1, Vec3(0, 1, 0), {}, {}},
                          {"spine", 0, Vec3(0, 0.5, 0), {}, {}},
                          {"arm", 1, Vec3(0.3, 0, 0), {}, Vec3(0.2, 0, 0)}};
  for (int f = 0; f < 4; ++f) {
    clip.translations.push_back(Vec3(0.1 * f, 1.0, -0.2 * f));
    clip.translations.push_back(Vec3(0, 0.5, 0));
    clip.translations.push_back(f == 2 ? Vec3(0.35, 0, 0) : Vec3(0.3, 0, 0));
    clip.rotations.push_back(euler_y(10.0 * f));
    Quat spine = euler_y(170.0 + 5 * f);
    if (f >= 2) spine.coeffs() = -spine.coeffs();
    clip.rotations.push_back(spine);
    clip.rotations.push_back(Quat(Eigen::AngleAxisd(0.3 * f, Vec3::UnitZ())));
  }
  return clip;
}

}  // namespace

TEST_CASE("every invalid clip, range and rate is an error naming the clip") {
  const Clip good = hand_made_clip();
  CHECK(export_glb(good).ok());

  Clip empty = good;
  empty.frame_count = 0;
  empty.translations.clear();
  empty.rotations.clear();
  Result<std::string> r = export_glb(empty);
  REQUIRE(!r);
  CHECK(r.error().message == "hand: the clip has no frames");

  Clip no_joints;
  CHECK(!export_glb(no_joints));
  CHECK(export_glb(no_joints).error().message == "clip: the clip has no joints");

  Clip short_data = good;
  short_data.rotations.pop_back();
  CHECK(!export_glb(short_data));

  Clip bad_value = good;
  bad_value.translations[4].x() = std::numeric_limits<double>::quiet_NaN();
  CHECK(!export_glb(bad_value));
  Clip zero_quat = good;
  zero_quat.rotations[5].coeffs().setZero();
  CHECK(!export_glb(zero_quat));

  Clip bad_fps = good;
  bad_fps.fps = 0;
  CHECK(!export_glb(bad_fps));

  Clip bad_order = good;
  bad_order.skeleton.joints[1].parent = 2;
  CHECK(!export_glb(bad_order));

  for (auto [first, last] : {std::pair{-1, 2}, {2, 1}, {0, 4}, {4, 4}}) {
    GltfExportOptions options;
    options.frames.first = first;
    options.frames.last = last;
    CAPTURE(first);
    CAPTURE(last);
    Result<std::string> e = export_glb(good, options);
    REQUIRE(!e);
    CHECK(e.error().message.find("hand: frame range") == 0);
  }
  for (double fps : {-1.0, std::numeric_limits<double>::quiet_NaN(), 5000.0}) {
    GltfExportOptions options;
    options.frames.fps = fps;
    CHECK(!export_glb(good, options));
  }
  const Status saved = save_glb(empty, "/nonexistent/out.glb");
  REQUIRE(!saved);
  CHECK(saved.error().message.find("/nonexistent/out.glb: ") == 0);
}

TEST_CASE("nodes keep the joint names and hierarchy, and the skin binds the rest pose") {
  const Result<std::string> bytes = export_glb(hand_made_clip());
  REQUIRE(bytes.ok());
  const Glb glb = parse_glb(*bytes);
  const json& g = glb.gltf;
  CHECK(g["asset"]["version"] == "2.0");
  REQUIRE(g["nodes"].size() == 4);
  CHECK(g["nodes"][0]["name"] == "hips");
  CHECK(g["nodes"][1]["name"] == "spine");
  CHECK(g["nodes"][2]["name"] == "arm");
  CHECK(g["nodes"][0]["children"] == json::array({1}));
  CHECK(g["nodes"][1]["children"] == json::array({2}));
  CHECK(!g["nodes"][2].contains("children"));
  // The mesh node sits at the scene root with no transform of its own.
  const json& mesh_node = g["nodes"][3];
  CHECK(mesh_node["mesh"] == 0);
  CHECK(mesh_node["skin"] == 0);
  CHECK(!mesh_node.contains("translation"));
  CHECK(!mesh_node.contains("rotation"));
  CHECK(g["scenes"][g["scene"].get<int>()]["nodes"] == json::array({0, 3}));

  const json& skin = g["skins"][0];
  CHECK(skin["joints"] == json::array({0, 1, 2}));
  // Bind pose: identity rotations, frame-0 translations: hips (0 1 0), spine (0 1.5 0),
  // arm (0.3 1.5 0). Each inverse bind matrix is the translation by minus that point.
  const std::vector<float> ibm = glb.floats(skin["inverseBindMatrices"].get<int>());
  REQUIRE(ibm.size() == 48);
  const float expected_t[3][3] = {{0, -1, 0}, {0, -1.5f, 0}, {-0.3f, -1.5f, 0}};
  for (int j = 0; j < 3; ++j) {
    const float* m = &ibm[16 * j];
    for (int c = 0; c < 12; ++c) CHECK(m[c] == (c % 5 == 0 ? 1.0f : 0.0f));  // identity 3x3
    for (int k = 0; k < 3; ++k) CHECK(m[12 + k] == expected_t[j][k]);
    CHECK(m[15] == 1.0f);
  }
}

TEST_CASE("one animation: LINEAR keys on one time accessor from t = 0, unit quaternions") {
  const Clip clip = hand_made_clip();
  const Result<std::string> bytes = export_glb(clip);
  REQUIRE(bytes.ok());
  const Glb glb = parse_glb(*bytes);
  const json& g = glb.gltf;
  REQUIRE(g["animations"].size() == 1);
  const json& animation = g["animations"][0];
  CHECK(animation["name"] == "hand");

  const int input = animation["samplers"][0]["input"];
  for (const json& s : animation["samplers"]) {
    CHECK(s["input"] == input);
    CHECK(s["interpolation"] == "LINEAR");
  }
  const json& times = g["accessors"][input];
  CHECK(times["count"] == 4);
  CHECK(times["min"][0].get<double>() == 0.0);
  CHECK(times["max"][0].get<double>() == static_cast<double>(static_cast<float>(3.0 / 30)));
  const std::vector<float> t = glb.floats(input);
  for (int k = 0; k < 4; ++k) CHECK(t[k] == static_cast<float>(k / 30.0));

  // Rotation on every joint; translation on the root and on "arm" (it moves), not on "spine".
  std::map<std::pair<int, std::string>, int> output;
  for (const json& c : animation["channels"])
    output[{c["target"]["node"].get<int>(), c["target"]["path"].get<std::string>()}] =
        animation["samplers"][c["sampler"].get<int>()]["output"];
  CHECK(output.size() == 5);
  for (int j = 0; j < 3; ++j) CHECK(output.count({j, "rotation"}) == 1);
  CHECK(output.count({0, "translation"}) == 1);
  CHECK(output.count({2, "translation"}) == 1);
  CHECK(output.count({1, "translation"}) == 0);
  CHECK(g["nodes"][1]["translation"] == json::array({0.0, 0.5, 0.0}));

  const std::vector<float> root = glb.floats(output[{0, "translation"}]);
  for (int f = 0; f < 4; ++f) {
    CHECK(root[3 * f + 0] == static_cast<float>(0.1 * f));
    CHECK(root[3 * f + 1] == 1.0f);
    CHECK(root[3 * f + 2] == static_cast<float>(-0.2 * f));
  }
  for (int j = 0; j < 3; ++j) {
    const std::vector<float> q = glb.floats(output[{j, "rotation"}]);
    REQUIRE(q.size() == 16);
    for (int f = 0; f < 4; ++f) {
      const Eigen::Vector4d key(q[4 * f], q[4 * f + 1], q[4 * f + 2], q[4 * f + 3]);
      CHECK(std::abs(key.norm() - 1) < 1e-6);
      // Same rotation as the clip's (x y z w order, up to sign) ...
      CHECK(std::abs(std::abs(key.dot(clip.rotation(f, j).coeffs())) - 1) < 1e-6);
      // ... and in the hemisphere of the previous key, so interpolation takes the short way.
      if (f > 0) {
        const Eigen::Vector4d before(q[4 * f - 4], q[4 * f - 3], q[4 * f - 2], q[4 * f - 1]);
        CHECK(key.dot(before) > 0);
      }
    }
  }
}

TEST_CASE("a start time shifts every key, and its bounds, by that many seconds") {
  GltfExportOptions options;
  options.start_seconds = 4.0;
  const Result<std::string> bytes = export_glb(hand_made_clip(), options);
  REQUIRE(bytes.ok());
  const Glb glb = parse_glb(*bytes);
  const int input = glb.gltf["animations"][0]["samplers"][0]["input"];
  const json& times = glb.gltf["accessors"][input];
  CHECK(times["min"][0].get<double>() == 4.0);
  CHECK(times["max"][0].get<double>() == static_cast<double>(static_cast<float>(4.0 + 3.0 / 30)));
  const std::vector<float> t = glb.floats(input);
  for (int k = 0; k < 4; ++k) CHECK(t[k] == static_cast<float>(4.0 + k / 30.0));
  for (const double bad :
       {-1.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    options.start_seconds = bad;
    const Result<std::string> refused = export_glb(hand_made_clip(), options);
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.error().message ==
          "hand: the animation's start time must be a finite number of seconds >= 0");
  }
}

TEST_CASE("buffer views are 4-byte aligned, bounds are exact, the mesh can be left out") {
  const Result<std::string> bytes = export_glb(hand_made_clip());
  REQUIRE(bytes.ok());
  const Glb glb = parse_glb(*bytes);
  const json& g = glb.gltf;
  CHECK(g["buffers"].size() == 1);
  CHECK(!g["buffers"][0].contains("uri"));
  CHECK(g["buffers"][0]["byteLength"] == glb.bin.size());
  CHECK(glb.bin.size() % 4 == 0);
  for (const json& view : g["bufferViews"]) {
    CHECK(view.value("byteOffset", 0) % 4 == 0);
    CHECK(view.value("byteOffset", 0) + view["byteLength"].get<size_t>() <= glb.bin.size());
  }
  // POSITION carries min/max equal to the extremes of its float32 data.
  const json& primitive = g["meshes"][0]["primitives"][0];
  const int position = primitive["attributes"]["POSITION"];
  const std::vector<float> p = glb.floats(position);
  REQUIRE(p.size() % 3 == 0);
  for (int k = 0; k < 3; ++k) {
    float lo = p[k], hi = p[k];
    for (size_t i = k; i < p.size(); i += 3) lo = std::min(lo, p[i]), hi = std::max(hi, p[i]);
    CHECK(g["accessors"][position]["min"][k].get<double>() == static_cast<double>(lo));
    CHECK(g["accessors"][position]["max"][k].get<double>() == static_cast<double>(hi));
  }
  // Bones hips-spine and spine-arm plus the arm's End Site; arm's translation moves, so the
  // spine-arm bone is left out: 2 octahedra of 8 triangles.
  CHECK(g["accessors"][position]["count"] == 2 * 8 * 3);
  for (const char* a : {"NORMAL", "JOINTS_0", "WEIGHTS_0"})
    CHECK(g["accessors"][primitive["attributes"][a].get<int>()]["count"] == 48);

  GltfExportOptions bare;
  bare.mesh = false;
  const Result<std::string> no_mesh = export_glb(hand_made_clip(), bare);
  REQUIRE(no_mesh.ok());
  const Glb plain = parse_glb(*no_mesh);
  CHECK(!plain.gltf.contains("meshes"));
  CHECK(plain.gltf["nodes"].size() == 3);
  CHECK(plain.gltf["scenes"][0]["nodes"] == json::array({0}));
}

TEST_CASE("a frame range and a new rate select and resample what is written") {
  GltfExportOptions options;
  options.frames = {1, 3, 60};
  const Result<std::string> bytes = export_glb(hand_made_clip(), options);
  REQUIRE(bytes.ok());
  const Glb glb = parse_glb(*bytes);
  const json& animation = glb.gltf["animations"][0];
  const json& times = glb.gltf["accessors"][animation["samplers"][0]["input"].get<int>()];
  // Frames 1..3 at 30 fps last 2/30 s: at 60 fps that is 5 keys, the last at 4/60 s.
  CHECK(times["count"] == 5);
  CHECK(times["max"][0].get<double>() == static_cast<double>(static_cast<float>(4.0 / 60)));
  // The root starts where frame 1 was: x = 0.1, z = -0.2.
  for (const json& c : animation["channels"]) {
    if (c["target"]["node"] != 0 || c["target"]["path"] != "translation") continue;
    const std::vector<float> root =
        glb.floats(animation["samplers"][c["sampler"].get<int>()]["output"]);
    CHECK(root[0] == doctest::Approx(0.1));
    CHECK(root[2] == doctest::Approx(-0.2));
    CHECK(root[12] == doctest::Approx(0.3));  // frame 3
  }
}

TEST_CASE("a single frame exports as a one-key animation") {
  GltfExportOptions options;
  options.frames = {2, 2, 0};
  const Result<std::string> bytes = export_glb(hand_made_clip(), options);
  REQUIRE(bytes.ok());
  const Glb glb = parse_glb(*bytes);
  const json& times =
      glb.gltf["accessors"][glb.gltf["animations"][0]["samplers"][0]["input"].get<int>()];
  CHECK(times["count"] == 1);
  CHECK(times["max"][0].get<double>() == 0.0);
}
