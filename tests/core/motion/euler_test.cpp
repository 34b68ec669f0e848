// Euler channels: composition order and the inverse decomposition for all six orders.

#include <doctest/doctest.h>

#include <random>

#include "core/motion/euler.h"

using namespace ks;

namespace {
const std::array<std::array<int, 3>, 6> kOrders = {
    {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
}

TEST_CASE("axis rotations are right-handed") {
  // 90 degrees about x takes +y to +z; about y takes +z to +x; about z takes +x to +y.
  CHECK((axis_rotation(0, 90) * Vec3::UnitY() - Vec3::UnitZ()).norm() < 1e-12);
  CHECK((axis_rotation(1, 90) * Vec3::UnitZ() - Vec3::UnitX()).norm() < 1e-12);
  CHECK((axis_rotation(2, 90) * Vec3::UnitX() - Vec3::UnitY()).norm() < 1e-12);
}

TEST_CASE("decomposition inverts composition for every order, including gimbal lock") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-179, 179), middle(-89, 89);
  for (const auto& axes : kOrders) {
    for (int k = 0; k < 200; ++k) {
      std::array<double, 3> d{angle(rng), k % 50 == 0 ? 90.0 : middle(rng), angle(rng)};
      const Quat q = euler_to_quat(axes, d);
      const std::array<double, 3> back = quat_to_euler(q, axes);
      CHECK(euler_to_quat(axes, back).angularDistance(q) < 1e-9);
      if (std::abs(d[1]) < 89) {
        CHECK(back[0] == doctest::Approx(d[0]).epsilon(1e-9));
        CHECK(back[1] == doctest::Approx(d[1]).epsilon(1e-9));
        CHECK(back[2] == doctest::Approx(d[2]).epsilon(1e-9));
      }
    }
  }
}

TEST_CASE("decomposition stays near the previous frame's angles") {
  const std::array<int, 3> zxy{2, 0, 1};
  const std::array<double, 3> previous{350, 10, -200};
  const Quat q = euler_to_quat(zxy, {351, 11, -199});
  const auto a = quat_to_euler(q, zxy, previous);
  CHECK(a[0] == doctest::Approx(351));
  CHECK(a[1] == doctest::Approx(11));
  CHECK(a[2] == doctest::Approx(-199));
}
