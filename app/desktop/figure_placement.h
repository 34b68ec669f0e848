#pragma once
// Where the dancer's body is over a clip, without any drawing: every joint's world position,
// the joint that carries the body across the floor, the floor's height, the space the body
// takes, and the box the camera frames when a clip or a transition preview starts (issue 14,
// point 15). The stage draws with it; tests check the framing with it, without a window.

#include <vector>

#include <glm/glm.hpp>

#include "core/motion/clip.h"

namespace ks::desktop {

/// The body's placement over one clip.
class FigurePlacement {
 public:
  /// Nothing placed: no joints, the anchor at the origin.
  FigurePlacement() = default;
  /// Places `clip` (forward kinematics of every frame).
  explicit FigurePlacement(const Clip& clip);

  /// World position of the body's anchor at `frame`: the root joint, or, when the root stays
  /// put while the body travels (a Bandai reference joint), the first joint below it that moves.
  glm::vec3 root_position(int frame) const;
  /// The space the body takes over the whole clip (every joint from the anchor on, relative to
  /// the anchor's place on the floor), placed where the anchor is at `frame`: what the camera
  /// frames so that no later reach or jump leaves the picture.
  void body_envelope(int frame, glm::vec3& box_min, glm::vec3& box_max) const;
  /// The box the camera frames to show `frames` frames from `first` (the envelope at every fifth
  /// of them, within the clip); false when there is nothing to frame.
  bool framing_box(int first, int frames, glm::vec3& box_min, glm::vec3& box_max) const;

  /// Every joint at every frame, frame-major.
  const std::vector<glm::vec3>& positions() const { return positions_; }
  /// Joints per frame.
  int joint_count() const { return joint_count_; }
  /// Frames placed.
  int frame_count() const;
  /// The joint the camera follows; the joints before it (reference joints) are not drawn.
  int anchor() const { return anchor_; }
  /// Height of the floor: just under the lowest joint the clip reaches.
  float floor_height() const { return floor_height_; }

 private:
  std::vector<glm::vec3> positions_;
  int joint_count_ = 0;
  int anchor_ = 0;
  float floor_height_ = 0.0f;
  glm::vec3 envelope_min_{0.0f};  // relative to the anchor's (x, 0, z)
  glm::vec3 envelope_max_{0.0f};
};

}  // namespace ks::desktop
