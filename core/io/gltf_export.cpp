#include "core/io/gltf_export.h"

#include <cmath>
#include <sstream>

#include "core/base/atomic_file.h"
#include "core/io/gltf_export_buffer.h"
#include "core/io/gltf_export_mesh.h"
#include "core/motion/forward_kinematics.h"

namespace ks {

namespace {

// A joint whose translation strays further than this from its first frame gets a channel.
constexpr double kMovingTranslation = 1e-6;

std::vector<bool> moving_translations(const Clip& clip) {
  const int joints = clip.joint_count();
  std::vector<bool> moving(joints, false);
  moving[0] = true;  // the root always carries the dancer's path
  for (int j = 1; j < joints; ++j)
    for (int f = 1; f < clip.frame_count && !moving[j]; ++f)
      moving[j] = (clip.translation(f, j) - clip.translation(0, j)).norm() > kMovingTranslation;
  return moving;
}

void add_joint_nodes(tinygltf::Model& model, const Clip& clip) {
  const auto& joints = clip.skeleton.joints;
  for (size_t j = 0; j < joints.size(); ++j) {
    tinygltf::Node node;
    node.name = joints[j].name;
    const Vec3& t = clip.translation(0, static_cast<int>(j));
    const Quat q = clip.rotation(0, static_cast<int>(j)).normalized();
    node.translation = {t.x(), t.y(), t.z()};
    node.rotation = {q.x(), q.y(), q.z(), q.w()};
    model.nodes.push_back(node);
  }
  for (size_t j = 1; j < joints.size(); ++j)
    model.nodes[joints[j].parent].children.push_back(static_cast<int>(j));
}

// World joint positions of the bind pose: identity rotations, frame-0 translations.
std::vector<Vec3> bind_positions(const Clip& clip) {
  const int joints = clip.joint_count();
  std::vector<Quat> identity(joints, Quat::Identity());
  Pose pose;
  forward_kinematics(clip.skeleton, &clip.translations[0], identity.data(), pose);
  return pose.positions;
}

// Adds the skin (to the mesh node) and, unless skipped, the bone mesh and its node.
void add_skin_and_mesh(tinygltf::Model& model, gltf::BufferBuilder& buffer, const Clip& clip,
                       const std::vector<bool>& moving, bool with_mesh) {
  const int joints = clip.joint_count();
  const std::vector<Vec3> bind = bind_positions(clip);
  std::vector<float> inverse_bind;
  inverse_bind.reserve(16 * static_cast<size_t>(joints));
  for (const Vec3& b : bind) {
    // Column-major translation by -b: the inverse of a bind transform without rotation.
    const float m[16] = {
        1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, float(-b.x()), float(-b.y()), float(-b.z()), 1};
    inverse_bind.insert(inverse_bind.end(), m, m + 16);
  }
  tinygltf::Skin skin;
  skin.name = "skeleton";
  skin.skeleton = 0;
  for (int j = 0; j < joints; ++j) skin.joints.push_back(j);
  skin.inverseBindMatrices = buffer.add_floats(inverse_bind, 16, false);
  model.skins.push_back(skin);
  if (!with_mesh) return;

  std::vector<bool> rigid(joints);
  for (int j = 0; j < joints; ++j) rigid[j] = !moving[j];
  const gltf::BoneMesh bones = gltf::build_bone_mesh(clip.skeleton, bind, rigid);
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes["POSITION"] =
      buffer.add_floats(bones.positions, 3, true, gltf::ViewTarget::vertices);
  primitive.attributes["NORMAL"] =
      buffer.add_floats(bones.normals, 3, false, gltf::ViewTarget::vertices);
  primitive.attributes["JOINTS_0"] = buffer.add_u16x4(bones.joints, gltf::ViewTarget::vertices);
  primitive.attributes["WEIGHTS_0"] =
      buffer.add_floats(bones.weights, 4, false, gltf::ViewTarget::vertices);
  tinygltf::Material material;
  material.name = "bone";
  material.pbrMetallicRoughness.baseColorFactor = {0.8, 0.78, 0.72, 1.0};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.6;
  model.materials.push_back(material);
  primitive.material = 0;
  tinygltf::Mesh mesh;
  mesh.name = "bones";
  mesh.primitives.push_back(primitive);
  model.meshes.push_back(mesh);

  tinygltf::Node node;
  node.name = "bones";
  node.mesh = 0;
  node.skin = 0;
  model.nodes.push_back(node);
}

// Adds one LINEAR channel of `path` on `node` with `components` floats per key.
void add_channel(tinygltf::Animation& animation, gltf::BufferBuilder& buffer, int times,
                 const std::vector<float>& values, int components, int node,
                 const std::string& path) {
  tinygltf::AnimationSampler sampler;
  sampler.input = times;
  sampler.output = buffer.add_floats(values, components, false);
  sampler.interpolation = "LINEAR";
  animation.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
  channel.target_node = node;
  channel.target_path = path;
  animation.channels.push_back(channel);
}

Status add_animation(tinygltf::Model& model, gltf::BufferBuilder& buffer, const Clip& clip,
                     const std::vector<bool>& moving, const std::string& name, double start,
                     const std::string& what) {
  const int frames = clip.frame_count, joints = clip.joint_count();
  std::vector<float> times(frames);
  for (int k = 0; k < frames; ++k) {
    times[k] = static_cast<float>(start + k / clip.fps);
    if (k > 0 && !(times[k] > times[k - 1]))
      return Error{what + ": " + std::to_string(frames) + " frames at " + std::to_string(clip.fps) +
                   " fps do not give increasing float32 key times"};
  }
  tinygltf::Animation animation;
  animation.name = name;
  const int input = buffer.add_floats(times, 1, true);  // the one time accessor of every channel
  std::vector<float> values;
  for (int j = 0; j < joints; ++j) {
    values.clear();
    Quat previous = Quat::Identity();
    for (int f = 0; f < frames; ++f) {
      Quat q = clip.rotation(f, j).normalized();
      if (f > 0 && q.coeffs().dot(previous.coeffs()) < 0) q.coeffs() = -q.coeffs();
      previous = q;
      for (int k = 0; k < 4; ++k) values.push_back(static_cast<float>(q.coeffs()[k]));  // x y z w
    }
    add_channel(animation, buffer, input, values, 4, j, "rotation");
    if (!moving[j]) continue;
    values.clear();
    for (int f = 0; f < frames; ++f)
      for (int k = 0; k < 3; ++k) values.push_back(static_cast<float>(clip.translation(f, j)[k]));
    add_channel(animation, buffer, input, values, 3, j, "translation");
  }
  model.animations.push_back(animation);
  return Ok{};
}

Result<std::string> export_named(const Clip& source, const GltfExportOptions& options,
                                 const std::string& what) {
  if (!(std::isfinite(options.start_seconds) && options.start_seconds >= 0.0))
    return Error{what + ": the animation's start time must be a finite number of seconds >= 0"};
  Result<Clip> selected = select_frames(source, options.frames, what);
  if (!selected) return selected.error();
  const Clip& clip = *selected;
  if (clip.joint_count() > 65535)
    return Error{what + ": " + std::to_string(clip.joint_count()) +
                 " joints do not fit 16-bit skin indices"};

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "Kinesphere";
  gltf::BufferBuilder buffer(model);
  const std::vector<bool> moving = moving_translations(clip);
  add_joint_nodes(model, clip);
  add_skin_and_mesh(model, buffer, clip, moving, options.mesh);
  const std::string name = !options.animation_name.empty() ? options.animation_name
                           : !clip.name.empty()            ? clip.name
                                                           : "motion";
  if (Status s = add_animation(model, buffer, clip, moving, name, options.start_seconds, what); !s)
    return s.error();

  tinygltf::Scene scene;
  scene.name = name;
  scene.nodes.push_back(0);
  if (options.mesh) scene.nodes.push_back(clip.joint_count());
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/false, /*writeBinary=*/true))
    return Error{what + ": the glTF writer failed"};
  return out.str();
}

}  // namespace

Result<std::string> export_glb(const Clip& clip, const GltfExportOptions& options) {
  return export_named(clip, options, clip.name.empty() ? std::string("clip") : clip.name);
}

Status save_glb(const Clip& clip, const std::string& path, const GltfExportOptions& options) {
  Result<std::string> bytes = export_named(clip, options, path);
  if (!bytes) return bytes.error();
  return write_file_atomically(path, *bytes);
}

}  // namespace ks
