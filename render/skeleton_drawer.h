#pragma once
// Draws a posed skeleton as lit geometry: a tapered limb per bone, from parent to child joint
// (End Sites included), and a sphere per joint.

#include <vector>

#include <glm/glm.hpp>

#include "core/base/result.h"
#include "core/motion/forward_kinematics.h"
#include "core/motion/skeleton.h"
#include "render/camera.h"
#include "render/gl_objects.h"
#include "render/mesh_primitives.h"
#include "render/shader_program.h"

namespace ks::render {

/// How the skeleton looks. Lengths are in metres (clips are loaded in metres).
struct SkeletonStyle {
  /// Colour of the limbs; the lights are grey, so shading keeps this hue.
  glm::vec3 bone_colour{0.92f, 0.50f, 0.16f};
  /// Colour of the joint spheres.
  glm::vec3 joint_colour{0.93f, 0.91f, 0.86f};
  /// Radius of a limb at its parent end (short bones get thinner ones).
  float bone_radius = 0.03f;
  /// Radius of a joint sphere.
  float joint_radius = 0.026f;
  /// Unit vector pointing towards the key light.
  glm::vec3 light_direction = glm::normalize(glm::vec3(0.4f, 0.85f, 0.35f));
};

/// Draws skeletons with instanced limb and sphere meshes. Needs a current GL context.
class SkeletonDrawer {
 public:
  /// Builds the shader and meshes; the error says which shader failed and why.
  static Result<SkeletonDrawer> create();

  /// Draws `skeleton` in `pose` (world positions and rotations from forward_kinematics). The
  /// first `hidden_joints` joints (a reference joint that stays at the origin while the body
  /// moves, as in Bandai files) are not drawn, nor the bones that leave them.
  void draw(const Skeleton& skeleton, const Pose& pose, const CameraMatrices& camera,
            const SkeletonStyle& style = {}, int hidden_joints = 0);

 private:
  // One placed copy of a unit mesh.
  struct Instance {
    glm::mat4 model;
    glm::vec3 colour;
  };
  // A unit mesh with its per-instance buffer.
  struct InstancedMesh {
    GlVertexArray vertex_array;
    GlBuffer vertices;
    GlBuffer instances;
    int vertex_count = 0;
  };

  static InstancedMesh upload(const std::vector<MeshVertex>& vertices);
  void draw_instances(InstancedMesh& mesh, const std::vector<Instance>& instances);

  ShaderProgram program_;
  InstancedMesh limb_;
  InstancedMesh sphere_;
  std::vector<Instance> limbs_;
  std::vector<Instance> joints_;
};

}  // namespace ks::render
