#pragma once
// The root's path over a whole clip, drawn as a flat ribbon on the floor; the part already
// travelled is solid, the part ahead faint.

#include <span>

#include <glm/glm.hpp>

#include "core/base/result.h"
#include "render/camera.h"
#include "render/gl_objects.h"
#include "render/shader_program.h"

namespace ks::render {

/// Draws one trajectory ribbon. Needs a current GL context.
class TrajectoryDrawer {
 public:
  /// Builds the shader and buffers; the error says which shader failed and why.
  static Result<TrajectoryDrawer> create();

  /// Replaces the path with `points` (one per frame, in order) laid flat just above
  /// `floor_height`, `width` metres wide. Fewer than two distinct points draw nothing.
  void set_path(std::span<const glm::vec3> points, float floor_height, float width = 0.05f);

  /// Draws the ribbon; `current_phase` in [0, 1] is how far along the clip playback is.
  void draw(const CameraMatrices& camera, float current_phase,
            const glm::vec3& colour = {0.25f, 0.75f, 0.80f});

 private:
  ShaderProgram program_;
  GlVertexArray vertex_array_;
  GlBuffer vertices_;
  int vertex_count_ = 0;
};

}  // namespace ks::render
