// The viewport camera: framing keeps a whole box in view without leaving it tiny, and orbit,
// pan and zoom move the eye the way their names say, and a restored camera is where it was.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "render/camera.h"

using ks::render::OrbitCamera;

namespace {

// The largest |x| or |y| of the box's corners in normalised device coordinates.
float largest_ndc(const OrbitCamera& camera, const glm::vec3& lo, const glm::vec3& hi,
                  float aspect) {
  const glm::mat4 view_projection = camera.matrices(aspect).view_projection;
  float largest = 0.0f;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec4 p(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z,
                      1.0f);
    const glm::vec4 clip = view_projection * p;
    REQUIRE(clip.w > 0.0f);
    largest = std::max({largest, std::abs(clip.x / clip.w), std::abs(clip.y / clip.w)});
  }
  return largest;
}

}  // namespace

TEST_CASE("framing a dancer-sized box fits it snugly in wide and tall viewports") {
  const glm::vec3 lo(2.0f, 0.0f, -1.0f), hi(2.8f, 1.8f, -0.4f);
  for (const float aspect : {1.5f, 0.5f, 3.0f}) {
    CAPTURE(aspect);
    OrbitCamera camera;
    camera.frame(lo, hi, aspect);
    CHECK(glm::length(camera.target() - (lo + hi) * 0.5f) < 1e-5f);
    const float largest = largest_ndc(camera, lo, hi, aspect);
    CHECK(largest <= 1.0f);
    CHECK(largest > 0.8f);
  }
}

TEST_CASE("orbit keeps the distance and stops short of the poles") {
  OrbitCamera camera;
  camera.set_target({1.0f, 1.0f, 1.0f});
  const float distance = camera.distance();
  camera.orbit(1.0f, 10.0f);
  CHECK(glm::length(camera.eye() - camera.target()) == doctest::Approx(distance));
  const glm::vec3 up = glm::normalize(camera.eye() - camera.target());
  CHECK(up.y < 1.0f);
  CHECK(up.y > 0.99f);
  const glm::mat4 view = camera.matrices(1.0f).view;
  CHECK(std::isfinite(view[0][0]));
}

TEST_CASE("pan slides the target across the view and zoom changes only the distance") {
  OrbitCamera camera;
  const glm::vec3 before = camera.target();
  const glm::vec3 direction = glm::normalize(camera.eye() - before);
  camera.pan(0.5f, 0.0f);
  const glm::vec3 moved = camera.target() - before;
  CHECK(glm::length(moved) > 0.0f);
  CHECK(std::abs(glm::dot(moved, direction)) < 1e-4f);
  CHECK(std::abs(moved.y) < 1e-4f);

  const glm::vec3 target = camera.target();
  const float distance = camera.distance();
  camera.zoom(0.5f);
  CHECK(camera.distance() == doctest::Approx(distance * 0.5f));
  CHECK(camera.target() == target);
  camera.zoom(1e-9f);
  CHECK(camera.distance() > 0.0f);
}

TEST_CASE("the camera cannot go under the floor: orbit, zoom and pan keep the eye above it") {
  OrbitCamera camera;  // target 1 m up, 4 m away
  camera.orbit(0.0f, -10.0f);
  // sin(pitch) = (0.05 − 1) / 4: the eye stops 5 cm above the floor (−13.74°, not −85°).
  CHECK(camera.eye().y == doctest::Approx(OrbitCamera::kFloorClearance).epsilon(1e-4));
  CHECK(camera.pitch() == doctest::Approx(std::asin(-0.95f / 4.0f)).epsilon(1e-4));
  camera.zoom(3.0f);  // further out along the same low angle would go under: the pitch rises
  CHECK(camera.eye().y >= OrbitCamera::kFloorClearance - 1e-5f);
  camera.pan(0.0f, -5.0f);  // the target itself would go 50 m under the floor
  CHECK(camera.target().y >= 0.0f);
  CHECK(camera.eye().y >= OrbitCamera::kFloorClearance - 1e-5f);
  camera.set_target({0.0f, -2.0f, 0.0f});
  CHECK(camera.target().y == 0.0f);
  CHECK(camera.eye().y >= OrbitCamera::kFloorClearance - 1e-5f);
  // Looking down from above is untouched.
  OrbitCamera high;
  high.orbit(0.0f, 0.5f);
  CHECK(high.pitch() == doctest::Approx(0.72f));
}

TEST_CASE("resetting the camera brings back the starting view") {
  OrbitCamera camera;
  camera.orbit(1.0f, -0.1f);
  camera.pan(0.3f, 0.2f);
  camera.zoom(5.0f);
  camera.reset();
  // yaw 0.6, pitch 0.22, 4 m from (0, 1, 0).
  const glm::vec3 eye = camera.eye();
  CHECK(eye.x == doctest::Approx(4.0 * std::cos(0.22) * std::sin(0.6)).epsilon(1e-5));
  CHECK(eye.y == doctest::Approx(1.0 + 4.0 * std::sin(0.22)).epsilon(1e-5));
  CHECK(eye.z == doctest::Approx(4.0 * std::cos(0.22) * std::cos(0.6)).epsilon(1e-5));
}

TEST_CASE("the front, side and top views look from +z, +x and above, at the same distance") {
  OrbitCamera camera;
  camera.set_target(glm::vec3(1.0f, 1.0f, 2.0f));
  camera.zoom(1.5f);  // distance 6
  const float distance = camera.distance();
  camera.look_from(ks::render::CameraPreset::front);
  glm::vec3 eye = camera.eye() - camera.target();
  CHECK(glm::length(eye) == doctest::Approx(distance));
  CHECK(eye.x == doctest::Approx(0.0f).epsilon(1e-5));
  CHECK(eye.z == doctest::Approx(distance * std::cos(0.1f)));  // pitch 0.1 rad above
  camera.look_from(ks::render::CameraPreset::side);
  eye = camera.eye() - camera.target();
  CHECK(eye.x == doctest::Approx(distance * std::cos(0.1f)));
  CHECK(std::abs(eye.z) < 1e-4f);
  camera.look_from(ks::render::CameraPreset::top);
  eye = camera.eye() - camera.target();
  CHECK(eye.y == doctest::Approx(distance * std::sin(glm::radians(85.0f))));
  CHECK(camera.target() == glm::vec3(1.0f, 1.0f, 2.0f));
}

TEST_CASE("a mirrored view shows every point at the opposite side of the picture") {
  OrbitCamera camera;
  const glm::vec4 point(0.4f, 1.2f, 0.3f, 1.0f);
  const glm::vec4 plain = camera.matrices(1.5f).view_projection * point;
  camera.set_mirrored(true);
  const glm::vec4 mirrored = camera.matrices(1.5f).view_projection * point;
  CHECK(mirrored.x / mirrored.w == doctest::Approx(-plain.x / plain.w));
  CHECK(mirrored.y / mirrored.w == doctest::Approx(plain.y / plain.w));
  camera.reset();
  CHECK_FALSE(camera.mirrored());
}

TEST_CASE("a restored camera is where it was saved, within the limits of every move") {
  OrbitCamera camera;
  camera.restore(1.25f, 0.5f, 2.75f, glm::vec3(0.2f, 1.1f, -0.4f));
  CHECK(camera.yaw() == doctest::Approx(1.25));
  CHECK(camera.pitch() == doctest::Approx(0.5));
  CHECK(camera.distance() == doctest::Approx(2.75));
  CHECK(camera.target() == glm::vec3(0.2f, 1.1f, -0.4f));
  // Eye = target + 2.75 (cos 0.5 sin 1.25, sin 0.5, cos 0.5 cos 1.25).
  CHECK(camera.eye().y == doctest::Approx(1.1 + 2.75 * std::sin(0.5)).epsilon(1e-5));
  // A saved pitch past the pole is held at 85 degrees; a saved eye under the floor is raised.
  camera.restore(0.0f, 3.0f, 2.0f, glm::vec3(0.0f, 1.0f, 0.0f));
  CHECK(camera.pitch() == doctest::Approx(85.0 * 3.14159265358979 / 180.0).epsilon(1e-5));
  camera.restore(0.0f, -1.2f, 3.0f, glm::vec3(0.0f, 0.5f, 0.0f));
  CHECK(camera.eye().y >= OrbitCamera::kFloorClearance - 1e-5f);
}
