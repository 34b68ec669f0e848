#include "render/floor_grid.h"

#include <algorithm>
#include <cmath>

#include "shaders/shader_sources.h"

namespace ks::render {

ContactShadow contact_shadow(const Pose& pose, float floor_height) {
  ContactShadow shadow;
  if (pose.positions.empty()) return shadow;
  glm::vec2 lo(INFINITY), hi(-INFINITY);
  float lowest = INFINITY;
  for (const Vec3& p : pose.positions) {
    const glm::vec2 xz(static_cast<float>(p.x()), static_cast<float>(p.z()));
    lo = glm::min(lo, xz);
    hi = glm::max(hi, xz);
    lowest = std::min(lowest, static_cast<float>(p.y()));
  }
  shadow.centre = (lo + hi) * 0.5f;
  shadow.radius = std::max(0.35f, 0.5f * glm::length(hi - lo) + 0.25f);
  // Fully dark when touching the floor, gone half a metre up.
  const float lift = std::max(0.0f, lowest - floor_height);
  shadow.strength = std::clamp(1.0f - lift / 0.5f, 0.0f, 1.0f) * 0.75f;
  return shadow;
}

Result<FloorGrid> FloorGrid::create() {
  auto program = ShaderProgram::build("floor", shaders::floor_vert, shaders::floor_frag);
  if (!program) return program.error();
  FloorGrid grid;
  grid.program_ = std::move(program).value();
  grid.vertex_array_ = GlVertexArray::create();
  grid.corners_ = GlBuffer::create();
  const float corners[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
  glBindVertexArray(grid.vertex_array_.id());
  glBindBuffer(GL_ARRAY_BUFFER, grid.corners_.id());
  glBufferData(GL_ARRAY_BUFFER, sizeof(corners), corners, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glBindVertexArray(0);
  return grid;
}

void FloorGrid::draw(const CameraMatrices& camera, const glm::vec3& centre,
                     const ContactShadow& shadow, const FloorStyle& style) {
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  program_.use();
  program_.set("u_view_projection", camera.view_projection);
  program_.set("u_centre", centre);
  program_.set("u_half_size", style.half_size);
  program_.set("u_cell", style.cell);
  program_.set("u_major_every", style.major_every);
  program_.set("u_floor_colour", style.floor_colour);
  program_.set("u_line_colour", style.line_colour);
  program_.set("u_shadow_centre", shadow.centre);
  program_.set("u_shadow_radius", shadow.radius);
  program_.set("u_shadow_strength", shadow.strength);
  glBindVertexArray(vertex_array_.id());
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glBindVertexArray(0);
  glDisable(GL_BLEND);
}

}  // namespace ks::render
