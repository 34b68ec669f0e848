#include "core/motion/euler.h"

#include <cmath>

namespace ks {

namespace {

constexpr double kDeg = 180.0 / EIGEN_PI;

// The equivalent of `angle` (degrees) closest to `near`, by whole turns.
double unwrap(double angle, double near) {
  return angle + 360.0 * std::round((near - angle) / 360.0);
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

}  // namespace

Quat axis_rotation(int axis, double degrees) {
  return Quat(Eigen::AngleAxisd(degrees / kDeg, Vec3::Unit(axis)));
}

Quat euler_to_quat(const std::array<int, 3>& axes, const std::array<double, 3>& degrees) {
  return axis_rotation(axes[0], degrees[0]) * axis_rotation(axes[1], degrees[1]) *
         axis_rotation(axes[2], degrees[2]);
}

std::array<double, 3> quat_to_euler(const Quat& q, const std::array<int, 3>& axes,
                                    const std::optional<std::array<double, 3>>& near) {
  // For R = R_i(a) R_j(b) R_k(c) with distinct axes, s = +1 when (i, j, k) is a cyclic order:
  // M(i,k) = s sin b, a = atan2(-s M(j,k), M(k,k)), c = atan2(-s M(i,j), M(i,i)).
  const int i = axes[0], j = axes[1], k = axes[2];
  const double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  const Mat3 m = q.normalized().toRotationMatrix();
  const double sb = std::clamp(s * m(i, k), -1.0, 1.0);
  const double b = std::asin(sb);
  double a, c;
  if (std::sqrt(1.0 - sb * sb) < 1e-9) {
    // Gimbal lock: only a + c (or a - c) is defined; put it all in a, with c = 0.
    // Column j of R_i(a) R_j(b) is R_i(a) e_j = cos a e_j + s sin a e_k.
    c = 0.0;
    a = std::atan2(s * m(k, j), m(j, j));
  } else {
    a = std::atan2(-s * m(j, k), m(k, k));
    c = std::atan2(-s * m(i, j), m(i, i));
  }
  std::array<double, 3> first{a * kDeg, b * kDeg, c * kDeg};
  if (!near) return first;
  // Two solutions exist: (a, b, c) and (a + 180, 180 - b, c + 180). Pick the one nearest `near`.
  std::array<double, 3> second{first[0] + 180.0, 180.0 - first[1], first[2] + 180.0};
  for (auto* sol : {&first, &second})
    for (int n = 0; n < 3; ++n) (*sol)[n] = unwrap((*sol)[n], (*near)[n]);
  return distance(first, *near) <= distance(second, *near) ? first : second;
}

}  // namespace ks
