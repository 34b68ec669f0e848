#include "render/skeleton_drawer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "shaders/shader_sources.h"

namespace ks::render {
namespace {

// Bones shorter than this (coincident joints, common in BVH rigs) are not drawn.
constexpr float kMinBoneLength = 1e-3f;
// A limb ends thinner than it starts, so the direction of the bone reads at a glance.
constexpr float kLimbTipRadius = 0.7f;

glm::vec3 to_glm(const Vec3& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

// A frame whose y axis runs from `from` to `to` and whose x and z axes have length `radius`.
glm::mat4 limb_matrix(const glm::vec3& from, const glm::vec3& to, float radius) {
  const glm::vec3 axis = to - from;
  const glm::vec3 along = glm::normalize(axis);
  const glm::vec3 reference =
      std::abs(along.y) < 0.9f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::vec3 side = glm::normalize(glm::cross(reference, along));
  const glm::vec3 other = glm::cross(along, side);
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(side * radius, 0.0f);
  m[1] = glm::vec4(axis, 0.0f);
  m[2] = glm::vec4(other * radius, 0.0f);
  m[3] = glm::vec4(from, 1.0f);
  return m;
}

glm::mat4 sphere_matrix(const glm::vec3& centre, float radius) {
  glm::mat4 m(radius);
  m[3] = glm::vec4(centre, 1.0f);
  return m;
}

}  // namespace

Result<SkeletonDrawer> SkeletonDrawer::create() {
  auto program = ShaderProgram::build("skeleton", shaders::mesh_vert, shaders::mesh_frag);
  if (!program) return program.error();
  SkeletonDrawer drawer;
  drawer.program_ = std::move(program).value();
  drawer.limb_ = upload(make_limb_mesh(14, kLimbTipRadius));
  drawer.sphere_ = upload(make_sphere_mesh(10, 16));
  return drawer;
}

SkeletonDrawer::InstancedMesh SkeletonDrawer::upload(const std::vector<MeshVertex>& vertices) {
  InstancedMesh mesh;
  mesh.vertex_array = GlVertexArray::create();
  mesh.vertices = GlBuffer::create();
  mesh.instances = GlBuffer::create();
  mesh.vertex_count = static_cast<int>(vertices.size());

  glBindVertexArray(mesh.vertex_array.id());
  glBindBuffer(GL_ARRAY_BUFFER, mesh.vertices.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(MeshVertex)),
               vertices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<void*>(offsetof(MeshVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<void*>(offsetof(MeshVertex, normal)));

  // Per instance: a mat4 as four vec4 columns (locations 2..5), then the colour (6).
  glBindBuffer(GL_ARRAY_BUFFER, mesh.instances.id());
  for (int column = 0; column < 4; ++column) {
    const GLuint location = 2 + static_cast<GLuint>(column);
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(
        location, 4, GL_FLOAT, GL_FALSE, sizeof(Instance),
        reinterpret_cast<void*>(offsetof(Instance, model) + sizeof(glm::vec4) * column));
    glVertexAttribDivisor(location, 1);
  }
  glEnableVertexAttribArray(6);
  glVertexAttribPointer(6, 3, GL_FLOAT, GL_FALSE, sizeof(Instance),
                        reinterpret_cast<void*>(offsetof(Instance, colour)));
  glVertexAttribDivisor(6, 1);
  glBindVertexArray(0);
  return mesh;
}

void SkeletonDrawer::draw_instances(InstancedMesh& mesh, const std::vector<Instance>& instances) {
  if (instances.empty()) return;
  glBindVertexArray(mesh.vertex_array.id());
  glBindBuffer(GL_ARRAY_BUFFER, mesh.instances.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size() * sizeof(Instance)),
               instances.data(), GL_STREAM_DRAW);
  glDrawArraysInstanced(GL_TRIANGLES, 0, mesh.vertex_count, static_cast<GLsizei>(instances.size()));
  glBindVertexArray(0);
}

void SkeletonDrawer::draw(const Skeleton& skeleton, const Pose& pose, const CameraMatrices& camera,
                          const SkeletonStyle& style, int hidden_joints) {
  const size_t joint_count = std::min(skeleton.joints.size(), pose.positions.size());
  limbs_.clear();
  joints_.clear();
  auto add_limb = [&](const glm::vec3& from, const glm::vec3& to) {
    const float length = glm::length(to - from);
    if (length < kMinBoneLength) return;
    const float radius = std::min(style.bone_radius, 0.3f * length);
    limbs_.push_back({limb_matrix(from, to, radius), style.bone_colour});
  };

  for (size_t j = static_cast<size_t>(std::max(hidden_joints, 0)); j < joint_count; ++j) {
    const Joint& joint = skeleton.joints[j];
    const glm::vec3 position = to_glm(pose.positions[j]);
    joints_.push_back({sphere_matrix(position, style.joint_radius), style.joint_colour});
    if (joint.parent >= hidden_joints)
      add_limb(to_glm(pose.positions[static_cast<size_t>(joint.parent)]), position);
    if (joint.end_site && j < pose.rotations.size()) {
      // End Sites are not joints of the pose; place them from the joint's world rotation.
      const Vec3 tip = pose.positions[j] + pose.rotations[j] * *joint.end_site;
      add_limb(position, to_glm(tip));
    }
  }

  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  program_.use();
  program_.set("u_view_projection", camera.view_projection);
  program_.set("u_eye", camera.eye);
  program_.set("u_light_direction", style.light_direction);
  draw_instances(limb_, limbs_);
  draw_instances(sphere_, joints_);
}

}  // namespace ks::render
