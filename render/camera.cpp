#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace ks::render {
namespace {

// Looking straight down or up makes the view's up vector degenerate.
constexpr float kMaxPitch = glm::radians(85.0f);
constexpr float kMinDistance = 0.05f;
constexpr float kMaxDistance = 500.0f;
constexpr float kFrameMargin = 1.05f;

}  // namespace

void OrbitCamera::orbit(float yaw_delta, float pitch_delta) {
  yaw_ = std::remainder(yaw_ + yaw_delta, glm::two_pi<float>());
  pitch_ = std::clamp(pitch_ + pitch_delta, -kMaxPitch, kMaxPitch);
  keep_above_floor();
}

void OrbitCamera::restore(float yaw, float pitch, float distance, const glm::vec3& target) {
  yaw_ = std::remainder(yaw, glm::two_pi<float>());
  pitch_ = std::clamp(pitch, -kMaxPitch, kMaxPitch);
  distance_ = std::clamp(distance, kMinDistance, kMaxDistance);
  target_ = target;
  keep_above_floor();
}

void OrbitCamera::set_target(const glm::vec3& target) {
  target_ = target;
  keep_above_floor();
}

void OrbitCamera::keep_above_floor() {
  target_.y = std::max(target_.y, 0.0f);
  // eye.y = target.y + distance · sin(pitch) ≥ clearance.
  const float least = (kFloorClearance - target_.y) / distance_;
  if (least > -1.0f) pitch_ = std::max(pitch_, std::asin(std::min(least, std::sin(kMaxPitch))));
}

void OrbitCamera::pan(float right, float up) {
  const glm::mat4 view = matrices(1.0f).view;
  // Rows of the view rotation are the camera's axes in world space.
  const glm::vec3 camera_right(view[0][0], view[1][0], view[2][0]);
  const glm::vec3 camera_up(view[0][1], view[1][1], view[2][1]);
  const float visible_height = 2.0f * distance_ * std::tan(fov_y_ * 0.5f);
  target_ += (camera_right * right + camera_up * up) * visible_height;
  keep_above_floor();
}

void OrbitCamera::zoom(float factor) {
  distance_ = std::clamp(distance_ * factor, kMinDistance, kMaxDistance);
  keep_above_floor();
}

void OrbitCamera::frame(const glm::vec3& box_min, const glm::vec3& box_max, float aspect) {
  target_ = (box_min + box_max) * 0.5f;
  const glm::vec3 back = glm::normalize(eye() - target_);
  const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), back));
  const glm::vec3 up = glm::cross(back, right);
  const float tan_y = std::tan(fov_y_ * 0.5f);
  const float tan_x = tan_y * std::max(aspect, 0.1f);
  // Back off until every corner of the box is inside both halves of the field of view.
  float distance = kMinDistance;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p(corner & 1 ? box_max.x : box_min.x, corner & 2 ? box_max.y : box_min.y,
                      corner & 4 ? box_max.z : box_min.z);
    const glm::vec3 offset = p - target_;
    const float towards_eye = glm::dot(offset, back);
    distance = std::max(distance, towards_eye + std::abs(glm::dot(offset, right)) / tan_x);
    distance = std::max(distance, towards_eye + std::abs(glm::dot(offset, up)) / tan_y);
  }
  distance_ = std::clamp(kFrameMargin * distance, kMinDistance, kMaxDistance);
  keep_above_floor();
}

glm::vec3 OrbitCamera::eye() const {
  const glm::vec3 direction(std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_),
                            std::cos(pitch_) * std::cos(yaw_));
  return target_ + direction * distance_;
}

void OrbitCamera::look_from(CameraPreset preset) {
  switch (preset) {
    case CameraPreset::front:
      yaw_ = 0.0f;
      pitch_ = 0.1f;
      break;
    case CameraPreset::side:
      yaw_ = glm::half_pi<float>();
      pitch_ = 0.1f;
      break;
    case CameraPreset::top:
      yaw_ = 0.0f;
      pitch_ = kMaxPitch;
      break;
  }
  keep_above_floor();
}

CameraMatrices OrbitCamera::matrices(float aspect) const {
  CameraMatrices m;
  m.eye = eye();
  m.view = glm::lookAt(m.eye, target_, glm::vec3(0.0f, 1.0f, 0.0f));
  m.projection = glm::perspective(fov_y_, std::max(aspect, 1e-3f), distance_ * 0.02f,
                                  distance_ * 50.0f + 50.0f);
  // Mirrored: x flipped after projection, so the picture is the mirror image of the view.
  if (mirrored_) m.projection[0] = -m.projection[0];
  m.view_projection = m.projection * m.view;
  return m;
}

}  // namespace ks::render
