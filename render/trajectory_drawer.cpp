#include "render/trajectory_drawer.h"

#include <algorithm>
#include <vector>

#include "shaders/shader_sources.h"

namespace ks::render {
namespace {

// Points closer than this are merged: a dancer standing still has no direction to draw.
constexpr float kMinStep = 0.01f;
// Lifted off the floor so that depth testing keeps the ribbon on top of the grid.
constexpr float kLift = 0.004f;

struct RibbonVertex {
  glm::vec3 position;
  float phase;
};

}  // namespace

Result<TrajectoryDrawer> TrajectoryDrawer::create() {
  auto program = ShaderProgram::build("trajectory", shaders::ribbon_vert, shaders::ribbon_frag);
  if (!program) return program.error();
  TrajectoryDrawer drawer;
  drawer.program_ = std::move(program).value();
  drawer.vertex_array_ = GlVertexArray::create();
  drawer.vertices_ = GlBuffer::create();
  glBindVertexArray(drawer.vertex_array_.id());
  glBindBuffer(GL_ARRAY_BUFFER, drawer.vertices_.id());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(RibbonVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, sizeof(RibbonVertex),
                        reinterpret_cast<void*>(sizeof(glm::vec3)));
  glBindVertexArray(0);
  return drawer;
}

void TrajectoryDrawer::set_path(std::span<const glm::vec3> points, float floor_height,
                                float width) {
  // Keep the points that moved, on the floor, with their phase along the clip.
  std::vector<glm::vec2> kept;
  std::vector<float> phases;
  const float last = points.size() > 1 ? static_cast<float>(points.size() - 1) : 1.0f;
  for (size_t i = 0; i < points.size(); ++i) {
    const glm::vec2 p(points[i].x, points[i].z);
    if (!kept.empty() && glm::length(p - kept.back()) < kMinStep) continue;
    kept.push_back(p);
    phases.push_back(static_cast<float>(i) / last);
  }

  std::vector<RibbonVertex> strip;
  if (kept.size() >= 2) {
    strip.reserve(kept.size() * 2);
    for (size_t i = 0; i < kept.size(); ++i) {
      const glm::vec2 ahead = kept[std::min(i + 1, kept.size() - 1)];
      const glm::vec2 behind = kept[i > 0 ? i - 1 : 0];
      const glm::vec2 tangent = glm::normalize(ahead - behind);
      const glm::vec2 side = glm::vec2(-tangent.y, tangent.x) * (0.5f * width);
      const float y = floor_height + kLift;
      strip.push_back({{kept[i].x + side.x, y, kept[i].y + side.y}, phases[i]});
      strip.push_back({{kept[i].x - side.x, y, kept[i].y - side.y}, phases[i]});
    }
  }
  vertex_count_ = static_cast<int>(strip.size());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(strip.size() * sizeof(RibbonVertex)),
               strip.data(), GL_STATIC_DRAW);
}

void TrajectoryDrawer::draw(const CameraMatrices& camera, float current_phase,
                            const glm::vec3& colour) {
  if (vertex_count_ == 0) return;
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  program_.use();
  program_.set("u_view_projection", camera.view_projection);
  program_.set("u_current_phase", current_phase);
  program_.set("u_colour", colour);
  glBindVertexArray(vertex_array_.id());
  glDrawArrays(GL_TRIANGLE_STRIP, 0, vertex_count_);
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

}  // namespace ks::render
