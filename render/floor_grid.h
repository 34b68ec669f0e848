#pragma once
// The floor: a procedural grid that fades into the background, with a soft contact shadow
// under the dancer.

#include <glm/glm.hpp>

#include "core/base/result.h"
#include "core/motion/forward_kinematics.h"
#include "render/camera.h"
#include "render/gl_objects.h"
#include "render/shader_program.h"

namespace ks::render {

/// A soft dark disc on the floor under the dancer.
struct ContactShadow {
  /// Centre on the floor (world x, z).
  glm::vec2 centre{0.0f};
  /// Radius in metres where the shadow has faded out.
  float radius = 0.5f;
  /// Darkness at the centre, 0 (none) to 1.
  float strength = 0.0f;
};

/// The shadow of a pose: under its joints, wide as their spread, lighter as the lowest joint
/// rises above the floor (so a jump lifts off its shadow).
ContactShadow contact_shadow(const Pose& pose, float floor_height);

/// How the floor looks. Lengths are in metres.
struct FloorStyle {
  /// Spacing of the fine grid lines.
  float cell = 0.25f;
  /// A major line every this many cells (1 m with the defaults).
  int major_every = 4;
  /// Half the side of the drawn square; the grid fades out towards its edge.
  float half_size = 12.0f;
  /// Colour between the lines.
  glm::vec3 floor_colour{0.30f, 0.31f, 0.34f};
  /// Colour of the lines.
  glm::vec3 line_colour{0.55f, 0.57f, 0.62f};
};

/// Draws the floor grid. Needs a current GL context.
class FloorGrid {
 public:
  /// Builds the shader and the quad; the error says which shader failed and why.
  static Result<FloorGrid> create();

  /// Draws the floor centred at `centre` (its y is the floor height), with `shadow` on it.
  void draw(const CameraMatrices& camera, const glm::vec3& centre, const ContactShadow& shadow,
            const FloorStyle& style = {});

 private:
  ShaderProgram program_;
  GlVertexArray vertex_array_;
  GlBuffer corners_;
};

}  // namespace ks::render
