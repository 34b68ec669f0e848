#pragma once
// An orbit camera around a target point: orbit, pan, zoom, and framing a bounding box.

#include <glm/glm.hpp>

namespace ks::render {

/// What a drawer needs to know about the camera for one frame.
struct CameraMatrices {
  /// World to eye space.
  glm::mat4 view{1.0f};
  /// Eye to clip space.
  glm::mat4 projection{1.0f};
  /// projection * view.
  glm::mat4 view_projection{1.0f};
  /// The eye position in world space.
  glm::vec3 eye{0.0f};
};

/// The directions the camera can be put to look from at once.
enum class CameraPreset {
  /// From the front (+z), a little above the target.
  front,
  /// From the dancer's left (+x), a little above.
  side,
  /// From above, as near straight down as the orbit allows.
  top,
};

/// A camera on a sphere around a target, y up. Angles are in radians. The eye never goes under
/// the floor (y = 0): every move keeps it at least kFloorClearance above, by raising the pitch
/// (and the target, should a pan take it under the floor).
class OrbitCamera {
 public:
  /// How far above the floor the eye stays, metres.
  static constexpr float kFloorClearance = 0.05f;

  /// Turns around the target: yaw about the vertical axis, pitch up or down (kept off the poles
  /// and above the floor).
  void orbit(float yaw_delta, float pitch_delta);
  /// Slides the target in the view plane, by fractions of the visible height at the target.
  void pan(float right, float up);
  /// Multiplies the distance to the target by `factor` (below 1 comes closer).
  void zoom(float factor);
  /// Aims at the centre of the box and backs off until the whole box fits a view of this aspect
  /// ratio (width / height), with some margin.
  void frame(const glm::vec3& box_min, const glm::vec3& box_max, float aspect);
  /// Moves the point the camera looks at, keeping direction and distance (and the eye above
  /// the floor).
  void set_target(const glm::vec3& target);
  /// Looks at the target from `preset`'s direction, keeping the target and the distance.
  void look_from(CameraPreset preset);
  /// Shows the view mirrored left to right (a dancer's rehearsal mirror), or not.
  void set_mirrored(bool mirrored) { mirrored_ = mirrored; }
  /// True while the view is mirrored.
  bool mirrored() const { return mirrored_; }
  /// Back to the camera a new program starts with.
  void reset() { *this = OrbitCamera{}; }
  /// Angle of the eye above the target's horizontal plane.
  float pitch() const { return pitch_; }
  /// Turn of the eye about the vertical axis through the target.
  float yaw() const { return yaw_; }
  /// Puts the camera back where it was (a reopened project's view), within the same limits as
  /// every move: pitch off the poles, distance in range, the eye above the floor.
  void restore(float yaw, float pitch, float distance, const glm::vec3& target);

  /// The point the camera looks at.
  const glm::vec3& target() const { return target_; }
  /// Distance from the eye to the target.
  float distance() const { return distance_; }
  /// Vertical field of view in radians.
  float fov_y() const { return fov_y_; }
  /// The eye position in world space.
  glm::vec3 eye() const;
  /// The view and projection for a viewport of this aspect ratio (width / height).
  CameraMatrices matrices(float aspect) const;

 private:
  // Raises the pitch (and the target) until the eye is kFloorClearance above the floor.
  void keep_above_floor();

  glm::vec3 target_{0.0f, 1.0f, 0.0f};
  float yaw_ = 0.6f;
  float pitch_ = 0.22f;
  float distance_ = 4.0f;
  float fov_y_ = glm::radians(40.0f);
  bool mirrored_ = false;
};

}  // namespace ks::render
